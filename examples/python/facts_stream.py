"""Replay the Sally-Anne stream frame by frame and print who believes what about the tape."""
import json
import pathlib

import manava

base = pathlib.Path(manava.data_dir()) / "situation" / "sally-anne"
scene = manava.load_scene(str(base) + ".yaml")
sa = manava.SituationAssessor(scene)
lines = pathlib.Path(str(base) + ".jsonl").read_text().splitlines()
sa.start(json.loads(lines[0])["t"])
for line in lines:
    sa.step(json.loads(line))

LOCATION = {"isOn", "isIn", "isInHandOf", "isFloating"}
for owner in ["robot", *sa.believers()]:
    where = sorted(
        f"{f['predicate']}({f['target']})"
        for f in sa.facts(owner=owner)
        if f["subject"] == "grey_tape" and f["predicate"] in LOCATION
    )
    print(f"{owner:7s} tape: {', '.join(where) or 'unknown'}")
for d in sa.divergences():
    print(f"false belief: {d['agent']} believes {d['fact']}, actually {' and '.join(d['actual'])}")
assert len(sa.divergences()) == 1
