# expect-contains: key 'objects[0].id': expected a string without control characters, got a string with character code 0
name: x
objects:
  - {id: "a\0b", type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
