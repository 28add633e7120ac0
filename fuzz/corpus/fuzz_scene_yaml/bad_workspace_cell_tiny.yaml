# expect-contains: key 'workspace.cell': expected a cell size in [0.001, 10] m, got '1e-300'
name: x
workspace: {min: [0,0,0], max: [1,1,1], cell: 1e-300}
