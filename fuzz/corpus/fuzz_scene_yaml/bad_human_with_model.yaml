# expect: :4:33: key 'agents[0].model': expected no model for a human (the human is built in; use height), got 'pr2'
name: x
agents:
  - {id: h, type: human, model: pr2, pose: {xyz: [0,0,0]}}
