# expect-contains: key 'workspace': expected a workspace of at most 32000000 cells (enlarge cell or shrink the box), got 640000000000 cells
name: x
workspace: {min: [-1000,-1000,0], max: [1000,1000,20], cell: 0.05}
