"""The approach direction per grasp kind (`approach_axis` in refinement.yaml): `gripper` (along
z_g, the default) or `vertical` (the world's z): the side grasp's hand then comes down onto the
box and leaves upwards, instead of along its own horizontal axis."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import lgp
from lgp.refinement.approach import approaches
from lgp.refinement.layout import Layout

MODELS = Path(__file__).resolve().parents[2] / "models"


def _side_problem(tmp_path: Path, axis: str | None) -> Path:
    """models/panda_side_grasp with its domain copied beside it, `approach_axis: {side: axis}`."""
    folder = tmp_path / "side"
    shutil.copytree(MODELS / "panda_side_grasp", folder)
    shutil.copytree(MODELS / "domains" / "blocks_side", tmp_path / "domains" / "blocks_side")
    if axis is not None:
        decl = tmp_path / "domains" / "blocks_side" / "refinement.yaml"
        decl.write_text(decl.read_text() + f"\napproach_axis: {{side: {axis}}}\n")
    return folder


def test_vertical_approach_points_are_built_upwards(tmp_path: Path) -> None:
    problem = lgp.load(_side_problem(tmp_path, "vertical"))
    skeleton = lgp.read_skeleton(MODELS.parent / "skeletons" / "panda_side_grasp.yaml", problem)
    switches, modes = problem.modes(skeleton)
    specs = approaches(Layout(len(skeleton), 10, 0), modes, switches, dict(problem.refinement.approach),
                       dict(problem.refinement.approach_axis))
    pre = [a for a in specs if a.name.endswith("pre_grasp")]  # (the place is the last keyframe: no retreat)
    assert pre and all(a.up for a in pre)
    default = lgp.load(_side_problem(tmp_path / "d", None))
    assert default.refinement.axis_of("side") == "gripper"


def test_a_side_grasp_approached_vertically_is_solved_and_the_hand_comes_down(tmp_path: Path) -> None:
    problem = lgp.load(_side_problem(tmp_path, "vertical"))
    result = lgp.solve(problem, lgp.SolveOptions(budget_s=60))
    assert result.status == "solved", result.reason
    best = result.best
    robot = problem.world.robots["panda"]
    data = robot.model.createData()
    k = best.trajectory.keyframes[1]  # the grasp keyframe

    def gripper_at(i: int) -> np.ndarray:
        pin.framesForwardKinematics(robot.model, data, best.trajectory.q[i][: robot.model.nq])
        return data.oMf[robot.gripper_frame].translation.copy()

    rise = gripper_at(k - 1) - gripper_at(k)
    assert abs(rise[0]) < 1e-5 and abs(rise[1]) < 1e-5 and 0.01 - 1e-6 <= rise[2] <= 0.05 + 1e-6, rise


@pytest.mark.parametrize(("value", "says"), [("sideways", "'sideways' is not one of gripper, vertical"),
                                             ("[1, 2]", "is not one of gripper, vertical")])
def test_a_bad_approach_axis_is_one_line_naming_the_key(tmp_path: Path, value: str, says: str) -> None:
    folder = _side_problem(tmp_path, None)
    decl = tmp_path / "domains" / "blocks_side" / "refinement.yaml"
    decl.write_text(decl.read_text() + f"\napproach_axis: {{side: {value}}}\n")
    with pytest.raises(lgp.InputError) as e:
        lgp.load(folder)
    assert "refinement.yaml" in str(e.value) and "approach_axis.side" in str(e.value) and says in str(e.value)
