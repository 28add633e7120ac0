# expect: :4:76: key 'objects[0].pose.rpy': expected a list of 3 numbers, got 'ninety'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0], rpy: ninety}}
