"""Keyframe starts in another branch of the arm (lgp.refinement.arm_branches).

planar2r_elbow: a planar 2R arm starts pointing at the front pad, folded with its elbow to the
right; a tall pillar stands where that elbow would be when the tool is at the pad. From its
start the keyframe program reaches the pad elbow-right, into the pillar (40 mm deep), on every
seed, and the search answered "infeasible: every skeleton there is was tried". The elbow-left
start (the tool where the failed program put it, IK from mirrored random draws) solves it."""

from __future__ import annotations

import numpy as np
import pytest

import lgp
from lgp.geometry.inverse_kinematics import gripper_pose, solve_ik
from lgp.refinement import arm_branches
from lgp.refinement.arm_branches import branch_starts
from lgp.refinement.keyframe_stage import keyframe_bound
from lgp.refinement.options import RefineOptions


@pytest.fixture(scope="module")
def elbow():  # type: ignore[no-untyped-def]
    problem = lgp.load("models/planar2r_elbow")
    return problem, lgp.read_skeleton("skeletons/planar2r_elbow.yaml", problem)


def test_the_other_branch_puts_the_tool_where_the_failed_one_did(elbow) -> None:  # type: ignore[no-untyped-def]
    problem = elbow[0]
    robot = problem.world.robots["arm"]
    q = np.array([[0.0, 2.4], [-0.6877, 1.4993], [0.24, 1.56]])  # keyframe 1: elbow right, in the pillar
    starts = branch_starts(problem.world, "arm", q, 1, np.random.default_rng(0))
    again = branch_starts(problem.world, "arm", q, 1, np.random.default_rng(0))
    assert len(starts) >= 1 and all(np.array_equal(a, b) for a, b in zip(starts, again))
    for start in starts:
        assert np.array_equal(start[[0, 2]], q[[0, 2]])  # only the keyframe changes
        assert start[1, 1] < 0  # the elbow bent the other way
        assert np.allclose(gripper_pose(robot, start[1]).translation, gripper_pose(robot, q[1]).translation,
                           atol=1e-3)


def test_position_only_ik_reaches_what_a_2_dof_arm_cannot_orient() -> None:
    robot = lgp.load("models/planar2r_elbow").world.robots["arm"]
    target = gripper_pose(robot, np.array([0.6877, -1.4993]))
    target.rotation = np.eye(3)  # an orientation the arm cannot take there
    assert not solve_ik(robot, np.array([0.5, -1.0]), target).reached
    assert solve_ik(robot, np.array([0.5, -1.0]), target, position_only=True).reached


def test_the_elbow_left_start_solves_the_keyframes(elbow, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton = elbow
    bound = keyframe_bound(problem, skeleton, RefineOptions())
    assert bound.feasible and bound.q[1, 1] < 0
    monkeypatch.setattr(arm_branches, "BRANCH_SAMPLES", 0)
    assert not keyframe_bound(problem, skeleton, RefineOptions()).feasible


def test_the_search_certifies_it_and_the_outside_recheck_passes() -> None:
    from outside.recheck import recheck

    from lgp.io.result_json import result_dict

    problem, options = lgp.load("models/planar2r_elbow"), lgp.SolveOptions(seed=1)
    result = lgp.solve(problem, options)
    best = result.best
    assert result.status == "solved" and best is not None
    assert best.certificate is not None and best.certificate.ok
    assert len(best.skeleton) == 2
    assert recheck(result_dict(problem, result, options)) == []


def test_a_start_no_clearer_than_the_failed_run_is_not_solved(elbow, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """The failed run's keyframe 1 is 40 mm into the pillar: the elbow-left start is clear of
    it and kept, the failed configuration itself (or one deeper in) is dropped unsolved."""
    from lgp.refinement import keyframe_stage

    problem, skeleton = elbow
    runs: list = []
    real = keyframe_stage.solve_stage

    def recorded(*args, **kw):  # type: ignore[no-untyped-def]
        runs.append(real(*args, **kw))
        return runs[-1]

    monkeypatch.setattr(keyframe_stage, "solve_stage", recorded)
    monkeypatch.setattr(arm_branches, "BRANCH_SAMPLES", 0)
    keyframe_bound(problem, skeleton, RefineOptions())
    prog, res = runs[0]
    assert not res.success
    q = prog.q_of(res.x)
    left = q.copy()
    left[1] = [0.6877, -1.4993]
    from lgp.refinement.blame import CONFLICT_VIOLATION

    bar = max(keyframe_stage._depth_at(prog, res.x, 1), CONFLICT_VIOLATION)  # what a start must stay under
    assert keyframe_stage._depth_at(prog, left.ravel(), 1) < bar
    assert not keyframe_stage._depth_at(prog, res.x, 1) < bar
