# expect: :4:65: key 'objects[0].pose.xyz[1]': expected a finite number, got '.nan'
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,.nan,0]}}
