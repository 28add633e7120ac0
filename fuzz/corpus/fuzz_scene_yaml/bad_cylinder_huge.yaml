# expect-contains: key 'objects[0].shape.cylinder.height': expected a size in (0, 1000] m, got '1e9'
name: x
objects:
  - {id: a, type: object, shape: {cylinder: {radius: 1, height: 1e9}}, pose: {xyz: [0,0,0]}}
