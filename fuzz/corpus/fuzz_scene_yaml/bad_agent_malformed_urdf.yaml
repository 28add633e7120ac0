# expect-contains: robots/broken.urdf: expected a well-formed URDF <robot> description
name: x
agents:
  - {id: r, type: robot, model: robots/broken.urdf, pose: {xyz: [0,0,0]}}
