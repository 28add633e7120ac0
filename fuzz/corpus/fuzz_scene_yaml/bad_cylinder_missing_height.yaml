# expect: :4:45: key 'objects[0].shape.cylinder.height': expected a value (required key is missing)
name: x
objects:
  - {id: a, type: object, shape: {cylinder: {radius: 0.1}}, pose: {xyz: [0,0,0]}}
