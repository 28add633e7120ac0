# expect: :4:19: key 'agents[0].type': expected one of human, robot, got 'android'
name: x
agents:
  - {id: r, type: android, pose: {xyz: [0,0,0]}}
