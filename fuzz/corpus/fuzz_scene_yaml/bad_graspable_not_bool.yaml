# expect: :4:83: key 'objects[0].graspable': expected true or false, got 'maybe'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}, graspable: maybe}
