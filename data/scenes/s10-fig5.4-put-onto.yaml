# Thesis S10 (Fig. 5.4): a human in the middle, a table and a box; both tops are support places
# the human reaches from where he is, at Arm_Effort (§5.2.2). The human sits at the middle of the
# table's long side, 0.45 m from its edge (his thighs clear it), the box near his side of the table
# (reconstruction: the figure shows part of the table top and the box top within his reach).
name: s10-put-onto
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: box, type: object, shape: {box: [0.3, 0.3, 0.2]}, pose: {xyz: [0.0, 0.1, 0.83]}, graspable: false}
agents:
  - {id: human, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.0, 0.85, 0], rpy: [0, 0, -90]}}
