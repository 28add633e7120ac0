# expect: :4:5: key 'objects[0].id': expected a value (required key is missing)
name: x
objects:
  - {type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
