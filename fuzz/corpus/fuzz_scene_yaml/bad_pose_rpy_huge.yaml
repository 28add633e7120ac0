# expect-contains: key 'objects[0].pose.rpy[2]': expected an angle within [-3600, 3600] deg, got '1e30'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0], rpy: [0, 0, 1e30]}}
