# Thesis S1 (Fig. 4.2, 4.8, 4.12): a seated human and HRP2 face to face across a table, with two side
# tables of different heights on either side of the human. Workspace 3 x 3 x 2.5 m at 5 cm.
name: s1-human-hrp2-table
description: Arm-effort reach of the two agents does not meet on the table; with the torso it does.
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.0, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: side_table_low, type: furniture, shape: {box: [0.5, 0.5, 0.5]}, pose: {xyz: [1.0, 0.85, 0.25]}}
  - {id: side_table_high, type: furniture, shape: {box: [0.5, 0.5, 0.8]}, pose: {xyz: [1.0, -0.85, 0.4]}}
  - {id: cup, type: object, shape: {cylinder: {radius: 0.04, height: 0.1}}, pose: {xyz: [0.0, 0.1, 0.78]}}
agents:
  - {id: human, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.85, 0, 0], rpy: [0, 0, 180]}}
  - {id: hrp2, type: robot, model: hrp2, posture: standing, pose: {xyz: [-0.8, 0, 0], rpy: [0, 0, 0]}}
