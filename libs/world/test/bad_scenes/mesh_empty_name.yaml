# expect-contains: key 'objects[0].shape.mesh.file': expected a mesh file name, got an empty string
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: ""}}, pose: {xyz: [0,0,0]}}
