# expect: :4:48: key 'objects[0].shape.mesh.file': expected a readable mesh file, got 'no_such_mesh.obj' (no such file)
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: no_such_mesh.obj}}, pose: {xyz: [0,0,0]}}
