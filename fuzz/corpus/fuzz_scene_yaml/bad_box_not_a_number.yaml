# expect: :4:43: key 'objects[0].shape.box[1]': expected a number, got 'wide'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,wide,1]}, pose: {xyz: [0,0,0]}}
