# expect: :4:56: key 'agents[0].joints': expected a mapping of joint name to value, got a list of 2
name: x
agents:
  - {id: h, type: human, pose: {xyz: [0,0,0]}, joints: [1, 2]}
