# expect-contains: robots/cycle.urdf
name: x
agents:
  - {id: r, type: robot, model: robots/cycle.urdf, pose: {xyz: [0,0,0]}}
