# expect-contains: key 'objects[0].shape.mesh.scale[2]': expected a size in (0, 1000] m, got '1e5'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/small.obj, scale: [1, 1, 1e5]}}, pose: {xyz: [0,0,0]}}
