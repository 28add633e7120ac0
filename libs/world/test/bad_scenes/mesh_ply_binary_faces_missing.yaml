# expect-contains: element 'face' declaring 100000000 instances of at least 1 bytes, in a body of 46 bytes
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_binary_faces_missing.ply}}, pose: {xyz: [0,0,0]}}
