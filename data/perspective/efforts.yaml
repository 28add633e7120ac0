# Effort hierarchy and virtual states of the perspective engine (thesis §4.4, Fig. 4.5(a), Fig. 4.7).
# Levels 0..5 in row order (spec ch04-05 §1.11 [INTERP]); names are the JSON spellings.
levels:
  see: [No_Effort, Head, Head_Torso, Whole_Body, Displacement, No_Possible_Known]
  reach: [No_Effort, Arm, Arm_Torso, Whole_Body, Displacement, No_Possible_Known]
# Virtual states (Fig. 4.7 codes). Each state: ability, effort level, the enabling actions in order,
# and its recipe: posture (current | standing), head (current | straight | left | right),
# torso (current | left | right: turn until collision or waist-yaw limit), lean (true: lean forward
# in steps until upper-torso collision or waist-pitch limit). Effort mapping: spec §1.12 [INTERP];
# the lean see-states (L_T, S_L_T) follow ambiguity §7.10 and original_code_parameters.md §6.1.
# head: up tilts the head to its upper limit looking straight ahead (Eq. 4.5 lists Tilt_Head among
# the Head efforts; the thesis figures only show turns): T_H_U, S_T_H_U.
states:
  - {code: C,        ability: see, level: 0, actions: [],                                           posture: current,  head: current,  torso: current, lean: false}
  - {code: T_H_S,    ability: see, level: 1, actions: [turn_head_straight],                         posture: current,  head: straight, torso: current, lean: false}
  - {code: T_H_L,    ability: see, level: 1, actions: [turn_head_left],                             posture: current,  head: left,     torso: current, lean: false}
  - {code: T_H_R,    ability: see, level: 1, actions: [turn_head_right],                            posture: current,  head: right,    torso: current, lean: false}
  - {code: T_H_U,    ability: see, level: 1, actions: [tilt_head_up],                               posture: current,  head: up,       torso: current, lean: false}
  - {code: T_T_H_L,  ability: see, level: 2, actions: [turn_torso_left, turn_head_left],            posture: current,  head: left,     torso: left,    lean: false}
  - {code: T_T_H_R,  ability: see, level: 2, actions: [turn_torso_right, turn_head_right],          posture: current,  head: right,    torso: right,   lean: false}
  - {code: L_T,      ability: see, level: 2, actions: [lean_forward],                               posture: current,  head: straight, torso: current, lean: true}
  - {code: S_C,      ability: see, level: 3, actions: [stand_up],                                   posture: standing, head: current,  torso: current, lean: false}
  - {code: S_T_H_S,  ability: see, level: 3, actions: [stand_up, turn_head_straight],               posture: standing, head: straight, torso: current, lean: false}
  - {code: S_T_H_L,  ability: see, level: 3, actions: [stand_up, turn_head_left],                   posture: standing, head: left,     torso: current, lean: false}
  - {code: S_T_H_R,  ability: see, level: 3, actions: [stand_up, turn_head_right],                  posture: standing, head: right,    torso: current, lean: false}
  - {code: S_T_H_U,  ability: see, level: 3, actions: [stand_up, tilt_head_up],                     posture: standing, head: up,       torso: current, lean: false}
  - {code: S_T_T_H_L, ability: see, level: 3, actions: [stand_up, turn_torso_left, turn_head_left], posture: standing, head: left,     torso: left,    lean: false}
  - {code: S_T_T_H_R, ability: see, level: 3, actions: [stand_up, turn_torso_right, turn_head_right], posture: standing, head: right,  torso: right,   lean: false}
  - {code: S_L_T,    ability: see, level: 3, actions: [stand_up, lean_forward],                     posture: standing, head: straight, torso: current, lean: true}
  - {code: C,        ability: reach, level: 1, actions: [stretch_out_arm],                          posture: current,  torso: current, lean: false}
  - {code: L_T,      ability: reach, level: 2, actions: [lean_forward],                             posture: current,  torso: current, lean: true}
  - {code: T_T_L,    ability: reach, level: 2, actions: [turn_torso_left],                          posture: current,  torso: left,    lean: false}
  - {code: T_T_R,    ability: reach, level: 2, actions: [turn_torso_right],                         posture: current,  torso: right,   lean: false}
  - {code: T_T_L_L,  ability: reach, level: 2, actions: [turn_torso_left, lean_forward],            posture: current,  torso: left,    lean: true}
  - {code: T_T_R_L,  ability: reach, level: 2, actions: [turn_torso_right, lean_forward],           posture: current,  torso: right,   lean: true}
  - {code: S_C,      ability: reach, level: 3, actions: [stand_up],                                 posture: standing, torso: current, lean: false}
  - {code: S_L_T,    ability: reach, level: 3, actions: [stand_up, lean_forward],                   posture: standing, torso: current, lean: true}
  - {code: S_T_T_L,  ability: reach, level: 3, actions: [stand_up, turn_torso_left],                posture: standing, torso: left,    lean: false}
  - {code: S_T_T_R,  ability: reach, level: 3, actions: [stand_up, turn_torso_right],               posture: standing, torso: right,   lean: false}
  - {code: S_T_T_L_L, ability: reach, level: 3, actions: [stand_up, turn_torso_left, lean_forward], posture: standing, torso: left,    lean: true}
  - {code: S_T_T_R_L, ability: reach, level: 3, actions: [stand_up, turn_torso_right, lean_forward], posture: standing, torso: right,  lean: true}
