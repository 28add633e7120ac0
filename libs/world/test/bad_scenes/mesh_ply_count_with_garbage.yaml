# expect-contains: got 'meshes/ply_count_with_garbage.ply': element 'vertex' declaring 400000000 instances
# Fuzz finding (issue 10): a count followed by a stray byte made Assimp allocate gigabytes.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_count_with_garbage.ply}}, pose: {xyz: [0,0,0]}}
