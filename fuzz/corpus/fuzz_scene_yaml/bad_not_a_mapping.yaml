# expect: :2:1: expected a scene mapping (name, workspace, objects, agents), got a list of 2
- just
- a list
