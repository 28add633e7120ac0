import copy

import numpy as np
import pytest

import manava


def test_data_dir_has_the_bundled_scenes(data):
    assert (data / "scenes").is_dir()
    assert manava.default_scene_path().startswith(str(data))


def test_load_names_and_kinds():
    s = manava.load_scene(manava.default_scene_path())
    agents = s.agent_names()
    assert len(agents) == 3
    assert set(agents) <= set(s.entity_names())
    assert set(s.entity_names("agent")) == set(agents)
    for n in s.entity_names("object"):
        assert s.kind(n) == "object"
    with pytest.raises(ValueError):
        s.entity_names("plant")


def test_set_pose_moves_bounds_and_bumps_revision():
    s = manava.load_scene(manava.default_scene_path())
    obj = s.entity_names("object")[0]
    lo, hi = s.aabb(obj)
    rev = s.revision(obj)
    x = s.pose(obj)
    target = x[:3, 3] + np.array([0.1, -0.2, 0.05])
    s.set_pose(obj, target, [0.0, 0.0, np.pi / 2])
    np.testing.assert_allclose(s.pose(obj)[:3, 3], target, atol=1e-12)
    # A quarter turn about z: the pose's x axis now points along world y.
    np.testing.assert_allclose(s.pose(obj)[:3, 0], [0, 1, 0], atol=1e-12)
    lo2, hi2 = s.aabb(obj)
    np.testing.assert_allclose((lo2 + hi2) / 2, target, atol=1e-9)
    assert s.revision(obj) == rev + 1


def test_joints_by_name_and_vector():
    s = manava.load_scene(manava.default_scene_path())
    human = next(a for a in s.agent_names() if s.joint_names(a) and "waist_yaw" in s.joint_names(a))
    names = s.joint_names(human)
    q = s.joints(human)
    assert q.shape == (len(names),)
    i = names.index("waist_yaw")
    s.set_joint(human, "waist_yaw", 0.2)
    assert s.joints(human)[i] == pytest.approx(0.2)
    q2 = s.joints(human)
    q2[i] = -0.1
    s.set_joints(human, q2)
    assert s.joints(human)[i] == pytest.approx(-0.1)
    with pytest.raises(KeyError, match="no movable joint"):
        s.set_joint(human, "tail", 1.0)
    with pytest.raises(ValueError, match="joints, got"):
        s.set_joints(human, np.zeros(len(names) + 1))


def test_unknown_names_raise_key_error():
    s = manava.load_scene(manava.default_scene_path())
    with pytest.raises(KeyError, match="no entity named 'unicorn'"):
        s.pose("unicorn")
    with pytest.raises(KeyError, match="no agent named 'table'"):
        s.joints("table")


def test_bad_scene_is_an_input_error_with_file_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nworkspace: {min: [0, 0, 0], max: [1, 1, 1], cell: -0.05}\n")
    with pytest.raises(manava.InputError) as e:
        manava.load_scene(str(bad))
    assert isinstance(e.value, ValueError)
    assert f"{bad}:2:" in str(e.value)
    assert "cell" in str(e.value)


def test_copies_are_independent_and_outlive_the_source():
    s = manava.load_scene(manava.default_scene_path())
    obj = s.entity_names("object")[0]
    before = s.aabb(obj)
    for c in (s.copy(), copy.copy(s), copy.deepcopy(s)):
        s.set_pose(obj, s.pose(obj)[:3, 3] + 0.3)
        np.testing.assert_allclose(c.aabb(obj)[0], before[0])
        s.set_pose(obj, s.pose(obj)[:3, 3] - 0.3)
    c = s.copy()
    del s
    np.testing.assert_allclose(c.aabb(obj)[0], before[0])
