"""Situation assessment from Python: the CLI's document, frame-by-frame feeding, bad frames."""
import json
import pathlib

import pytest

import manava


def sally(data: pathlib.Path) -> tuple[str, str]:
    base = data / "situation" / "sally-anne"
    return str(base) + ".yaml", str(base) + ".jsonl"


def test_assess_sally_anne_names_the_one_false_belief(data):
    scene, stream = sally(data)
    r = manava.assess(scene, stream=stream)
    assert [(d["agent"], d["subject"], d["fact"]) for d in r["divergences"]] == [
        ("human2", "grey_tape", "isOn(grey_tape, table)")
    ]
    robot = {(f["predicate"], f["target"]) for f in r["facts"] if f["owner"] == "robot" and f["subject"] == "grey_tape"}
    assert ("isIn", "box") in robot and ("isOn", "box") in robot
    assert r["params"]["motion"]["t3"] == 1.0
    assert set(r) >= {"facts", "changes", "events", "divergences", "params"}


def test_frames_fed_one_by_one_give_the_batch_facts(data):
    scene_file, stream = sally(data)
    scene = manava.Scene(scene_file)
    sa = manava.SituationAssessor(scene)
    lines = pathlib.Path(stream).read_text().splitlines()
    sa.start(json.loads(lines[0])["t"])
    for line in lines:
        sa.step(json.loads(line))
    assert sa.time == pytest.approx(json.loads(lines[-1])["t"])
    assert sa.believers() == ["human1", "human2"]
    key = lambda f: (f["owner"], f["subject"], f["predicate"], f["target"], f.get("part"), json.dumps(f["value"]))
    batch = manava.assess(scene_file, stream=stream)
    assert sorted(map(key, sa.facts())) == sorted(map(key, batch["facts"]))
    assert sa.divergences() == batch["divergences"]
    # The assessor moved the scene: the tape is where the stream left it, in the box.
    lo, hi = scene.aabb("grey_tape")
    blo, bhi = scene.aabb("box")
    assert all(blo[k] <= lo[k] and hi[k] <= bhi[k] for k in range(2))
    # human2's own view, and the past.
    assert all(f["owner"] == "human2" for f in sa.facts(owner="human2"))
    then = {(f["subject"], f["predicate"], f["target"]) for f in sa.facts(owner="robot", at=0.2)}
    assert ("grey_tape", "isOn", "table") in then


def test_bad_frames_and_owners_are_refused(data):
    scene_file, _ = sally(data)
    sa = manava.SituationAssessor(manava.Scene(scene_file), perspective=False)
    sa.start(0.0)
    with pytest.raises(manava.InputError, match="ghost"):
        sa.step({"t": 0.1, "poses": {"ghost": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}}})
    with pytest.raises(manava.InputError, match="tail"):
        sa.step({"t": 0.1, "joints": {"human1": {"tail": 3}}})
    with pytest.raises(KeyError):
        sa.facts(owner="nobody")


def test_params_file_is_used_and_echoed(data, tmp_path):
    p = tmp_path / "p.yaml"
    p.write_text("motion:\n  t3: 0.5\n")
    assert manava.situation_params(str(p))["motion"]["t3"] == 0.5
    assert manava.situation_params()["beliefs"]["predicates"] == ["isOn", "isIn", "isInHandOf", "isFloating"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("motion:\n  t5: 1\n")
    with pytest.raises(manava.InputError, match=r"bad.yaml:2"):
        manava.situation_params(str(bad))
