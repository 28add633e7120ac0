# jido-give with a box on the table between the bottle and the human: the shadow it casts from the
# human's eye is a place where Jido can hide the bottle (jido-give itself has no occluder).
name: jido-hide
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [0.8, 0.6, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: box, type: object, shape: {box: [0.12, 0.3, 0.3]}, pose: {xyz: [0.05, 0.05, 0.88]}}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.035, height: 0.25}}, pose: {xyz: [-0.2, -0.15, 0.855]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.75, 0, 0], rpy: [0, 0, 180]}}
  - {id: jido, type: robot, model: jido, pose: {xyz: [-0.75, 0, 0], rpy: [0, 0, 0]}}
