# expect-contains: element 'face' instance 2 of 5 with 0 corners (a face has at least 3)
# Faces of no corners: Assimp's triangulation asserts (abort) on them.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_binary_empty_faces.ply}}, pose: {xyz: [0,0,0]}}
