# expect-contains: header line 3: 'element' (an element takes a name and a count)
# Fuzz finding (issue 10, stop 10): an 'element' line without name or count at the end of the file kept Assimp seeking for the rest of the header.
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/ply_bare_element.ply}}, pose: {xyz: [0,0,0]}}
