# expect: :3:18: key 'workspace.min': expected a list of 3 numbers, got a list of 2
name: x
workspace: {min: [0,0], max: [1,1,1], cell: 0.1}
