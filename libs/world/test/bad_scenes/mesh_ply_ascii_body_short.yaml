# expect-contains: expected a PLY body holding what its header declares, got 'meshes/ply_ascii_body_short.ply': the body ends before element 'vertex' instance 5 of 5
# Five vertices declared, three written: the body is walked against the header before Assimp reads it.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_ascii_body_short.ply}}, pose: {xyz: [0,0,0]}}
