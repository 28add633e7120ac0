import os
import pathlib

import pytest

import manava


@pytest.fixture(scope="session")
def data() -> pathlib.Path:
    return pathlib.Path(manava.data_dir())


@pytest.fixture
def occluded_scene(tmp_path: pathlib.Path) -> pathlib.Path:
    """A standing human looking along +x at a cup on a table, a tall box right between them."""
    text = """
name: occluded-cup
workspace: {min: [-1.0, -1.5, 0.0], max: [2.5, 1.5, 2.2], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [0.6, 0.6, 0.7]}, pose: {xyz: [1.6, 0, 0.35]}}
  - {id: cup, type: object, shape: {cylinder: {radius: 0.04, height: 0.1}}, pose: {xyz: [1.6, 0, 0.75]}}
  - {id: screen, type: object, shape: {box: [0.05, 1.2, 2.0]}, pose: {xyz: [0.9, 0, 1.0]}}
agents:
  - {id: alice, type: human, posture: standing, height: 1.7, pose: {xyz: [0, 0, 0]}}
"""
    p = tmp_path / "occluded.yaml"
    p.write_text(text)
    return p


os.environ.setdefault("PYTHONDONTWRITEBYTECODE", "1")
