# expect: :4:80: key 'objects[0].weight': expected a number >= 0, got '-1'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}, weight: -1}
