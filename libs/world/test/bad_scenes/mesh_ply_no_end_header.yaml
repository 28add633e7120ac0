# expect-contains: got 'meshes/ply_no_end_header.ply': header line 7: 'elem 0 0'
# Fuzz finding (issue 10): Assimp kept seeking through a PLY whose header never ends (the line 'elem 0 0' stood where 'end_header' should; the header grammar now refuses it).
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_no_end_header.ply}}, pose: {xyz: [0,0,0]}}
