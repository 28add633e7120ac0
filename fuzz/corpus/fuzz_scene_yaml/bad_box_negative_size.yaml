# expect: :4:45: key 'objects[0].shape.box[2]': expected a number > 0, got '-2'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,-2]}, pose: {xyz: [0,0,0]}}
