# expect-contains: got 'meshes/no_faces.obj': a file Assimp cannot read
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/no_faces.obj}}, pose: {xyz: [0,0,0]}}
