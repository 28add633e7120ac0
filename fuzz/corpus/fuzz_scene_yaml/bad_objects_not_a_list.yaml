# expect: :3:10: key 'objects': expected a list, got a mapping
name: x
objects: {id: a}
