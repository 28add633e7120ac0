# expect: :4:34: key 'agents[0].height': expected a stature between 1.0 and 2.3 m, got '0.4'
name: x
agents:
  - {id: h, type: human, height: 0.4, pose: {xyz: [0,0,0]}}
