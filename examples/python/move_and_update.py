"""Move an object and a joint, and let the perspective engine recompute only what changed."""
import manava

scene = manava.load_scene(manava.data_dir() + "/scenes/s1-fig4.2-human-hrp2-table.yaml")
engine = manava.PerspectiveEngine(scene)
engine.compute()
print("before:", engine.least_effort("human", "cup", "reach").effort)

# Slide the cup a little towards HRP2 and turn the human's waist.
x = scene.pose("cup")[:3, 3]
scene.set_pose("cup", [x[0] - 0.15, x[1], x[2]])
scene.set_joint("human", "waist_yaw", 0.3)
engine.update(["cup", "human"])

reach = engine.least_effort("human", "cup", "reach")
how = " -> ".join(reach.actions) or "no action"
print("after: ", reach.effort, f"({how}, state '{reach.state or '-'}')")
assert reach.level >= 0
