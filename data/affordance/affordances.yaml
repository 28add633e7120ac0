# Agent-object and agent-location parameters (AffordanceParams, libs/affordance/agent_affordances.h).
# Carry limits are not in the thesis ("the weight information is already provided as the object
# property"): rounded payloads [INTERP] (PR2 arm payload 1.8 kg; Jido and HRP2 assumed).
carry_limit_kg: {human: 10.0, pr2: 1.8, jido: 1.0, hrp2: 2.0}
footprint_human: 0.25   # m, radius of the cylinder standing for the agent on the floor (move-to)
footprint_robot: 0.35
body_height: 1.8        # m, height of that cylinder
# Take from another agent's hand [INTERP]: the holder's grasp is the database grasp whose hand link
# lies within hold_match of the holder's actual hand link and whose approach is within
# hold_match_angle_deg of the direction from that hand link to the object's nearest surface.
hold_match: 0.05
hold_match_angle_deg: 45
