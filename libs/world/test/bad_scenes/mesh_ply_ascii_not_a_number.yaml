# expect-contains: line 11: 'a' where a float value of property 'y' should be
# Assimp throws on a value it cannot parse and leaks the mesh it was building.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_ascii_not_a_number.ply}}, pose: {xyz: [0,0,0]}}
