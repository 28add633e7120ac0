# Thesis S5 (Fig. 4.10c,d): HRP2 and a human side by side at one table edge.
name: s5-hrp2-human-side-by-side
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.035, height: 0.25}}, pose: {xyz: [0.0, 0.0, 0.855]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.35, -0.7, 0], rpy: [0, 0, 90]}}
  - {id: hrp2, type: robot, model: hrp2, posture: standing, pose: {xyz: [-0.35, -0.75, 0], rpy: [0, 0, 90]}}
