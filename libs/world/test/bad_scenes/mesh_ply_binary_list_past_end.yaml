# expect-contains: the body ends inside element 'face' instance 1 of 1 (list 'vertex_indices' of 255 values)
# A binary face list counting 255 corners in a 13-byte face record: Assimp read past the body and crashed post-processing.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_binary_list_past_end.ply}}, pose: {xyz: [0,0,0]}}
