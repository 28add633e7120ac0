# expect: :4:5: key 'agents[0].model': expected a value (required key is missing)
name: x
agents:
  - {id: r, type: robot, pose: {xyz: [0,0,0]}}
