"""OMPL plans every coordinate of each robot that moves (lgp.refinement.homotopy
`_robots_coordinates`), not only those that differ between the segment's keyframes: a carry
between two keyframes at the same height must still rise to get over a block standing between
them. Real OMPL, kinematics and distances; the plan is checked with PairDistance afterwards
(`path_slack`), as in tests/refine/test_homotopy.py."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import lgp
from lgp.modes.modes import Mode
from lgp.refinement.contacts import hand_near
from lgp.refinement.homotopy import JOINT_EPS, SegmentValidity, path_slack, plan_segment, segment_collides
from lgp.refinement.keyframe_stage import keyframe_bound

pytest.importorskip("ompl")

STEPS = 10
SUBSTEPS = 20  # samples per step checked after planning
X, Z = 0, 1  # the gantry's coordinates (then its two fingers)


class Carry:
    """One held-object segment: world, mode, frames at q_a, q_a, q_b, margin, skip."""

    def __init__(self, problem: Any, skeleton: Any, segment: int, frames: dict[str, np.ndarray] | None = None,
                 q_b: np.ndarray | None = None) -> None:
        bound = keyframe_bound(problem, skeleton, lgp.SolveOptions())
        assert bound.feasible, bound.reason()
        switches, modes = problem.modes(skeleton)
        self.world, self.mode, self.margin = problem.world, modes[segment], problem.scene.options.margin
        self.frames = frames if frames is not None else {b: f[segment] for b, f in bound.frames.items()}
        self.q_a = bound.q[segment]
        self.q_b = q_b if q_b is not None else bound.q[segment + 1]
        self.skip = hand_near(switches, modes, segment, True, True)
        self.bound = bound

    def check(self) -> SegmentValidity:
        return SegmentValidity(self.world, self.mode, self.frames, self.q_a, self.q_b, self.margin, self.skip)

    def plan(self, seed: int = 0) -> np.ndarray | None:
        return plan_segment(self.world, self.mode, self.frames, self.q_a, self.q_b, STEPS, margin=self.margin,
                            seed=seed, time_s=2.0, skip=self.skip)

    def collides(self) -> bool:
        return segment_collides(self.world, self.mode, self.frames, self.q_a, self.q_b, STEPS, self.margin,
                                self.skip)


@pytest.fixture(scope="module")
def tight_carry(loaded) -> tuple[Carry, float]:  # type: ignore[no-untyped-def]
    """gantry_tight's carry of a from `left` to `goal` (segment 3), with b already standing at the
    goal's near end: the keyframe solution's goal places of a and b swapped, so a must pass over b
    (its solution puts b at the far end, where nothing stands between). Returns it and b's height."""
    problem = loaded("gantry_tight")
    skeleton = lgp.read_skeleton("skeletons/gantry_tight.yaml", problem)
    solved = Carry(problem, skeleton, 3)
    a_goal = solved.bound.frames["a"][4][0, 3]
    b_goal = solved.bound.frames["b"][4][0, 3]
    assert a_goal < b_goal  # the solution: a on the near side, b on the far side
    frames = {b: f.copy() for b, f in solved.frames.items()}
    frames["b"][0, 3] = a_goal
    q_b = solved.q_b.copy()
    q_b[X] = b_goal
    carry = Carry(problem, skeleton, 3, frames, q_b)
    return carry, float(problem.scene.body("b").size[2])


@pytest.fixture(scope="module")
def dual_carry(loaded) -> tuple[Carry, float]:  # type: ignore[no-untyped-def]
    """gantry_dual's carry of b from `left` to `green` over c, which fills `red` between them
    (the keyframe program's own solution). Returns it and c's height."""
    problem = loaded("gantry_dual")
    skeleton = lgp.read_skeleton("skeletons/gantry_dual.yaml", problem)
    return Carry(problem, skeleton, 1), float(problem.scene.body("c").size[2])


def _assert_goes_over(carry: Carry, height: float, path: np.ndarray | None) -> None:
    assert path is not None, "no path: the planner could not leave the keyframes' height"
    assert path.shape == (STEPS + 1, carry.world.nq)
    np.testing.assert_array_equal(path[0], carry.q_a)
    np.testing.assert_array_equal(path[-1], carry.q_b)
    slack, where = path_slack(carry.check(), path, SUBSTEPS)
    assert slack >= 0.0, f"{where} short of its distance by {-slack:.4f} m"
    # both blocks stand on the same ground: the carried one rises by the other's height and more
    assert path[:, Z].max() - carry.q_a[Z] > height + carry.margin


@pytest.mark.parametrize("case", ["tight_carry", "dual_carry"])
def test_a_carry_at_one_height_plans_its_height_too(case: str, request) -> None:  # type: ignore[no-untyped-def]
    carry, height = request.getfixturevalue(case)
    assert carry.q_a[Z] == pytest.approx(carry.q_b[Z], abs=JOINT_EPS)  # the keyframes' heights agree
    assert carry.collides()  # the straight line goes through the block
    check = carry.check()
    assert check.dims.tolist() == [X, Z]  # z is planned although it does not change; fingers are not
    _assert_goes_over(carry, height, carry.plan())


def test_the_plan_is_seeded(dual_carry) -> None:  # type: ignore[no-untyped-def]
    carry, _ = dual_carry
    first, again = carry.plan(seed=4), carry.plan(seed=4)
    assert first is not None and again is not None
    np.testing.assert_array_equal(first, again)


def test_a_robot_that_stays_is_not_planned(loaded) -> None:  # type: ignore[no-untyped-def]
    """Two pandas: a segment in which only robot a moves, by one joint, plans all of a's arm
    joints and none of b's; a segment in which nothing moves plans nothing."""
    world = loaded("panda_handover").world
    sa, sb = world.q_slices["a"], world.q_slices["b"]
    q_a = world.q_start()
    q_b = q_a.copy()
    q_b[sa.start + 3] += 0.2
    q_b[sb.start + 1] += JOINT_EPS / 2  # below the threshold: b does not count as moving
    frames = {b.name: np.asarray(b.pose) for b in world.scene.objects}
    check = SegmentValidity(world, Mode((), ()), frames, q_a, q_b, 0.01)
    arm_a = [sa.start + i for i in range(sa.stop - sa.start) if i not in world.robots["a"].finger_idx]
    assert check.dims.tolist() == arm_a
    still = SegmentValidity(world, Mode((), ()), frames, q_a, q_a.copy(), 0.01)
    assert still.dims.size == 0
