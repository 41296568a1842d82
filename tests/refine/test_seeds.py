"""Robustness to the warm start's seed: the keyframes of the lab lie on the diagonal, so the
straight-line warm start of the path runs through the disc's centre, where the distance
gradients of the two ways around cancel; the seeded noise must break that symmetry, for
every seed, to a certified path of the same (mirror-symmetric) cost."""

from __future__ import annotations

import numpy as np
import pytest

SEEDS = range(5)


@pytest.fixture(scope="module")
def solutions(solved):  # type: ignore[no-untyped-def]
    """The seed lab solved at each seed (the session's solves: seed 0 is the default one)."""
    return {s: solved("seed_lab", seed=s) for s in SEEDS}


def _distance_to_centre(a: np.ndarray, b: np.ndarray) -> float:
    c = np.array([0.5, 0.5])
    t = float(np.clip((c - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0))
    return float(np.linalg.norm(c - (a + t * (b - a))))


@pytest.mark.parametrize("seed", SEEDS)
def test_every_seed_solves_and_certifies(solutions, seed: int) -> None:  # type: ignore[no-untyped-def]
    result = solutions[seed]
    assert result.status == "solved", result.reason
    best = result.best
    assert best.certificate.ok, best.certificate.summary()
    # the warm start of the path (straight lines between the solved keyframes) crosses the disc
    keys = best.trajectory.q[best.trajectory.keyframes]
    assert _distance_to_centre(keys[1], keys[2]) < 0.05


def test_costs_agree_across_seeds(solutions, record_property) -> None:  # type: ignore[no-untyped-def]
    costs = np.array([solutions[s].best.cost for s in SEEDS])
    record_property("costs", costs.tolist())
    assert costs.max() / costs.min() - 1 < 0.02, costs  # measured: equal to ~1e-11
    # the optima are mirror images across the diagonal x = y, whichever side a seed takes
    q = np.array([solutions[s].best.trajectory.q for s in SEEDS])
    above = q[:, 18, 1] > q[:, 18, 0]  # mid-carry: left of / above the diagonal
    record_property("sides", ["above" if a else "below" for a in above])
    for qs, up in zip(q, above):
        assert np.abs((qs if up == above[0] else qs[:, ::-1]) - q[0]).max() < 1e-3
