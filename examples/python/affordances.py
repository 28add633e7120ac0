"""What each person around the table can do with each object (agent-object affordances)."""
import manava

scene = manava.load_scene(manava.default_scene_path())
for person in ["human1", "human2"]:
    aff = manava.agent_affordances(scene, person)
    for o in aff["objects"]:
        can = [k for k in ("take", "point", "carry") if o.get(k)]
        print(f"{person}: {o['id']:7s} see {o['efforts']['see']:10s} reach {o['efforts']['reach']:10s} "
              f"{'/'.join(can) or '-'}")
give = manava.task_affordance(scene, "give", "pr2", "human1", object="bottle")
print(f"give bottle pr2 -> human1: {give['status']}, {len(give['candidates'])} candidate places")
assert aff["objects"]
