# expect: :6:10: key 'agents[0].id': expected a unique id (first used at line 4), got duplicate 'bob'
name: x
objects:
  - {id: bob, type: object, shape: {box: [1,1,1]}, pose: {xyz: [0,0,0]}}
agents:
  - {id: bob, type: human, pose: {xyz: [2,0,0]}}
