"""A grasp that fails only at its hand is a conflict of the object's neighbourhood
(lgp.search.bounds, lgp.refinement.grasp_sides.around_grasp).

panda_clutter: pick(t) fails while the four boxes around t stand where they are, on both sides
of the grasp (fingers along y into n3 and n4, along x into n1 and n2). The conflict is t and
every box the hand could touch around it: any prefix that leaves them all in place fails the
same way and is pruned unsolved; one that moved any of them (n1, to the table) is not."""

from __future__ import annotations

import time

import pytest

import lgp
from lgp.logic.skeletons import Skeleton, skeletons
from lgp.logic.strips import states_along
from lgp.search.bounds import PrefixBounds


def test_a_pick_blocked_on_every_side_is_a_conflict_of_its_neighbours() -> None:
    problem = lgp.load("models/panda_clutter")
    plan = lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)
    pick_n1, place_n1, pick_t = plan.actions[0], plan.actions[1], plan.actions[4]
    first = next(iter(skeletons(problem.task, 2)))  # pick(t) ; place(t, goal)
    assert first.actions[0] == pick_t
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    bound = bounds.keyframes(Skeleton(first.actions[:1], first.states[:2]))
    assert not bound.feasible and bound.blame == 0
    assert bounds.conflicts[pick_t] == [frozenset({"t", "n1", "n2", "n3", "n4"})]
    assert bounds.conflicted((pick_t,)) == (pick_t,)
    assert bounds.conflicted((pick_n1, place_n1, pick_t)) is None  # n1 moved: it must be solved


def test_once_both_neighbours_on_one_axis_moved_the_pick_is_feasible() -> None:
    """n1 and n2 moved to the table: t is grasped from its free side, and nothing is learned."""
    problem = lgp.load("models/panda_clutter")
    plan = lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    bound = bounds.keyframes(Skeleton(plan.actions[:5], plan.states[:6]))
    assert bound.feasible and not bounds.conflicts  # n1, n2 moved: t is grasped from its free side


def test_a_skeleton_whose_blamed_prefix_is_feasible_is_solved_again_from_it() -> None:
    """The skeleton's program failed at pick(t) (here: as if; seed 1 of the search did), but the
    prefix up to it is feasible from the grasp's other side: from the prefix's keyframes the
    skeleton's are feasible, replace the failure in the cache and are no longer pruned."""
    from dataclasses import replace

    problem = lgp.load("models/panda_clutter")
    plan = lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    prefix = bounds.keyframes(Skeleton(plan.actions[:5], plan.states[:6]))
    assert prefix.feasible
    failed = replace(prefix, skeleton=plan, result=replace(prefix.result, success=False))
    bounds.cache[plan.actions] = failed
    bounds.pruned.add(plan.actions)
    again = bounds.again_from_prefix(plan)
    assert again.feasible and bounds.cache[plan.actions] is again and plan.actions not in bounds.pruned
    assert abs(again.q[:6] - prefix.q).max() < 0.5  # it started from the prefix's keyframes


def test_around_a_grasp_are_the_boxes_next_to_it_not_those_a_hand_width_away() -> None:
    """The ring the hand's bounding balls sweep about t's axis reaches the neighbours 1.5 cm
    away and the table under t, not a box moved 20 cm along the table."""
    import numpy as np

    from lgp.refinement.grasp_sides import Hold, around_grasp

    problem = lgp.load("models/panda_clutter")
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    plan = lgp.read_skeleton("skeletons/panda_clutter.yaml", problem)
    bound = bounds.keyframes(Skeleton(plan.actions[:5], plan.states[:6]))  # feasible: the hand on t
    frames = {b: f[5] for b, f in bound.frames.items()}
    hold, q = Hold("panda", "t", "top", (5,)), bound.q[5]
    scene = {b.name: np.asarray(b.pose, float) for b in problem.scene.objects}
    assert around_grasp(problem.world, hold, q, scene, 0.01) == {"n1", "n2", "n3", "n4", "table"}
    away = dict(scene, n1=scene["n1"].copy())
    away["n1"][:3, 3] += [0.0, 0.2, 0.0]
    assert around_grasp(problem.world, hold, q, away, 0.01) == {"n2", "n3", "n4", "table"}
    assert frames["t"][:3, 3] == pytest.approx(scene["t"][:3, 3], abs=1e-6)  # t where the scene put it
    # a failed run may leave the hand off t (here: 8 cm above): the boxes beside t are still around it
    import pinocchio as pin

    from lgp.geometry.inverse_kinematics import gripper_pose, solve_ik

    robot = problem.world.robots["panda"]
    above = solve_ik(robot, q, pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.08])) * gripper_pose(robot, q))
    assert above.reached
    assert {"n1", "n2", "n3", "n4"} <= around_grasp(problem.world, hold, above.q, scene, 0.01)


