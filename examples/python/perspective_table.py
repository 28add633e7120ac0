"""What each agent at the table might see and reach, and with which effort (thesis ch. 4).

Run from anywhere once manava is importable (installed, or PYTHONPATH=build/python):
    python3 examples/python/perspective_table.py [scene.yaml]
"""
import sys

import numpy as np

import manava

path = sys.argv[1] if len(sys.argv) > 1 else manava.default_scene_path()
scene = manava.load_scene(path)
engine = manava.PerspectiveEngine(scene)
engine.compute()

print(f"{scene.name}: agents {', '.join(scene.agent_names())}; objects {', '.join(engine.objects())}")
for agent in scene.agent_names():
    for obj in engine.objects():
        see = engine.least_effort(agent, obj, "see")
        reach = engine.least_effort(agent, obj, "reach")
        line = f"  {agent:>8} {obj:>12}: see {see.effort:<18} reach {reach.effort:<18}"
        if see.level > 0:
            now = engine.object_see(agent, obj)  # from the current state "C"
            if now["occluders"]:
                line += f" (hidden now by {', '.join(now['occluders'])})"
        print(line)

# Mightability Maps are arrays of cell centres: where might the first two agents both reach?
a, b = scene.agent_names()[:2]
for level, name in enumerate(engine.effort_names("reach")[:4]):
    ma = {tuple(p) for p in np.round(engine.map(a, "reach", level), 4)}
    mb = {tuple(p) for p in np.round(engine.map(b, "reach", level), 4)}
    print(f"  {a} and {b} both reach {len(ma & mb):5d} cells with at most {name}")
