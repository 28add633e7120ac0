# expect: :4:50: key 'id': expected each key once per mapping, got a duplicate key
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, id: b, pose: {xyz: [0,0,0]}}
