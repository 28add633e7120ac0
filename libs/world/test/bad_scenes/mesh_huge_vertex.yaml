# expect-contains: expected vertices within 1000 m of the origin after scaling, got 'meshes/huge_vertex.obj'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/huge_vertex.obj}}, pose: {xyz: [0,0,0]}}
