# expect-contains: expected vertices within 1000 m of the origin after scaling, got 'meshes/nan_vertex.stl': vertex
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/nan_vertex.stl}}, pose: {xyz: [0,0,0]}}
