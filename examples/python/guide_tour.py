"""Guide a simulated person through the bundled hall with each controller and compare."""
import manava

print("behaviours:", ", ".join(manava.guide_behaviours()))
for controller in ("guide", "wait_and_move", "follow_person"):
    run = manava.run_guide("follow", controller=controller, seed=1)
    m = run["metrics"]
    print(f"{controller:>14}: goal with person {m['goal_reached']}, time {m['total_time_s']:.1f} s "
          f"(x{m['time_ratio']:.2f} of direct), waits {m['waits']}, deviations {m['deviations']}")
    states = " -> ".join(s["state"] for s in run["states"])
    if states:
        print(f"{'':>16}states {states}")
