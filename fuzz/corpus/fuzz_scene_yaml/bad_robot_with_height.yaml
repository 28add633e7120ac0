# expect: :4:46: key 'agents[0].height': expected no height for a robot (it comes from its model), got '1.2'
name: x
agents:
  - {id: r, type: robot, model: pr2, height: 1.2, pose: {xyz: [0,0,0]}}
