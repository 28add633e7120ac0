# Thesis S15 (Fig. 5.17/5.18): a yellow cube under an upside-down "surprise box", inside a waste bin
# that stands on a table; a toy dog and a grey tape also on the table.
name: s15-surprise-box
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: trashbin, type: furniture, shape: {mesh: {file: ../meshes/trashbin.obj}}, pose: {xyz: [-0.3, 0.0, 0.73]}, container: true}
  - {id: yellow_cube, type: object, shape: {box: [0.05, 0.05, 0.05]}, pose: {xyz: [-0.3, 0.0, 0.766]}}
  - {id: surprise_box, type: object, shape: {mesh: {file: ../meshes/trashbin.obj, scale: [0.6, 0.6, 0.4]}}, pose: {xyz: [-0.3, 0.0, 0.88], rpy: [180, 0, 0]}}
  - {id: toy_dog, type: object, shape: {box: [0.15, 0.06, 0.1]}, pose: {xyz: [0.2, 0.2, 0.78]}}
  - {id: grey_tape, type: object, shape: {cylinder: {radius: 0.05, height: 0.03}}, pose: {xyz: [0.25, -0.2, 0.745]}}
agents:
  - {id: human, type: human, posture: standing, height: 1.75, pose: {xyz: [0.9, 0, 0], rpy: [0, 0, 180]}}
