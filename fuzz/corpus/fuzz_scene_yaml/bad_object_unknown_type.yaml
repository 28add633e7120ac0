# expect: :4:19: key 'objects[0].type': expected one of object, furniture, got 'gadget'
name: x
objects:
  - {id: a, type: gadget, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
