# expect-contains: expected a mesh whose declared sizes fit the file, got 'meshes/ply_vertex_count_huge.ply': element 'vertex' declaring 4000000000 instances
# Fuzz finding (issue 10): Assimp trusted the declared count and read for minutes.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_vertex_count_huge.ply}}, pose: {xyz: [0,0,0]}}
