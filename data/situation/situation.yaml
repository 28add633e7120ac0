# Situation assessment parameters (docs/facts.md). Every key is optional; the defaults are these
# values. Sources: spec ch04-05 §2.8–2.10 and original_code_parameters.md §13.
motion:
  t2: 1.0               # s of continuous non-change before not_moving (original code: 1000 ms)
  t3: 1.0               # s of continuous change before moving/turning (original code: 1000 ms)
  smoothing_frames: 3   # frames averaged before the change test (noise filter)
  thresholds:
    whole_body_position: 0.01       # m per axis
    whole_body_orientation_deg: 1.0
    torso_orientation_deg: 1.0
    head_orientation_deg: 0.2
    hand_position: 0.005            # m per axis
    object_position: 0.01           # m per axis
    object_orientation_deg: 1.0
objects:
  on_gap: 0.03          # m: first collision moving down within this -> isOn (original code lowers 3 cm)
  inside_tolerance: 0.005
  sweep_samples: 5      # vertical sweep rays per axis over the footprint
  floor_height: 0.0
  next_to_factor: 1.0   # SPARK isNextTo: centre distance < factor x larger xy extent
directions:
  front_deg: 67.5
  behind_deg: 112.5
  side_min_deg: 22.5
  side_max_deg: 157.5
  near_distance: 1.0
  far_distance: 5.0
agents:
  hand_contact_distance: 0.02   # m (thesis ~2 cm)
  sitting_fraction: 0.5         # of the sitting posture's hip/knee bend (45 deg for the human)
  rest_arm_angle_deg: 25.0
  rest_arm_stretch: 0.9
  attention_foa_deg: 20.0       # human focus of attention (horizontal), vertical 0.75x
  attention_range: 4.0
  pointing_tolerance_deg: 20.0
  pointing_stretch: 0.9
  proxemics: {intimate: 0.45, personal: 1.2, social: 3.6}
beliefs:
  predicates: [isOn, isIn, isInHandOf, isFloating]   # copied into an agent's beliefs when it perceives the subject
  learn_from_absence: true      # seeing the believed place empty drops the location beliefs
  absence_view_fraction: 0.5    # of the cells of the last perceived box in the No_Effort see map
