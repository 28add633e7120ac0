# expect: :4:27: key 'objects[0].colour': expected one of the keys id, type, shape, pose, weight, graspable, support, container, color, got unknown key 'colour'
name: x
objects:
  - {id: a, type: object, colour: red, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
