# expect-contains: a file Assimp cannot read: Validation failed: aiMesh::mFaces[0]::mIndices[2] is out of range
# A face naming vertex 2000000 of 3 crashed Assimp's post-processing (segfault) before aiProcess_ValidateDataStructure was asked for.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_face_index_out_of_range.ply}}, pose: {xyz: [0,0,0]}}
