# expect: :4:35: key 'objects[0].shape.cone': expected one of the keys box, cylinder, sphere, mesh, got unknown key 'cone'
name: x
objects:
  - {id: a, type: object, shape: {cone: {radius: 1}}, pose: {xyz: [0,0,0]}}
