# expect: :4:33: key 'agents[0].model': expected a built-in robot (pr2, jido, hrp2) or a readable URDF path, got 'terminator'
name: x
agents:
  - {id: r, type: robot, model: terminator, pose: {xyz: [0,0,0]}}
