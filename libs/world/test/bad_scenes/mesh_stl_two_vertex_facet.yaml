# expect-contains: got 'meshes/stl_two_vertex_facet.stl': a file Assimp cannot read: STL: Invalid number of vertices
# Found beside the fuzz findings of stop 10: Assimp refuses it but leaks the mesh it was building (fuzz/lsan.supp).
name: x
objects:
  - {id: a, type: object, shape: {mesh: {file: meshes/stl_two_vertex_facet.stl}}, pose: {xyz: [0,0,0]}}
