"""Plan a socially-aware path through a corridor and a door, with and without a person in the way."""
import numpy as np

import manava

planner = manava.SocialPlanner(manava.data_dir() + "/maps/corridor_door_hall.yaml")
start, goal = (1.0, 1.0), (5.0, 5.0)

alone = planner.plan(start, goal)
print(f"alone:     {alone.status}, {alone.length_m:.2f} m, {len(alone.milestones)} milestones")

# A person standing on the straight line, facing the robot: (x, y, vx, vy, facing_rad).
person = (3.0, 3.0, 0.0, 0.0, np.deg2rad(225))
social = planner.plan(start, goal, people=[person])
gap = np.linalg.norm(social.path - np.array(person[:2]), axis=1).min()
print(f"social:    {social.status}, {social.length_m:.2f} m, closest to the person {gap:.2f} m")
for e in social.events:
    print(f"  {e['type']} ({e['reason']}) side {e['side'] or '-'}")

shortest = planner.plan(start, goal, people=[person], planner="shortest")
print(f"shortest:  {shortest.status}, {shortest.length_m:.2f} m (people ignored)")
assert alone.status in ("ok", "exact")
