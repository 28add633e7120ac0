# Thesis S3 (Fig. 4.10a): a human and the single-arm Jido; their common reach gives hand-over places.
name: s3-human-jido
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [0.8, 0.6, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.75, 0, 0], rpy: [0, 0, 180]}}
  - {id: jido, type: robot, model: jido, pose: {xyz: [-0.75, 0, 0], rpy: [0, 0, 0]}}
