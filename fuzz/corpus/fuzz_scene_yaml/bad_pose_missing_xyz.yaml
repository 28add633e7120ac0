# expect: :4:56: key 'objects[0].pose.xyz': expected a value (required key is missing)
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {rpy: [0,0,90]}}
