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
