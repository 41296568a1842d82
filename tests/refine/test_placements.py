"""Keyframe starts that put an object in the way down further off (lgp.refinement.placements).

panda_clutter's skeleton moves n1 and n2 (the boxes on t's x sides) to the table, then picks t.
The keyframe program puts each down where moving it costs least: 1 cm or less from where it
stood, in the way of the fingers that must close on t along x. At seed 5 it fails; from the
start with both carried further off (and the hand turned to the x side), it is feasible."""

from __future__ import annotations

import numpy as np
import pytest

import lgp
from lgp.geometry.inverse_kinematics import gripper_pose
from lgp.logic.skeletons import Skeleton, task_action
from lgp.logic.strips import states_along
from lgp.refinement import placements
from lgp.refinement.keyframe_stage import keyframe_bound
from lgp.refinement.options import RefineOptions
from lgp.refinement.placements import SHIFTS, placement_starts, release_starts, releases_of


@pytest.fixture(scope="module")
def clutter():  # type: ignore[no-untyped-def]
    problem = lgp.load("models/panda_clutter")
    return problem, lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)


def _skeleton(problem, *texts: str) -> Skeleton:  # type: ignore[no-untyped-def]
    actions = tuple(task_action(problem.task, t) for t in texts)
    return Skeleton(actions, states_along(problem.task.init, actions))


def test_where_an_object_rests_is_decided_by_its_last_release_and_what_was_put_on_it(clutter) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = clutter
    switches, _ = problem.modes(skeleton)
    assert releases_of(switches, "n1", 5) == [2] and releases_of(switches, "n2", 5) == [4]
    assert releases_of(switches, "n1", 2) == []  # not yet put down
    assert releases_of(switches, "t", 5) == releases_of(switches, "n3", 5) == []  # where the scene put them
    stacked = _skeleton(problem, "pick panda n1 table", "place panda n1 table", "pick panda n2 table",
                        "stack panda n2 n1", "pick panda t table")
    switches, _ = problem.modes(stacked)
    assert releases_of(switches, "n1", 5) == [2, 4]  # n2 on n1 moves with it


def test_a_placement_start_carries_the_hand_straight_away_from_the_pick(clutter) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = clutter
    prefix = Skeleton(skeleton.actions[:5], skeleton.states[:6])
    bound = keyframe_bound(problem, prefix, RefineOptions())
    assert bound.feasible
    switches, _ = problem.modes(prefix)
    starts = placement_starts(problem.world, switches, bound.q, bound.frames, 5, ["n1", "n2"])
    assert len(starts) == len(SHIFTS)
    robot, t = problem.world.robots["panda"], bound.frames["t"][5][:2, 3]
    for shift, start in zip(SHIFTS, starts):
        for k in range(len(bound.q)):
            if k not in (2, 4):
                np.testing.assert_array_equal(start[k], bound.q[k])
                continue
            obj = "n1" if k == 2 else "n2"
            away = bound.frames[obj][5][:2, 3] - t
            moved = gripper_pose(robot, start[k]).translation - gripper_pose(robot, bound.q[k]).translation
            np.testing.assert_allclose(moved, [*(shift * away / np.linalg.norm(away)), 0.0], atol=2e-3)
    release = release_starts(problem.world, switches, bound.q, 2, t, bound.frames["n1"][2][:2, 3])[0]
    moved = gripper_pose(robot, release[2]).translation - gripper_pose(robot, bound.q[2]).translation
    assert moved[:2] @ (bound.frames["n1"][2][:2, 3] - t) > 0 and abs(moved[2]) < 2e-3


def test_putting_the_neighbours_down_further_off_solves_the_keyframes(clutter, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = clutter
    options = RefineOptions(seed=5)  # (seeds 1 and 3 no longer show it: the fingers may near the table)
    assert keyframe_bound(problem, skeleton, options).feasible
    monkeypatch.setattr(placements, "SHIFTS", ())
    assert not keyframe_bound(problem, skeleton, options).feasible  # n1, n2 stay beside t
