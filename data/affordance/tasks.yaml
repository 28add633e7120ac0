# Agent–agent basic tasks (thesis §5.2.4, Eq. 5.1–5.4; default constraint sets: spec ch04-05 A14
# [INTERP from §5.2.4 + ch. 7/10]). docs/affordance.md "Tasks" explains every key.
#   domain:  free (held in space: give, show) | support (put down on a support plane; ambiguity 20)
#   kind:    cooperative (the target's maps grow by 2·l, §5.2.4.1) |
#            competitive (the object rises l above its support cell: the target's map grows
#            downwards by l before its complement is taken, ambiguity 18)
#   constraints: {agent: performer|target, ability: see|reach, value: true|false[, effort: <level>]}
#            treated as a conjunction (Eq. 5.5); without `effort` the level comes from the
#            least-effort loop (or the caller). value false = not in the map (ambiguity 19);
#            hidden (see only) = not seen and occluded: in the field of view of one of the agent's
#            see states up to the level, its line of sight blocked (not merely out of view);
#            harder = not in the map at the level the agent needs for the task's object now
#            ("harder to reach than now", ch. 10; no `effort`; no object or beyond reach: empty).
#   weights: {criterion: weight} over the registered criteria comfort (the target sees and reaches
#            it with less effort), object (close to the object's current place), performer (close
#            to the performer's shoulder); a negative weight prefers the opposite (ambiguity 21).
# Evaluation parameters (TaskParams): cooperative growth radius = grow_factor x l (§5.2.4.1: 2),
# competitive column height = shrink_factor x l (ambiguity 18 [INTERP]: 1), candidates kept (0: all).
params: {grow_factor: 2.0, shrink_factor: 1.0, max_candidates: 0}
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
  hide:                    # Fig. 5.9: not seen (occluded or out of view) at the loop's effort
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: see, value: false}
    weights: {object: 1.0, performer: 0.5}
  hide-behind:             # hide behind an occluder: hidden from the target's eye even turning the head
    domain: support        # (the manipulation planner's hide: its final ray test ignores the field of view)
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: see, value: false}
      - {agent: target, ability: see, value: hidden, effort: Head}
    weights: {object: 1.0, performer: 0.5}
  put-away:                # ch. 10 eq. 10.34: harder for the target to reach than now, still visible
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: reach, value: harder}
      - {agent: target, ability: see, value: true}
    weights: {object: 1.0, performer: 0.5}
  hide-away:               # ch. 10 eq. 10.36: harder to reach than now and hidden
    domain: support
    kind: competitive
    constraints:
      - {agent: performer, ability: reach, value: true}
      - {agent: target, ability: see, value: false}
      - {agent: target, ability: see, value: hidden, effort: Head}
      - {agent: target, ability: reach, value: harder}
    weights: {object: 1.0, performer: 0.5}
