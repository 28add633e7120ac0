# expect-contains: key 'agents[0].model': expected a built-in robot (pr2, jido, hrp2) or a readable URDF path, got 'robots/' (a directory)
name: x
agents:
  - {id: r, type: robot, model: robots/, pose: {xyz: [0,0,0]}}
