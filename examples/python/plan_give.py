"""Plan the PR2 giving the bottle to human1 and print the outcome, stage by stage."""
import manava

scene = manava.load_scene(manava.default_scene_path())
plan = manava.plan_task(scene, "give", "bottle", "pr2", "human1", deadline_ms=5000, seed=1)
print(f"give bottle: {plan['outcome']} in {plan['ms']:.0f} ms")
for s in plan["stages"]:
    print(f"  {s['name']:12s} {s['in']:6d} -> {s['out']:6d}")
if plan["status"] == "ok":
    print("  trajectory segments:", ", ".join(t["name"] for t in plan["trajectories"]))
else:
    print("  failed at", plan["failure"]["stage"], "-", plan["failure"]["reason"])
assert plan["outcome"] in {"exact", "approximate", "infeasible", "timeout"}
