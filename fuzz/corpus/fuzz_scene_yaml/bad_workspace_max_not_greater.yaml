# expect: :3:32: key 'workspace.max': expected max > min on every axis (min is [0, 0, 0]), got [1, 0, 1]
name: x
workspace: {min: [0,0,0], max: [1,0,1], cell: 0.1}