def _clutter_actions(problem, *texts: str):  # type: ignore[no-untyped-def]
    from lgp.logic.skeletons import task_action

    return tuple(task_action(problem.task, t) for t in texts)


def test_a_conflict_with_a_moved_neighbour_is_kept_without_it_once_checked() -> None:
    """n1 picked and put down again beside t: pick(t) fails with n1 in its context. Without n1
    at all (parked out of reach) pick(t) still fails, n2, n3, n4 around it: the conflict is
    {t, n2, n3, n4}, which prunes every other move of n1 first, unsolved, and not a move of n3."""
    problem = lgp.load("models/panda_clutter")
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    pick_n1, place_n1, pick_t, stack_n1, pick_n3, place_n3 = _clutter_actions(
        problem, "pick panda n1 table", "place panda n1 table", "pick panda t table", "stack panda n1 n2",
        "pick panda n3 table", "place panda n3 table")
    key = (pick_n1, place_n1, pick_t)
    bound = bounds.keyframes(Skeleton(key, states_along(problem.task.init, key)))
    assert not bound.feasible and bound.blame == 2
    assert frozenset({"t", "n2", "n3", "n4"}) in bounds.conflicts[pick_t]
    assert bounds.conflicted((pick_n1, stack_n1, pick_t)) == (pick_n1, stack_n1, pick_t)
    assert bounds.conflicted((pick_n1, place_n1, pick_n3, place_n3, pick_t)) is None


def test_without_the_moved_bodies_that_were_in_the_way_nothing_is_kept() -> None:
    """The check is physical, not a rule: without n1 and n2 (one axis free) pick(t) is feasible,
    so a context holding them is never cut down to the rest; without n1 and n3 (a corner) it is
    not. A prefix that cannot be formed without them (n2 stacked onto n1) is no check at all."""
    problem = lgp.load("models/panda_clutter")
    bounds = PrefixBounds(problem, lgp.SolveOptions(), time.perf_counter() + 60)
    p1, l1, p2, l2, p3, l3, pt, s21 = _clutter_actions(
        problem, "pick panda n1 table", "place panda n1 table", "pick panda n2 table", "place panda n2 table",
        "pick panda n3 table", "place panda n3 table", "pick panda t table", "stack panda n2 n1")
    assert not bounds.fails_apart((p1, l1, p2, l2, pt), frozenset({"n1", "n2"}))
    assert bounds.fails_apart((p1, l1, p3, l3, pt), frozenset({"n1", "n3"}))
    checks = bounds.apart_checks
    assert not bounds.fails_apart((p1, l1, p2, s21, pt), frozenset({"n1"}))  # stack(n2, n1) needs n1
    assert not bounds.fails_apart((p1, l1, pt), frozenset({"t"}))  # the last action's own object
    assert bounds.apart_checks == checks == 2


def test_parked_objects_are_out_of_reach_and_the_rest_unchanged() -> None:
    import numpy as np

    from lgp.problem.problem import PARKED

    problem = lgp.load("models/panda_clutter")
    parked = problem.parked({"n1", "n3"})
    poses = {b.name: b.pose for b in parked.scene.objects}
    before = {b.name: b.pose for b in problem.scene.objects}
    assert poses["n1"][2, 3] >= PARKED and poses["n3"][2, 3] >= PARKED
    assert np.linalg.norm(poses["n1"][:3, 3] - poses["n3"][:3, 3]) >= PARKED
    assert all(np.array_equal(poses[b], before[b]) for b in ("t", "n2", "n4"))
    assert before["n1"][2, 3] < 1  # the problem itself is untouched
    assert parked.world.robots is problem.world.robots and parked.world.scene is parked.scene
