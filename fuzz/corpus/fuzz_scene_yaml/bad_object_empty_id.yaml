# expect: :4:10: key 'objects[0].id': expected a non-empty id, got an empty string
name: x
objects:
  - {id: '', type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
