# expect: : expected a scene mapping (name, workspace, objects, agents), got nothing
