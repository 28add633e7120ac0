# expect-contains: expected a readable mesh file, got '/dev/zero' (a character device)
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: /dev/zero}}, pose: {xyz: [0,0,0]}}
