# expect-contains: a header declaring 300000000 vertices and 1 faces, in a file of 44 bytes
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/off_vertex_count_huge.off}}, pose: {xyz: [0,0,0]}}
