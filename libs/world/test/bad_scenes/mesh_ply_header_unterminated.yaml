# expect-contains: got 'meshes/ply_header_unterminated.ply': a PLY header without 'end_header'
# Fuzz finding (issue 10): Assimp kept seeking through a PLY whose header never ends.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_header_unterminated.ply}}, pose: {xyz: [0,0,0]}}
