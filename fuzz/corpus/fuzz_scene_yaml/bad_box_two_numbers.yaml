# expect: :4:40: key 'objects[0].shape.box': expected a list of 3 numbers, got a list of 2
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1]}, pose: {xyz: [0,0,0]}}
