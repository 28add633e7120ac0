# Attention behaviours of the robot (thesis §5.4.3, spec A23; docs/facts.md "Attention behaviours").
# A behaviour is a list of phases. Each phase looks at the first of its `look_at` terms that
# resolves, and ends when its `until` fact holds (counted after min_s in the phase) or, with max_s,
# on time-out: `next` goes on (the outcome becomes approximate), `fail` ends the behaviour
# (timeout), `stay` keeps looking. Terms: a role (human, robot, target) or fact patterns on the
# robot's facts, "pred(subject[.part][, target])[=value]" joined by " & ", where ? is what the
# gaze goes to (an entity in the target slot, a body part in the part slot) and * is anything;
# a prefix "human:" reads that agent's beliefs instead of the robot's facts.
# The windows are ours [INTERP]: the thesis gives none.

# Share attention: "look at, where the human is looking"; a pointing hand tells it too; with
# neither (or when the human looks at the robot) look at the human.
share:
  - phase: share
    look_at: ["isLookingAt(human, ?)", "isPointingAt(human, ?)", human]

# Fetch attention (Fig 5.19, HRP2 showing an object): look at the human to engage them, then at
# the object until they look at it too.
fetch:
  - {phase: engage, look_at: [human], until: "isLookingAt(human, robot)", min_s: 0.5, max_s: 4.0, on_timeout: next}
  - {phase: show, look_at: [target], until: "isLookingAt(human, target)", min_s: 0.5, max_s: 6.0, on_timeout: fail}

# Focus attention: "look at the human's hand if it is in manipulation state"; a hand that holds
# something first.
focus:
  - phase: focus
    look_at: ["hasHandMode(human.?)=manipulation & isHolding(human.?, *)", "hasHandMode(human.?)=manipulation"]
