# Thesis S8 (Fig. 4.15/4.16): a human on a sofa; the object lies on a table out of reach, so only
# moving (Displacement effort) reaches it.
name: s8-sofa-displacement
workspace: {min: [-2.0, -2.0, 0.0], max: [2.0, 2.0, 2.5], cell: 0.05}
objects:
  - {id: sofa_seat, type: furniture, shape: {box: [0.6, 1.6, 0.4]}, pose: {xyz: [1.45, 0.0, 0.2]}}
  - {id: sofa_back, type: furniture, shape: {box: [0.15, 1.6, 0.9]}, pose: {xyz: [1.85, 0.0, 0.45]}}
  - {id: table, type: furniture, shape: {box: [0.8, 0.8, 0.73]}, pose: {xyz: [-0.6, -0.8, 0.365]}}
  - {id: toy, type: object, shape: {box: [0.1, 0.1, 0.1]}, pose: {xyz: [-0.6, -0.8, 0.78]}}
agents:
  - {id: human, type: human, posture: sitting, height: 1.75, pose: {xyz: [1.45, 0.0, 0], rpy: [0, 0, 180]}}
  - {id: pr2, type: robot, model: pr2, pose: {xyz: [-1.5, 0.4, 0], rpy: [0, 0, 0]}}
