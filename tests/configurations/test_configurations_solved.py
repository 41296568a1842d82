"""The two configuration problems, solved by the search and from their skeleton files: the seed's
Problem 1 (MoveTo(q1), MoveTo(q2), MoveTo(q3) on a planar arm) and a Panda pick-place that
returns home. At every keyframe k the robot's joints are the configurations s_k puts it at (the
program fixes them there); where the state says none, the keyframe is free."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

SEED_PLAN = [("moveto", "arm", "q_start", "q1"), ("moveto", "arm", "q1", "q2"), ("moveto", "arm", "q2", "q3")]
HOME_PLAN = [("pick", "panda", "b1", "table"), ("place", "panda", "b1", "goal"), ("move", "panda", "home")]
#: how close [rad or m] the program puts a pinned keyframe to its configuration (it aims exactly)
EXACT = 1e-6


def signatures(sol: Any) -> list[tuple[str, ...]]:
    return [a.signature for a in sol.skeleton.actions]


def off(problem: Any, q: np.ndarray, robot: str, conf: str) -> float:
    """Max-norm distance [rad or m] of robot's joints in q from its configuration conf."""
    block = q[problem.world.q_slices[robot]]
    return float(np.abs(block - np.asarray(problem.scene.configurations[robot][conf])).max())


@pytest.mark.parametrize("name, plan", [("seed_problem1", SEED_PLAN), ("panda_home", HOME_PLAN)])
def test_the_search_finds_and_certifies_the_plan(loaded, solved, name: str, plan) -> None:  # type: ignore[no-untyped-def]
    result = solved(name)
    assert result.status == "solved", result.reason
    best = result.best
    assert signatures(best) == plan
    assert best.certificate.ok, best.certificate.summary()
    assert "at all 4 keyframes" in best.certificate.checks[1].detail


@pytest.mark.parametrize("name, plan", [("seed_problem1", SEED_PLAN), ("panda_home", HOME_PLAN)])
def test_the_skeleton_file_solves_and_certifies(refined, name: str, plan) -> None:  # type: ignore[no-untyped-def]
    result = refined(name)
    assert result.status == "solved", result.reason
    assert signatures(result.best) == plan and result.best.certificate.ok


def test_each_keyframe_of_the_seed_plan_is_its_configuration(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    """R(s_k) = {q | At(q) ∈ s_k} (the lesson's (b)): a singleton, which the keyframe is."""
    problem, best = loaded("seed_problem1"), solved("seed_problem1").best
    traj = best.trajectory
    for k, conf in enumerate(["q_start", "q1", "q2", "q3"]):
        assert traj.modes[k].at == (("arm", conf),)
        assert off(problem, traj.q[traj.keyframes[k]], "arm", conf) <= EXACT, (k, conf)
    between = traj.q[traj.keyframes[1] + 1]  # a path point between keyframes is at none of them
    assert min(off(problem, between, "arm", c) for c in problem.scene.configurations["arm"]) > 0.1


def test_the_panda_leaves_home_to_pick_and_returns(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    problem, best = loaded("panda_home"), solved("panda_home").best
    traj = best.trajectory
    assert [m.at for m in traj.modes] == [(("panda", "home"),), (), (), (("panda", "home"),)]
    first, pick, place, last = (traj.q[i] for i in traj.keyframes)
    assert off(problem, first, "panda", "home") <= EXACT and off(problem, last, "panda", "home") <= EXACT
    assert off(problem, pick, "panda", "home") > 0.1 and off(problem, place, "panda", "home") > 0.1


def test_a_configuration_the_mode_contradicts_is_refuted_unsolved(loaded) -> None:  # type: ignore[no-untyped-def]
    """pick(b1) then move(home) holding it: home's fingers are open, the mode closes them on b1.
    The keyframe program says so without running IPOPT (structurally infeasible)."""
    from lgp import RefineOptions
    from lgp.logic.skeletons import Skeleton, task_action
    from lgp.logic.strips import states_along
    from lgp.refinement.keyframe_stage import keyframe_bound

    problem = loaded("panda_home")
    actions = tuple(task_action(problem.task, a) for a in ("pick(panda,b1,table)", "move(panda,home)"))
    prefix = Skeleton(actions, states_along(problem.task.init, actions))
    bound = keyframe_bound(problem, prefix, RefineOptions())
    assert not bound.feasible and bound.result.iterations == 0
    status = bound.result.status
    assert status.startswith("structurally infeasible: k2.at(panda,home): panda_finger_joint1 must be 0.04 "
                             "there, but is held in [0.025, 0.025]"), status
