# Thesis S7 (Fig. 4.13/4.14): two seated humans and a PR2 around a table. A small tape hides behind
# a low box from the right human (seated it stays in the box's shadow; standing it shows); a black tape
# lies far on the table in front of the middle human.
name: s7-two-humans-pr2-tapes
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: box, type: object, shape: {box: [0.12, 0.3, 0.15]}, pose: {xyz: [0.05, -0.05, 0.805]}}
  - {id: small_tape, type: object, shape: {cylinder: {radius: 0.03, height: 0.03}}, pose: {xyz: [-0.22, -0.05, 0.745]}, weight: 0.05}
  - {id: black_tape, type: object, shape: {cylinder: {radius: 0.05, height: 0.03}}, pose: {xyz: [-0.1, 0.05, 0.745]}, weight: 0.1}
agents:
  - {id: human_right, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.95, -0.05, 0], rpy: [0, 0, 180]}}
  - {id: human_middle, type: human, posture: sitting, height: 1.70, pose: {xyz: [0.0, 0.85, 0], rpy: [0, 0, -90]}}
  - {id: pr2, type: robot, model: pr2, pose: {xyz: [-1.0, 0, 0], rpy: [0, 0, 0]}, joints: {torso_lift: 0.1}}
