# A simple anthropomorphic human hand for grasp synthesis (docs/affordance.md "Hand models").
# Lengths in metres. Two grasp modes, each a pair of opposing pads ahead of a palm box:
#  - power: the four fingers (one pad as wide as the hand) against the thumb, the palm against the
#    object; every finger line across the hand's breadth must meet the object.
#  - precision: a pinch of the thumb against index and middle fingertips; weak, so only for light
#    objects in a hand-over.
# Sizes: adult hand breadth ~0.085-0.09 m, hand length ~0.19 m, finger length ~0.08-0.1 m
# (anthropometric tables, 50th percentile adults) [INTERP: rounded, documented choice].
name: human
tool_offset: 0.0        # the "hand link" of the human model is taken at the palm face
clearance: 0.002        # pads kept 2 mm off the contacts in the collision test
hand_clearance: 0.01    # two hands in a hand-over keep 1 cm apart (Eq. 7.5 with a margin)
modes:
  - type: power
    min_opening: 0.02
    max_opening: 0.10
    finger_depth: 0.09     # palm face to fingertips
    finger_width: 0.088    # hand breadth
    finger_thickness: 0.02
    palm: [0.03, 0.12, 0.088]
    friction: 0.5
    palm_gap: 0.02
    breadth_lines: 4       # one per finger
  - type: precision
    min_opening: 0.005
    max_opening: 0.08
    finger_depth: 0.09
    finger_width: 0.035    # index + middle fingertips
    finger_thickness: 0.02
    palm: [0.03, 0.12, 0.088]
    friction: 0.5
    depths: [0.012]        # fingertip pads
    max_weight_kg: 0.25    # heavier objects are handed over in a power grasp
