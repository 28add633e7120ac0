# expect: :2:1: key 'name': expected a value (required key is missing)
workspace: {min: [0,0,0], max: [1,1,1], cell: 0.1}
objects: []
