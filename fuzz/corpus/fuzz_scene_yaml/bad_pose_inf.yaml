# expect: :4:67: key 'objects[0].pose.xyz[2]': expected a finite number, got '.inf'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,.inf]}}
