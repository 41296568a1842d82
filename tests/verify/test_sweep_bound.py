"""The dense sweep's motion bound: no point of any body moves farther than it says (checked
with Pinocchio on random steps of the Panda), and skipping pairs on it leaves the reported
minimum distance and clearance exactly those of the exhaustive sweep."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import lgp
from lgp.logic.skeletons import Skeleton
from lgp.verify import motion
from lgp.verify.motion_bound import BodyMotion, MotionBound

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture(scope="module")
def panda_world():  # type: ignore[no-untyped-def]
    return lgp.load(MODELS / "panda_pick_place").world


def _corner_points(robot, data, gdata) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    """Per geometry, the world positions of its local AABB corners (points on or beyond the shape)."""
    out = []
    for g, placement in zip(robot.geometry.geometryObjects, gdata.oMg):
        g.geometry.computeLocalAABB()
        box = g.geometry.aabb_local
        lo, hi = np.array(box.min_), np.array(box.max_)
        out.append(np.array([placement.act(np.array(c)) for c in itertools.product(*zip(lo, hi))]))
    return out


def test_no_geometry_point_moves_more_than_its_bound(panda_world) -> None:  # type: ignore[no-untyped-def]
    robot = panda_world.robots["panda"]
    bound = MotionBound(panda_world)
    data, gdata = robot.model.createData(), robot.geometry.createData()
    rng = np.random.default_rng(0)
    lo, hi = panda_world.limits()
    ratios = []
    for _ in range(200):
        q = rng.uniform(lo, hi)
        dq = rng.normal(scale=0.004, size=q.shape)
        pts = []
        for x in (q, q + dq):
            pin.framesForwardKinematics(robot.model, data, x)
            pin.updateGeometryPlacements(robot.model, data, robot.geometry, gdata)
            pts.append(_corner_points(robot, data, gdata))
        for g, (a, b) in enumerate(zip(*pts)):
            moved, limit = np.linalg.norm(b - a, axis=1).max(), bound.link("panda", g, dq)
            assert moved <= limit + 1e-12, (robot.geometry.geometryObjects[g].name, moved, limit)
            ratios.append(moved / limit if limit else 1.0)
    assert bound.link("panda", 0, np.full(9, 0.01)) == 0.0  # the base link does not move
    assert np.median(ratios) > 0.05  # the bounds are not vacuous


def test_the_vectorised_bounds_are_the_per_body_ones(panda_world) -> None:  # type: ignore[no-untyped-def]
    bound = MotionBound(panda_world)
    refs = [("link", "panda", g) for g in range(len(bound.links["panda"]))]
    refs += [("object", "b1"), ("obstacle", "table")]
    motion = bound.body_rows(refs, {"b1": "panda"}, {"b1": 0.04})
    dq = np.random.default_rng(2).normal(scale=0.003, size=9)
    expected = [bound.link("panda", g, dq) for g in range(len(refs) - 2)]
    expected += [bound.held("panda", 0.04, dq), 0.0]
    assert np.allclose(motion(dq), expected, rtol=1e-12, atol=0)


def test_a_held_point_moves_no_more_than_its_bound(panda_world) -> None:  # type: ignore[no-untyped-def]
    robot = panda_world.robots["panda"]
    bound = MotionBound(panda_world)
    data = robot.model.createData()
    rng = np.random.default_rng(1)
    lo, hi = panda_world.limits()
    tip = np.array([0.03, -0.02, 0.05])  # a corner of a held box, in the gripper frame
    for _ in range(200):
        q, dq = rng.uniform(lo, hi), rng.normal(scale=0.004, size=9)
        ends = []
        for x in (q, q + dq):
            pin.framesForwardKinematics(robot.model, data, x)
            ends.append(data.oMf[robot.gripper_frame].act(tip))
        assert np.linalg.norm(ends[1] - ends[0]) <= bound.held("panda", float(np.linalg.norm(tip)), dq)


def test_a_point_robot_moves_by_its_prismatic_steps() -> None:
    world = lgp.load(MODELS / "seed_lab").world
    bound = MotionBound(world)
    assert bound.link("r", 0, np.array([0.003, -0.004])) == pytest.approx(0.007)


def test_skipping_pairs_keeps_the_exact_minimum(monkeypatch, panda_world, loaded, solved) -> None:  # type: ignore
    problem = loaded("panda_pick_place")
    sol = solved("panda_pick_place").best  # the session's (tests/conftest.py)
    switches, _ = problem.modes(sol.skeleton)
    fast = motion.sweep(problem.world, sol.trajectory, switches)
    # an infinite motion bound: every pair at every sample, and no bisection (it cannot settle anything)
    monkeypatch.setattr(BodyMotion, "__call__", lambda self, dq: np.full(self.scale.shape, np.inf))
    full = motion.sweep(problem.world, sol.trajectory, switches)
    # coal's GJK answers the same query to within a few 1e-7 m, depending on its warm start
    assert fast.worst <= full.worst + 1e-6 and fast.clearance <= full.clearance + 1e-6
    if "between samples" not in fast.where:
        assert (fast.worst, fast.where) == (full.worst, full.where)
    assert fast.samples < full.samples / 2


def _lab_pass(problem, q: np.ndarray):  # type: ignore[no-untyped-def]
    """The seed lab's robot, holding nothing, moving along q (points × 2) after its start."""
    from lgp.modes.trajectory import Trajectory

    switches, modes = problem.modes(Skeleton((), (problem.task.init,)))
    frames = {b.name: np.repeat(b.pose[None], len(q), axis=0) for b in problem.world.scene.objects}
    return Trajectory(np.arange(len(q), dtype=float), q, frames, [0, len(q) - 1], modes * 2), switches


def test_a_step_through_the_disc_between_samples_is_caught() -> None:
    """Coarse samples on both sides of the disc (radius 0.2 at (0.5, 0.5)): only the continuous
    check sees the robot pass through it."""
    problem = lgp.load(MODELS / "seed_lab")
    traj, switches = _lab_pass(problem, np.array([[0.1, 0.1], [0.25, 0.5], [0.75, 0.5], [0.9, 0.9]]))
    result = motion.sweep(problem.world, traj, switches, resolution=1.0)
    assert not result.ok and "disc" in result.where and "between samples" in result.where
    assert result.worst < -0.1
    clear, switches = _lab_pass(problem, np.array([[0.1, 0.1], [0.1, 0.9], [0.9, 0.9]]))
    assert motion.sweep(problem.world, clear, switches, resolution=1.0).ok
