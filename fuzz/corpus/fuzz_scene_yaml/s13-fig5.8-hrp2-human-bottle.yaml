# Thesis S13 (Fig. 5.8/5.9): HRP2 and a human face to face with a bottle; 144 000 cells.
name: s13-hrp2-human-bottle
workspace: {min: [-1.5, -1.2, 0.0], max: [1.5, 1.2, 2.0], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.0, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.035, height: 0.25}}, pose: {xyz: [-0.3, 0.0, 0.855]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.85, 0, 0], rpy: [0, 0, 180]}}
  - {id: hrp2, type: robot, model: hrp2, posture: standing, pose: {xyz: [-0.85, 0, 0], rpy: [0, 0, 0]}}
