# expect: :4:35: key 'agents[0].posture': expected a posture of human(1.75 m) (sitting, standing), got 'kneeling'
name: x
agents:
  - {id: h, type: human, posture: kneeling, pose: {xyz: [0,0,0]}}
