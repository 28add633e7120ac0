import numpy as np
import pytest

import manava


def lattice_ok(points, ws, cell):
    """Every point is a cell centre of the workspace grid, inside the workspace."""
    lo = np.asarray(ws["min"])
    idx = (points - lo) / cell - 0.5
    return np.allclose(idx, np.round(idx), atol=1e-6) and (points >= lo).all() and (points <= np.asarray(ws["max"])).all()


def as_set(points):
    return {tuple(np.round(p, 6)) for p in points}


@pytest.fixture(scope="module")
def s1():
    scene = manava.load_scene(str(manava.data_dir() + "/scenes/s1-fig4.2-human-hrp2-table.yaml"))
    engine = manava.PerspectiveEngine(scene)
    engine.compute()
    return scene, engine


def test_least_efforts_of_the_seated_human(s1):
    scene, e = s1
    see = e.least_effort("human", "cup", "see")
    assert see.effort == "No_Effort" and see.level == 0 and see.actions == []
    reach = e.least_effort("human", "cup", "reach")
    assert 0 <= reach.level < 5
    assert reach.effort == e.effort_names("reach")[reach.level]
    with pytest.raises(ValueError):
        e.least_effort("human", "cup", "smell")


def test_maps_are_cell_centres_and_grow_with_effort(s1):
    scene, e = s1
    ws = scene.workspace
    previous = set()
    for level in range(4):
        m = e.map("human", "reach", level)
        assert m.ndim == 2 and m.shape[1] == 3 and m.dtype == np.float64
        assert lattice_ok(m, ws, e.cell)
        cells = as_set(m)
        assert previous <= cells  # a higher effort reaches at least as much
        previous = cells
    # Names and levels address the same map.
    np.testing.assert_array_equal(e.map("human", "see", "No_Effort"), e.map("human", "see", 0))
    # Arm-only reach of a seated human stays within a generous arm's length of the base.
    base = scene.pose("human")[:3, 3]
    arm = e.map("human", "reach", "Arm")
    assert len(arm) > 0
    assert np.linalg.norm(arm[:, :2] - base[:2], axis=1).max() < 1.5
    # Thesis Fig. 4.8: arm-only reach of the two agents does not meet; with the torso it does.
    assert not (as_set(e.map("human", "reach", 1)) & as_set(e.map("hrp2", "reach", 1)))
    assert as_set(e.map("human", "reach", 2)) & as_set(e.map("hrp2", "reach", 2))


def test_occluder_named_then_gone_after_moving_it(occluded_scene):
    scene = manava.load_scene(str(occluded_scene))
    e = manava.PerspectiveEngine(scene)
    e.compute()
    seen = e.object_see("alice", "cup")
    assert seen["status"] == "occluded"
    assert seen["occluders"][0] == "screen"
    # Independently: the screen's box lies between the eye height band and the cup along x.
    lo, hi = scene.aabb("screen")
    assert lo[0] > scene.pose("alice")[0, 3] and hi[0] < scene.pose("cup")[0, 3]
    scene.set_pose("screen", [-0.6, 0.0, 1.0])  # out of the way, behind her
    e.update(["screen"])
    seen = e.object_see("alice", "cup")
    assert seen["status"] == "visible", seen
    assert seen["occluders"] == []
    assert e.least_effort("alice", "cup", "see").effort == "No_Effort"
    with pytest.raises(KeyError, match="see-state"):
        e.object_see("alice", "cup", "NOPE")


def test_engine_keeps_its_scene_alive(occluded_scene):
    e = manava.PerspectiveEngine(manava.load_scene(str(occluded_scene)))
    e.compute()
    assert e.scene.name == "occluded-cup"
    assert "cup" in e.objects()
