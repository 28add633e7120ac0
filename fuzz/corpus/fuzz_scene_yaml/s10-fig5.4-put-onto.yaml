# Thesis S10 (Fig. 5.4): a human in the middle, a table and a box; both tops are support places.
name: s10-put-onto
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: box, type: object, shape: {box: [0.3, 0.3, 0.2]}, pose: {xyz: [0.0, 0.1, 0.83]}, graspable: false}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.0, -0.75, 0], rpy: [0, 0, 90]}}
