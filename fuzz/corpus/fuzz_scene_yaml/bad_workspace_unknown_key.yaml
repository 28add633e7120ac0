# expect: :3:41: key 'workspace.size': expected one of the keys min, max, cell, got unknown key 'size'
name: x
workspace: {min: [0,0,0], max: [1,1,1], size: 0.1}
