# expect-contains: got 'meshes/ply_count_with_garbage.ply': header line 3: 'element vertex 400000000?' holding the byte 0xf0
# Fuzz finding (issue 10): a count followed by a stray byte made Assimp allocate gigabytes (Assimp reads the leading digits); no header line holds such a byte.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_count_with_garbage.ply}}, pose: {xyz: [0,0,0]}}
