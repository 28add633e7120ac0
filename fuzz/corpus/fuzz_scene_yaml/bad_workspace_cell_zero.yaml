# expect: :3:47: key 'workspace.cell': expected a number > 0, got '0'
name: x
workspace: {min: [0,0,0], max: [1,1,1], cell: 0}
