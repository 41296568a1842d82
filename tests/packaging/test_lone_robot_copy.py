"""A problem folder copied alone keeps working when its robot is a bundled description: a URDF
not found at its relative path is looked up among the bundled robots by its file name."""

from __future__ import annotations

import shutil
from pathlib import Path

import lgp

MODELS = Path(__file__).resolve().parents[2] / "models"


def test_the_seed_lab_copied_alone_finds_its_bundled_robot_and_solves(tmp_path: Path) -> None:
    lab = tmp_path / "lab"
    shutil.copytree(MODELS / "seed_lab", lab)  # its scene names ../robots/point_xy/point_xy.urdf
    assert not (tmp_path / "robots").exists()
    problem = lgp.load(lab)
    bundled = MODELS / "robots" / "point_xy" / "point_xy.urdf"
    assert Path(problem.scene.robots[0].urdf).resolve() == bundled.resolve()
    assert lgp.solve(problem).status == "solved"


def test_a_bundled_robot_by_bare_name(tmp_path: Path) -> None:
    lab = tmp_path / "lab"
    shutil.copytree(MODELS / "seed_lab", lab)
    scene = lab / "scene.yaml"
    scene.write_text(scene.read_text().replace("urdf: ../robots/point_xy/point_xy.urdf", "urdf: point_xy"))
    assert lgp.load(lab).scene.robots[0].urdf.endswith("point_xy.urdf")


def test_a_robot_name_is_a_name_not_a_pattern(tmp_path: Path) -> None:
    """`urdf: "*"` once matched every bundled robot and silently loaded the first."""
    import pytest

    lab = tmp_path / "lab"
    shutil.copytree(MODELS / "seed_lab", lab)
    scene = lab / "scene.yaml"
    scene.write_text(scene.read_text().replace("urdf: ../robots/point_xy/point_xy.urdf", 'urdf: "*"'))
    with pytest.raises(lgp.InputError, match=r"robots\.r\.urdf: URDF .* not found; bundled robots: "):
        lgp.load(lab)
