# expect: :5:10: key 'objects[1].id': expected a unique id (first used at line 4), got duplicate 'a'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [2,0,0]}}
