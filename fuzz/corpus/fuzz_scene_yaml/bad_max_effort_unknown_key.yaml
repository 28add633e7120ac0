# expect: :4:61: key 'agents[0].max_effort.look': expected one of the keys see, reach, got unknown key 'look'
name: x
agents:
  - {id: h, type: human, pose: {xyz: [0,0,0]}, max_effort: {look: Head}}
