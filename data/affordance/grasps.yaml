# Grasp synthesis and stable placements (GraspParams, libs/affordance/object_database.h; docs/affordance.md).
# Defaults: the original grasp planner and gpCompute_stable_placements (spec ch07 §1.5 and §3).
positions: 600          # surface samples (PR2 code 1000, SAHand 600)
directions: 12          # approach directions around each closing axis (30 deg apart)
max_grasps: 80          # gpReduce_grasp_list_size(..., 80)
min_separation: 0.01    # m: kept grasps differ by this much in centre ...
min_angle_deg: 20       # ... or this much in approach
seed: 1
curve_segments: 32      # tessellation of primitive shapes
facet_merge: 0.003      # m: coplanar hull triangles merged (3 mm)
min_stability: 0.001    # m: the centre of mass at least this far inside the facet
max_placements: 11      # best facets kept (get_placements_at_position)
yaw_steps: 10           # yaw variations per facet (36 deg)
