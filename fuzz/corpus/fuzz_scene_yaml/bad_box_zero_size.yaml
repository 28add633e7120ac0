# expect: :4:43: key 'objects[0].shape.box[1]': expected a number > 0, got '0'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,0,1]}, pose: {xyz: [0,0,0]}}
