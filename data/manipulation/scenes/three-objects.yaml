# Three small objects near the robot's edge of a table, out of the seated human's reach
# (thesis Fig. 7.17: sequential make-accessible; B7). The toy lies on its side (Figs. 7.16 / 7.20).
name: three-objects
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: cup, type: object, shape: {cylinder: {radius: 0.03, height: 0.10}}, pose: {xyz: [-0.45, -0.15, 0.78]}}
  - {id: can, type: object, shape: {cylinder: {radius: 0.033, height: 0.12}}, pose: {xyz: [-0.45, 0.05, 0.79]}}
  - {id: toy, type: object, shape: {box: [0.06, 0.05, 0.16]}, pose: {xyz: [-0.4, 0.25, 0.755], rpy: [90, 0, 0]}}
agents:
  - {id: human1, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.95, 0.1, 0], rpy: [0, 0, 180]}}
  - {id: pr2, type: robot, model: pr2, pose: {xyz: [-1.0, 0, 0], rpy: [0, 0, 0]}, joints: {torso_lift: 0.3}}
