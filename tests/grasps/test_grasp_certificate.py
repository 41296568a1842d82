"""The certificate's grip (lgp.verify.grips) with free offsets: it accepts a grip anywhere within
the declared range of its grasp kind and refuses one outside it, still requiring every finger to
touch and no part of the hand to penetrate. The solutions are the session's solves (read-only).

Before issue 10 the certificate checked no height or depth at all: only the opening against the
object's width across the fingers, the fingers touching and the hand not penetrating.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from lgp.modes.declaration import DEFAULT_GRASPS, FIXED_GRASPS, GraspRanges
from lgp.modes.tolerances import Tolerances
from lgp.verify.certificate import keyframe_fluents
from lgp.verify.grips import grip_problem
from lgp.verify.poser import Poser

DATA = Path(__file__).resolve().parent / "data"
SIDE = "panda_side_grasp"  # a 4 × 4 × 7 cm box, side grasp, height ±0.8 of its half height
CAN_TOP = DATA / "panda_cylinder_top"  # an 8 cm cylinder, top grasp 1 to 3 cm below its top face


@pytest.fixture(scope="module")
def grasped(loaded, solved):  # type: ignore[no-untyped-def]
    """name -> (problem, solution, q at the grasp keyframe, the object's frame there, poser at q)."""
    out = {}
    for name, obj in ((SIDE, "b1"), (CAN_TOP, "c1")):
        problem, result = loaded(name), solved(name)
        assert result.status == "solved", result.reason
        traj = result.best.trajectory
        k = traj.keyframes[1]
        poser = Poser(problem.world)
        poser.update(traj.q[k])
        out[name] = (problem, result.best, obj, traj.q[k], traj.frames[obj][k].copy(), poser)
    return out


def _grip(grasped, name, lift: float = 0.0, shift=(0.0, 0.0, 0.0), grasps=None):  # type: ignore
    """grip_problem at the grasp keyframe with the object's frame raised by `lift` [m] (world z)
    and moved by `shift` [m] in the gripper's frame (x_g, y_g, z_g)."""
    problem, sol, obj, q, frame, poser = grasped[name]
    moved = frame.copy()
    moved[:3, 3] += np.array([0.0, 0.0, lift]) + poser.gripper("panda")[:3, :3] @ np.array(shift)
    kind = sol.trajectory.modes[1].grasp(obj)
    return grip_problem(problem.world, poser, "panda", obj, moved, kind, q, Tolerances(),
                        grasps or problem.refinement.grasps)


def _height(grasped, name: str) -> float:  # type: ignore[no-untyped-def]
    """The gripper frame's height above the object's centre at the grasp keyframe [m]."""
    _, _, _, _, frame, poser = grasped[name]
    return float((np.linalg.inv(frame) @ poser.gripper("panda"))[2, 3])


def test_the_side_grip_is_accepted_anywhere_within_the_declared_height(grasped) -> None:  # type: ignore
    """The solve held the box 28 mm above its centre (the top of ±0.8 × 35 mm); the same hand
    with the box 2, 10 and 56 mm higher in it (the frame 26, 18 and −28 mm from its centre) is a
    grip too."""
    z = _height(grasped, SIDE)
    assert 0.54 * 0.035 < z <= 0.028 + 1e-6, z  # the wrist clears the table's margin above 54 %
    assert _grip(grasped, SIDE) is None
    for lift in (0.002, 0.01, 0.028 + z):
        assert _grip(grasped, SIDE, lift=lift) is None, lift


@pytest.mark.parametrize("lift", [-0.002, 0.062])
def test_a_side_grip_outside_the_declared_height_is_refused(grasped, lift: float) -> None:  # type: ignore
    """2 mm above the range's top (the box lowered in the hand); 6 mm below its bottom."""
    why = _grip(grasped, SIDE, lift=lift)
    assert why is not None and "outside the side grasp's declared range [-28.0, +28.0] mm" in why, why


def test_the_certificate_refuses_the_solution_under_a_narrower_declaration(grasped) -> None:  # type: ignore
    """The solved trajectory, certified against the default ±0.5 (±17.5 mm): holding(panda,b1)
    fails at the grasp keyframe; against the declaration it was solved for, it holds."""
    problem, sol, *_ = grasped[SIDE]
    states, traj = list(sol.skeleton.states), sol.trajectory
    check = keyframe_fluents(problem.world, problem.refinement, traj, states, problem.tolerances)
    assert check.ok, check.detail
    narrow = dataclasses.replace(problem.refinement, grasps=DEFAULT_GRASPS)
    check = keyframe_fluents(problem.world, narrow, traj, states, problem.tolerances)
    assert not check.ok
    assert "holding(panda,b1) not true geometrically" in check.detail
    assert "outside the side grasp's declared range [-17.5, +17.5] mm" in check.detail


def test_within_the_range_fingers_must_still_touch_and_the_hand_not_penetrate(grasped) -> None:  # type: ignore
    """The height in range, the box moved 2 mm along the closing axis y_g: a finger penetrates
    it; 4 cm further along the approach axis z_g: the fingers miss it."""
    why = _grip(grasped, SIDE, shift=(0.0, 0.002, 0.0))
    assert why is not None and "penetrates b1" in why, why
    why = _grip(grasped, SIDE, shift=(0.0, 0.0, 0.04))
    assert why is not None and "does not touch b1" in why, why


def test_the_top_grip_is_accepted_anywhere_within_the_declared_depth(grasped) -> None:  # type: ignore
    """An 8 cm cylinder held from the top 1 to 3 cm below its top face (frame 1 to 3 cm above its
    centre): accepted at depths within the range, refused 5 mm beyond either end; with the
    depth fixed at the Panda's default (the centre, 4 cm down, but no deeper than 2 mm short of
    its palm: 3.54 cm, the frame 4.6 mm above the centre) the same grip is refused."""
    z = _height(grasped, CAN_TOP)
    assert 0.01 - 1e-6 <= z <= 0.03 + 1e-6, z
    for depth in (0.011, 0.02, 0.029):  # the cylinder moved so that its top is `depth` above the frame
        assert _grip(grasped, CAN_TOP, lift=depth - (0.04 - z)) is None, depth
    for depth in (0.005, 0.035):
        why = _grip(grasped, CAN_TOP, lift=depth - (0.04 - z))
        assert why is not None and "outside the top grasp's declared range [+10.0, +30.0] mm" in why, why
    why = _grip(grasped, CAN_TOP, grasps=FIXED_GRASPS)
    assert why is not None and "[+4.6, +4.6] mm" in why, why


def test_a_suction_tool_holds_at_its_face_whatever_the_declared_depth(loaded, solved) -> None:  # type: ignore
    """The UR5's suction frame on the top face of the box (grasp_depth 0): a declared depth range
    changes nothing for it."""
    problem, result = loaded("ur5_pick_place"), solved("ur5_pick_place")
    traj = result.best.trajectory
    k = traj.keyframes[1]
    poser = Poser(problem.world)
    poser.update(traj.q[k])
    deep = GraspRanges(top_depth=(0.01, 0.04))
    assert grip_problem(problem.world, poser, "ur5", "b1", traj.frames["b1"][k], "top", traj.q[k],
                        Tolerances(), deep) is None
