# Thesis S11 (Fig. 5.5): a human on the right and a waste bin on the floor; the bin's open top is a
# put-into place the human reaches from where he is, at Arm_Effort (§5.2.2). The human sits with
# the bin beside his right hip (reconstruction: a standing human's shoulder is 1.1 m above the
# 0.35 m rim, beyond an arm's 0.68 m, so the figure's Arm_Effort result needs him seated by it).
name: s11-trashbin
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: trashbin, type: furniture, shape: {mesh: {file: ../meshes/trashbin.obj}}, pose: {xyz: [0.0, 0.0, 0.0]}, container: true}
  - {id: table, type: furniture, shape: {box: [0.6, 0.6, 0.73]}, pose: {xyz: [0.0, 0.8, 0.365]}}
agents:
  - {id: human, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.2, -0.3, 0], rpy: [0, 0, 180]}}
