# expect: :3:1: key 'name': expected each key once per mapping, got a duplicate key
name: x
name: y
