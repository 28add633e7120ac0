# expect: :4:52: key 'objects[0].shape.sphere.radius': expected a number > 0, got '-0.1'
name: x
objects:
  - {id: a, type: object, shape: {sphere: {radius: -0.1}}, pose: {xyz: [0,0,0]}}
