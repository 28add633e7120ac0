# expect-contains: element 'vertex' declaring 99999999999999999999999 instances
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_count_overflow.ply}}, pose: {xyz: [0,0,0]}}
