# expect: :4:1: key 'objets': expected one of the keys name, description, workspace, objects, agents, source, got unknown key 'objets'
name: x
workspace: {min: [0,0,0], max: [1,1,1], cell: 0.1}
objets: []
