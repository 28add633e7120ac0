# expect: :3:12: key 'workspace': expected a workspace of at most 32000000 cells (enlarge cell or shrink the box), got 30000000000 cells
name: x
workspace: {min: [-50,-50,0], max: [50,50,3], cell: 0.01}
