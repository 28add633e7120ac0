# expect-contains: robots/self_parent.urdf
name: x
agents:
  - {id: r, type: robot, model: robots/self_parent.urdf, pose: {xyz: [0,0,0]}}
