# Thesis Appendix B: "Let's compete" — PR2 and a human competitor assess the living room before and
# after two players move things (grey tape, Jido tape, white box on the table).
name: appb-competition-game
workspace: {min: [-2.0, -2.0, 0.0], max: [2.0, 2.0, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: shelf, type: furniture, shape: {box: [0.4, 1.2, 1.0]}, pose: {xyz: [0.0, 1.7, 0.5]}}
  - {id: white_box, type: object, shape: {box: [0.3, 0.2, 0.25]}, pose: {xyz: [0.0, 0.0, 0.855]}, graspable: false}
  - {id: grey_tape, type: object, shape: {cylinder: {radius: 0.05, height: 0.03}}, pose: {xyz: [0.3, -0.2, 0.745]}}
  - {id: jido_tape, type: object, shape: {cylinder: {radius: 0.05, height: 0.04}}, pose: {xyz: [-0.25, 0.15, 0.75]}}
agents:
  - {id: romain, type: human, posture: standing, height: 1.80, pose: {xyz: [1.0, 0.2, 0], rpy: [0, 0, 180]}}
  - {id: filip, type: human, posture: standing, height: 1.78, pose: {xyz: [0.0, -0.9, 0], rpy: [0, 0, 90]}}
  - {id: competitor, type: human, posture: standing, height: 1.65, pose: {xyz: [-0.6, 1.0, 0], rpy: [0, 0, -60]}}
  - {id: pr2, type: robot, model: pr2, pose: {xyz: [-1.1, 0, 0], rpy: [0, 0, 0]}, joints: {torso_lift: 0.1}}
