# expect-contains: 'meshes/garbage.obj'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/garbage.obj}}, pose: {xyz: [0,0,0]}}
