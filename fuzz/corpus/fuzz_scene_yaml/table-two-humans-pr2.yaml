# Default scene of `manava demo`: two seated humans and a PR2 around a table (thesis Fig. 4.13 set-up).
name: table-two-humans-pr2
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: box, type: object, shape: {box: [0.25, 0.2, 0.25]}, pose: {xyz: [0.1, 0.15, 0.855]}}
  - {id: tape, type: object, shape: {cylinder: {radius: 0.05, height: 0.03}}, pose: {xyz: [0.2, 0.22, 0.745]}, weight: 0.1}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.035, height: 0.25}}, pose: {xyz: [-0.3, -0.1, 0.855], rpy: [0, 0, 0]}}
agents:
  - {id: human1, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.95, 0.3, 0], rpy: [0, 0, 180]}}
  - {id: human2, type: human, posture: sitting, height: 1.65, pose: {xyz: [0.0, 0.85, 0], rpy: [0, 0, -90]}}
  - {id: pr2, type: robot, model: pr2, pose: {xyz: [-1.0, 0, 0], rpy: [0, 0, 0]}, joints: {torso_lift: 0.1}}
