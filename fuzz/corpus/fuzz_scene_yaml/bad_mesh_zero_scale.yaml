# expect: :4:93: key 'objects[0].shape.mesh.scale': expected a number > 0, got '0'
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: ../../../../data/meshes/trashbin.obj, scale: 0}}, pose: {xyz: [0,0,0]}}
