"""Affordances and manipulation plans from Python (top-level entry points, as the CLI prints)."""
import pytest

import manava

STATUSES = {"exact", "approximate", "invalid_start", "invalid_goal", "infeasible", "timeout", "invalid_input"}


@pytest.fixture(scope="module")
def scene():
    return manava.Scene(manava.default_scene_path())


def test_agent_affordances_agree_with_the_perspective_engine(scene):
    aff = manava.agent_affordances(scene, "human1")
    assert aff["agent"] == "human1"
    engine = manava.PerspectiveEngine(scene)
    engine.compute()
    ids = {o["id"] for o in aff["objects"]}
    assert ids == set(engine.objects())
    for o in aff["objects"]:
        # The efforts in the affordance document are the engine's least efforts.
        assert o["efforts"]["see"] == engine.least_effort("human1", o["id"], "see").effort, o["id"]
        assert o["efforts"]["reach"] == engine.least_effort("human1", o["id"], "reach").effort, o["id"]
        assert isinstance(o["take"], bool)
    with pytest.raises(KeyError):
        manava.agent_affordances(scene, "nobody")


def test_task_affordance_give(scene):
    assert "give" in manava.task_names()
    r = manava.task_affordance(scene, "give", "pr2", "human1", object="bottle")
    assert r["status"] in STATUSES
    assert set(r["efforts"]) == {"performer", "target"}
    lo, hi = scene.workspace["min"], scene.workspace["max"]
    for c in r["candidates"]:
        assert all(lo[k] - 1e-9 <= c["xyz"][k] <= hi[k] + 1e-9 for k in range(3))
    with pytest.raises(KeyError):
        manava.task_affordance(scene, "juggle", "pr2", "human1")
    with pytest.raises(ValueError):
        manava.task_affordance(scene, "give", "pr2", "human1", criterion="fastest")


def test_plan_task_reports_its_outcome(scene):
    r = manava.plan_task(scene, "give", "bottle", "pr2", "human1", deadline_ms=5000, seed=1)
    assert r["outcome"] in STATUSES
    assert (r["status"] == "ok") == (r["outcome"] in {"exact", "approximate"})
    assert r["task"] == "give" and r["object"] == "bottle" and r["performer"] == "pr2"
    assert [s["name"] for s in r["stages"]]
    if r["status"] == "ok":
        assert r["trajectories"]
    else:
        assert r["failure"]["stage"]
    with pytest.raises(ValueError):
        manava.plan_task(scene, "juggle", "bottle", "pr2", "human1")
    with pytest.raises(ValueError):
        manava.plan_task(scene, "give", "bottle", "human2", "human1")  # a person is not the performer
