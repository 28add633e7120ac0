# expect-contains: key 'objects[0].shape.box[0]': expected a size in (0, 1000] m, got '1e200'
name: x
objects:
  - {id: a, type: object, shape: {box: [1e200, 1, 1]}, pose: {xyz: [0,0,0]}}
