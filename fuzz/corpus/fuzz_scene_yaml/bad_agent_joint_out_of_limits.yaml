# expect: :4:81: key 'agents[0].joints.torso_lift': expected a value within the joint limits [0, 0.31] m, got '2.0'
name: x
agents:
  - {id: r, type: robot, model: pr2, pose: {xyz: [0,0,0]}, joints: {torso_lift: 2.0}}
