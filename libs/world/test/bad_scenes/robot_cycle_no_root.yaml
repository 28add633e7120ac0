# expect-contains: robots/cycle_no_root.urdf: key 'link 'a'': expected a kinematic tree (each link the child of one joint, no cycles), got joints whose parent and child links form a cycle through 'a'
# Fuzz finding (issue 10, fuzz_urdf): a joint cycle without a root link leaked inside urdf::parseURDF; cycles are now refused before urdfdom reads the file.
name: x
agents:
  - {id: r, type: robot, model: robots/cycle_no_root.urdf, pose: {xyz: [0,0,0]}}
