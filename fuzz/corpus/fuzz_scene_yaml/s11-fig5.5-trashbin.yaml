# Thesis S11 (Fig. 5.5): a human on the right and a waste bin; the bin's open top is a put-into place.
name: s11-trashbin
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: trashbin, type: furniture, shape: {mesh: {file: ../meshes/trashbin.obj}}, pose: {xyz: [0.0, 0.0, 0.0]}, container: true}
  - {id: table, type: furniture, shape: {box: [0.6, 0.6, 0.73]}, pose: {xyz: [0.0, 0.8, 0.365]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.6, 0.0, 0], rpy: [0, 0, 180]}}
