import numpy as np
import pytest

import manava


@pytest.fixture(scope="module")
def planner():
    return manava.SocialPlanner(manava.data_dir() + "/maps/corridor_door_hall.yaml")


def test_social_path_is_free_connected_and_measured(planner):
    plan = planner.plan((1.0, 1.0), (5.0, 5.0))
    assert plan.status in ("ok", "exact")
    p = plan.path
    assert p.ndim == 2 and p.shape[1] == 2 and len(p) > 2
    np.testing.assert_allclose(p[0], (1.0, 1.0), atol=0.1)
    np.testing.assert_allclose(p[-1], (5.0, 5.0), atol=0.1)
    # Checked against the map and by recomputing the length from the samples.
    assert all(planner.is_free(q) for q in p)
    steps = np.linalg.norm(np.diff(p, axis=0), axis=1)
    assert steps.max() < 0.5
    assert plan.length_m == pytest.approx(steps.sum(), rel=0.02)
    assert plan.length_m >= np.hypot(4.0, 4.0) - 1e-9


def test_people_and_baselines(planner):
    walker = (3.0, 3.0, 0.0, 0.0, 0.0)
    social = planner.plan((1.0, 1.0), (5.0, 5.0), people=[walker])
    shortest = planner.plan((1.0, 1.0), (5.0, 5.0), planner="shortest")
    assert shortest.status in ("ok", "exact")
    assert shortest.length_m <= social.length_m + 1e-6
    with pytest.raises(ValueError):
        planner.plan((1.0, 1.0), (5.0, 5.0), planner="teleport")
    with pytest.raises(ValueError):
        planner.plan((1.0, 1.0), (5.0, 5.0), people=[(1.0,)])


def test_bad_map_is_an_input_error(tmp_path):
    bad = tmp_path / "map.yaml"
    bad.write_text("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(manava.InputError):
        manava.SocialPlanner(str(bad))


def test_guide_brings_a_following_person_to_the_goal():
    assert "follow" in manava.guide_behaviours()
    run = manava.run_guide("follow", seed=3)
    assert run["controller"] == "guide" and run["seed"] == 3
    assert run["metrics"]["goal_reached"] is True
    end = run["robot"][-1]
    person_end = run["person_trajectory"][-1]
    # Independently of the metric: the robot ended near the hall's goal, the person close by.
    assert np.hypot(end["x"] - 27.0, end["y"] - 4.5) < 1.0
    assert np.hypot(end["x"] - person_end["x"], end["y"] - person_end["y"]) < 3.0
    with pytest.raises(ValueError):
        manava.run_guide(controller="teleport")
