# expect-contains: expected vertices within 1000 m of the origin after scaling
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/two_metres.obj, scale: 1000}}, pose: {xyz: [0,0,0]}}
