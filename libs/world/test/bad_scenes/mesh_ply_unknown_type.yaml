# expect-contains: expected a mesh whose declared sizes fit the file, got 'meshes/ply_unknown_type.ply': property type 'i*t'
# Fuzz finding (issue 10): Assimp kept reading a PLY whose list type was a mutated "int".
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_unknown_type.ply}}, pose: {xyz: [0,0,0]}}
