# expect: :4:5: key 'agents[0].pose': expected a value (required key is missing)
name: x
agents:
  - {id: h, type: human}
