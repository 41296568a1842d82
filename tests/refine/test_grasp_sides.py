"""Keyframe starts on the other sides of a grasp (lgp.refinement.grasp_sides): the hand turned
about its object's vertical axis at every keyframe it holds the object, found by IK.

panda_clutter: the target t stands 1.5 cm from a box on every side. Once the two boxes on its
x sides are moved, the keyframe program from the start still closes the fingers along y, into
the other two (10.8 mm deep at the 1 cm margin), and IPOPT never turns the hand: the pick was
infeasible on every seed. From the quarter-turned start it is feasible."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import lgp
from lgp.geometry.inverse_kinematics import gripper_pose
from lgp.logic.skeletons import Skeleton
from lgp.refinement import grasp_sides
from lgp.refinement.grasp_sides import Hold, hold_at, side_starts
from lgp.refinement.keyframe_stage import keyframe_bound
from lgp.refinement.options import RefineOptions


@pytest.fixture(scope="module")
def clutter():  # type: ignore[no-untyped-def]
    problem = lgp.load("models/panda_clutter")
    return problem, lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)


def _prefix(skeleton: Skeleton, n: int) -> Skeleton:
    return Skeleton(skeleton.actions[:n], skeleton.states[:n + 1])


def test_a_hold_runs_from_its_grasp_to_its_release(clutter) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = clutter
    switches, modes = problem.modes(skeleton)
    assert hold_at(switches, modes, 5) == hold_at(switches, modes, 6) == Hold("panda", "t", "top", (5, 6))
    assert hold_at(switches, modes, 1) == Hold("panda", "n1", "top", (1, 2))
    switches, modes = problem.modes(_prefix(skeleton, 5))
    assert hold_at(switches, modes, 5) == Hold("panda", "t", "top", (5,))  # the prefix ends holding t


def _first_hold(name: str):  # type: ignore[no-untyped-def]
    """A bundled problem, the keyframe bound of its skeleton file, and the hold of its first grasp."""
    problem = lgp.load(f"models/{name}")
    skeleton = lgp.read_skeleton(f"skeletons/{name}.yaml", problem)
    bound = keyframe_bound(problem, skeleton, RefineOptions())
    switches, modes = problem.modes(skeleton)
    hold = hold_at(switches, modes, 1)
    assert bound.feasible and hold is not None
    return problem, bound, hold


def test_a_side_start_turns_the_hand_about_the_object_and_keeps_the_rest() -> None:
    problem, bound, hold = _first_hold("panda_pick_place")
    assert hold.keyframes == (1, 2)
    starts = side_starts(problem.world, hold, bound.q, bound.frames)
    assert len(starts) == 1  # a top grasp has one other side
    robot = problem.world.robots["panda"]
    for k in range(bound.q.shape[0]):
        if k not in hold.keyframes:
            assert np.array_equal(starts[0][k], bound.q[k])
            continue
        obj = pin.SE3(bound.frames["b1"][k])
        before = obj.actInv(gripper_pose(robot, bound.q[k]))  # the grasp, in the object's frame
        after = obj.actInv(gripper_pose(robot, starts[0][k]))
        rz = pin.utils.rpyToMatrix(0, 0, np.pi / 2)
        assert np.allclose(after.rotation, rz @ before.rotation, atol=1e-2) or \
            np.allclose(after.rotation, rz.T @ before.rotation, atol=1e-2)
        assert np.allclose(after.translation, rz @ before.translation, atol=1e-2) or \
            np.allclose(after.translation, rz.T @ before.translation, atol=1e-2)


def test_a_hand_that_cannot_turn_gets_no_side_start() -> None:
    """The x-z gantry has no joint that turns its gripper about the vertical."""
    problem, bound, hold = _first_hold("gantry_tight")
    assert side_starts(problem.world, hold, bound.q, bound.frames) == []


def test_the_other_side_of_the_grasp_solves_a_pick_between_boxes(clutter, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = clutter
    prefix = _prefix(skeleton, 5)  # n1 and n2 moved, then pick(t)
    bound = keyframe_bound(problem, prefix, RefineOptions())
    assert bound.feasible
    closing = gripper_pose(problem.world.robots["panda"], bound.q[5]).rotation[:, 1]  # the fingers' axis
    assert abs(closing[0]) > 0.99  # along x, where n1 and n2 stood
    monkeypatch.setattr(grasp_sides, "TURNS", {"top": (), "side": (), "point": ()})
    assert not keyframe_bound(problem, prefix, RefineOptions()).feasible  # without: along y, into n3, n4
