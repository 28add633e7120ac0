# expect-contains: key 'objects[0].pose.xyz[0]': expected a coordinate within [-1000, 1000] m, got '1e12'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [1e12,0,0]}}
