# Thesis S2 (Fig. 4.9): a seated human at the right of the table; turning the head shows more.
name: s2-human-right
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: shelf, type: furniture, shape: {box: [0.4, 1.0, 1.2]}, pose: {xyz: [-1.2, 0.0, 0.6]}}
  - {id: box, type: object, shape: {box: [0.2, 0.2, 0.2]}, pose: {xyz: [-0.3, 0.2, 0.83]}}
agents:
  - {id: human, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.3, -0.75, 0], rpy: [0, 0, 90]}}
