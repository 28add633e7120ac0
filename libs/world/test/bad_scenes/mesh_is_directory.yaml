# expect-contains: key 'objects[0].shape.mesh.file': expected a readable mesh file, got 'meshes/a_directory.obj' (a directory)
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/a_directory.obj}}, pose: {xyz: [0,0,0]}}
