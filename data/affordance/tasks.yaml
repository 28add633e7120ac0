# Agent–agent basic tasks (thesis §5.2.4, Eq. 5.1–5.4; default constraint sets: spec ch04-05 A14
# [INTERP from §5.2.4 + ch. 7/10]). docs/affordance.md "Tasks" explains every key.
#   domain:  free (held in space: give, show) | support (put down on a support plane; ambiguity 20)
#   kind:    cooperative (the target's maps grow by 2·l, §5.2.4.1) |
#            competitive (the object rises l above its support cell: the target's map grows
#            downwards by l before its complement is taken, ambiguity 18)
#   constraints: {agent: performer|target, ability: see|reach, value: true|false[, effort: <level>]}
#            treated as a conjunction (Eq. 5.5); without `effort` the level comes from the
#            least-effort loop (or the caller). value false = not in the map (ambiguity 19).
#   weights: {criterion: weight} over the registered criteria comfort (the target sees and reaches
#            it with less effort), object (close to the object's current place), performer (close
#            to the performer's shoulder); a negative weight prefers the opposite (ambiguity 21).
tasks:
  give:
    domain: free
    kind: cooperative
    constraints:
      - {agent: target, ability: see, value: true}
      - {agent: target, ability: reach, value: true}
      - {agent: performer, ability: see, value: true}
      - {agent: performer, ability: reach, value: true}
    weights: {comfort: 1.0, performer: 0.5, object: 0.25}
  show:
    domain: free
    kind: cooperative
    constraints:
      - {agent: target, ability: see, value: true}
      - {agent: performer, ability: see, value: true}
      - {agent: performer, ability: reach, value: true}
    weights: {comfort: 1.0, performer: 0.5, object: 0.25}
  make-accessible:
    domain: support
    kind: cooperative
    constraints:
      - {agent: target, ability: see, value: true}
      - {agent: target, ability: reach, value: true}
      - {agent: performer, ability: reach, value: true}
    weights: {comfort: 1.0, object: 0.5}
  hide:
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: see, value: false}
    weights: {object: 1.0, performer: 0.5}
  put-away:
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: reach, value: false}
    weights: {object: 1.0, performer: 0.5}
  hide-away:
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: see, value: false}
      - {agent: target, ability: reach, value: false}
    weights: {object: 1.0, performer: 0.5}
