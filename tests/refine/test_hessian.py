"""The Hessians handed to IPOPT (lgp.refinement.nlp.hessian_of_lagrangian) against central
finite differences of gradients, on the Panda pick-and-place keyframe program:

* flat: exactly ∇²(σ f + λ_c · named rows), the distance rows contributing nothing;
* linear-distances: that plus the curvature of the distance rows with their witnesses frozen
  (every signed distance linear in the poses of its two bodies, the poses' curvature in q kept).
"""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from finite_differences import central_jacobian

import lgp
from lgp.logic.skeletons import skeletons
from lgp.refinement.layout import Layout
from lgp.refinement.nlp import hessian_of_lagrangian
from lgp.refinement.program import build_program

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture(scope="module")
def program():  # type: ignore[no-untyped-def]
    p = lgp.load(MODELS / "panda_pick_place")
    sk = next(iter(skeletons(p.task)))
    switches, modes = p.modes(sk)
    return build_program(p.world, Layout(len(sk), 2, 1), modes, switches), p.world


def _full(h: np.ndarray) -> np.ndarray:
    """The symmetric matrix of an upper triangle."""
    return h + h.T - np.diag(np.diag(h))


def _point(prog, world, seed: int):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    x = np.clip(np.tile(world.q_start(), prog.layout.points) + rng.normal(scale=0.3, size=prog.x.shape[0]),
                prog.lbx, prog.ubx)
    lam = rng.normal(size=prog.g.shape[0])
    return x, 0.7, lam


@pytest.mark.parametrize("seed", [0, 1])
def test_flat_hessian_is_the_exact_hessian_of_the_named_rows(program, seed: int) -> None:  # type: ignore[no-untyped-def]
    prog, world = program
    hess = hessian_of_lagrangian(prog, pose_curvature=False)
    x, sigma, lam = _point(prog, world, seed)
    f, c = prog.f, prog.curved
    lagrangian = sigma * f + ca.dot(ca.DM(lam[:prog.named_size]), c)
    grad = ca.Function("grad", [prog.x], [ca.gradient(lagrangian, prog.x)])
    h = _full(np.array(hess(x, [], sigma, lam)))
    fd = central_jacobian(grad, x)
    assert np.abs(h - fd).max() < 1e-5 * max(1.0, np.abs(fd).max())
    assert np.abs(h).max() > 0.1  # not vacuous


@pytest.mark.parametrize("seed", [0, 1])
def test_linear_distances_add_the_distance_rows_curvature(program, seed: int) -> None:  # type: ignore[no-untyped-def]
    """The curvature itself is checked against the CasADi kinematics in test_distance_rows."""
    prog, world = program
    x, sigma, lam = _point(prog, world, seed)
    flat = np.array(hessian_of_lagrangian(prog, pose_curvature=False)(x, [], sigma, lam))
    full = np.array(hessian_of_lagrangian(prog, pose_curvature=True)(x, [], sigma, lam))
    rows = prog.distances
    curvature = np.array(ca.DM(rows.curvature_sparsity, rows.curvature(x, lam[prog.named_size:])))
    assert np.abs((full - flat) - curvature).max() < 1e-12
    assert np.abs(curvature).max() > 1e-3  # the distance rows do curve
