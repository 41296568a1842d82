"""The distance rows (lgp.refinement.distance_rows: Pinocchio joint Jacobians, closed-form
chain rule and curvature) against independent references:

* values and Jacobian against central differences of the distances;
* with the witnesses (normal n, body-fixed points l) frozen at x, the weighted sum
  φ(x) = Σ λ_m n_m · (w_b,m(x) − w_a,m(x)) built as a CasADi expression from the CasADi
  kinematics (lgp.geometry.kinematics, walked from the model, not Pinocchio's Jacobians):
  its gradient is Jᵀλ and its exact Hessian is the curvature the rows give IPOPT.

On programs with held objects (pick-place: a grasp fixes the box to the hand), placed ones
(tower: the boxes placed earlier are expressions of keyframes) and interpolated check points.
"""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import lgp
from lgp.geometry.pose import compose, pose_from_column
from lgp.problem.skeleton_file import read_skeleton
from lgp.refinement.layout import Layout
from lgp.refinement.program import build_program

ROOT = Path(__file__).resolve().parents[2]


def _program(name: str, steps: int, substeps: int):  # type: ignore[no-untyped-def]
    p = lgp.load(ROOT / "models" / name)
    sk = read_skeleton(ROOT / "skeletons" / f"{name}.yaml", p)
    switches, modes = p.modes(sk)
    return p.world, build_program(p.world, Layout(len(sk), steps, substeps), modes, switches)


@pytest.fixture(scope="module", params=[("panda_pick_place", 2, 1), ("panda_tower3", 1, 1)],
                ids=["pick", "tower"])
def case(request):  # type: ignore[no-untyped-def]
    world, prog = _program(*request.param)
    rng = np.random.default_rng(3)
    x = np.clip(np.tile(world.q_start(), prog.layout.points) + rng.normal(scale=0.3, size=prog.x.shape[0]),
                prog.lbx, prog.ubx)
    return world, prog, x


def _dense(sp: ca.Sparsity, nz: np.ndarray) -> np.ndarray:
    return np.array(ca.DM(sp, nz))


def test_jacobian_matches_central_differences(case) -> None:  # type: ignore[no-untyped-def]
    _, prog, x = case
    rows = prog.distances
    jac = _dense(rows.jacobian_sparsity, rows.jacobian(x))
    h, fd = 1e-6, np.zeros_like(jac)
    for k in range(x.size):
        e = np.zeros(x.size)
        e[k] = h
        fd[:, k] = (rows.distances(x + e) - rows.distances(x - e)) / (2 * h)
    uncapped = rows.distances(x) < rows.narrowphase.cap - 1e-4
    assert uncapped.sum() > 10
    assert np.abs(jac - fd)[uncapped].max() < 1e-6
    assert np.abs(fd).max() > 0.1  # not vacuous


def _frozen_sum(world, prog, x: np.ndarray, lam: np.ndarray) -> ca.SX:  # type: ignore[no-untyped-def]
    """φ(x) of the module docstring, on CasADi kinematics, witnesses frozen at x."""
    rows = prog.distances
    state = rows._state(x)
    xs = ca.SX.sym("x", x.size)
    q = ca.reshape(xs, world.nq, prog.layout.points)
    checks = prog.layout.check_points()
    table = rows.offsets.expression(xs)
    total = 0
    for s, sign, side in ((0, -1.0, prog.candidates.placements[0]), (1, 1.0, prog.candidates.placements[1])):
        placements = [side[i] for i in np.flatnonzero(prog.active)]
        for m, pl in enumerate(placements):
            c = checks[pl.check]
            nxt = min(c.index + 1, prog.layout.points - 1)
            offset = pose_from_column(table[:, pl.offset])
            pose = offset
            if pl.robot is not None:
                sl = world.q_slices[pl.robot]
                qc = (1 - c.alpha) * q[sl, c.index] + c.alpha * q[sl, nxt]
                pose = compose(world.robots[pl.robot].kinematics.joint_pose(qc, pl.joint), offset)
            w = pose[0] @ ca.DM(state.local[s][m]) + pose[1]
            total += sign * lam[m] * ca.dot(ca.DM(state.n[m]), w)
    return xs, total


def test_gradient_and_curvature_match_the_casadi_kinematics(case) -> None:  # type: ignore[no-untyped-def]
    world, prog, x = case
    rows = prog.distances
    lam = np.random.default_rng(5).normal(size=rows.size)
    xs, phi = _frozen_sum(world, prog, x, lam)
    grad, hess = ca.Function("ref", [xs], [ca.gradient(phi, xs), ca.hessian(phi, xs)[0]])(x)
    jac = _dense(rows.jacobian_sparsity, rows.jacobian(x))
    assert np.abs(jac.T @ lam - np.array(grad).ravel()).max() < 1e-9
    upper = _dense(rows.curvature_sparsity, rows.curvature(x, lam))
    full = upper + upper.T - np.diag(np.diag(upper))
    ref = np.array(hess)
    assert np.abs(full - ref).max() < 1e-9 * max(1.0, np.abs(ref).max())
    assert np.abs(ref).max() > 1e-2  # the rows do curve
    assert not np.tril(upper, -1).any()
