# expect-contains: got 'meshes/ply_unknown_type.ply': header line 8: 'property list uchar i*t vertex_indices?end_header' holding the byte 0x0b
# Fuzz finding (issue 10): Assimp kept reading a PLY whose list type was a mutated "int".
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_unknown_type.ply}}, pose: {xyz: [0,0,0]}}
