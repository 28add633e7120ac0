# expect: :4:34: key 'objects[0].shape': expected exactly one of box, cylinder, sphere, mesh, got 2 shape kinds
name: x
objects:
  - {id: a, type: object, shape: {box: [1,1,1], sphere: {radius: 1}}, pose: {xyz: [0,0,0]}}
