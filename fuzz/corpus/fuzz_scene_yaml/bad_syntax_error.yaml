# expect: :4:1: expected valid YAML, got end of map flow not found
name: x
objects: [ {id: a, type: object
