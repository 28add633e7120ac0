# expect-contains: key 'objects[0].shape.sphere.radius': expected a size in (0, 1000] m, got '5000'
name: x
objects:
  - {id: a, type: object, shape: {sphere: {radius: 5000}}, pose: {xyz: [0,0,0]}}
