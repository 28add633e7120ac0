# expect-contains: expected vertices within 1000 m of the origin after scaling, got 'meshes/inf_vertex.obj'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/inf_vertex.obj}}, pose: {xyz: [0,0,0]}}
