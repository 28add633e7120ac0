# expect-contains: key 'workspace.max[0]': expected a coordinate within [-1000, 1000] m, got '2e200'
name: x
workspace: {min: [0,0,0], max: [2e200,1,1], cell: 0.05}
