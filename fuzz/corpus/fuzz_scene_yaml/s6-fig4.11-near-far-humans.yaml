# Thesis S6 (Fig. 4.11): the same human seated close to the table edge and farther away. Closer, the
# torso hits the table edge early, so leaning reaches less of the table.
name: s6-near-far-humans
workspace: {min: [-1.5, -1.6, 0.0], max: [1.5, 1.6, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [0.9, 3.0, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
agents:
  - {id: human_close, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.62, -0.8, 0], rpy: [0, 0, 180]}}
  - {id: human_far, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.85, 0.8, 0], rpy: [0, 0, 180]}}
