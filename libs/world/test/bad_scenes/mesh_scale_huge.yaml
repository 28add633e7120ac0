# expect: :4:73: key 'objects[0].shape.mesh.scale': expected a size in (0, 1000] m, got '1e100'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/small.obj, scale: 1e100}}, pose: {xyz: [0,0,0]}}
