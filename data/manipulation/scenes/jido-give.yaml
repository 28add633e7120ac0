# Jido hands a bottle to a standing human across a small table (thesis Fig. 7.14 set-up).
name: jido-give
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [0.8, 0.6, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.035, height: 0.25}}, pose: {xyz: [-0.2, -0.1, 0.855]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.75, 0, 0], rpy: [0, 0, 180]}}
  - {id: jido, type: robot, model: jido, pose: {xyz: [-0.75, 0, 0], rpy: [0, 0, 0]}}
