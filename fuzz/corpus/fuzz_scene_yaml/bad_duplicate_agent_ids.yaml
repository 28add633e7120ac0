# expect: :5:10: key 'agents[1].id': expected a unique id (first used at line 4), got duplicate 'h'
name: x
agents:
  - {id: h, type: human, pose: {xyz: [0,0,0]}}
  - {id: h, type: human, pose: {xyz: [1,0,0]}}
