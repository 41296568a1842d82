"""Keyframe multi-start: a restart from a random configuration in the joint box is another
sample of R(s_1) × … × R(s_T), deterministic given the seed, within the limits."""

from __future__ import annotations

import numpy as np

import lgp
from lgp.refinement.keyframe_stage import keyframe_bound, restart
from lgp.refinement.options import RefineOptions
from lgp.refinement.runs import skeleton_rng

MODELS = "models"


def test_restarts_are_seeded_and_within_the_limits() -> None:
    world = lgp.load(f"{MODELS}/panda_pick_place").world
    x = np.tile(world.q_start(), 3)
    a = restart(world, x, np.random.default_rng(1)).reshape(3, -1)
    b = restart(world, x, np.random.default_rng(1)).reshape(3, -1)
    lo, hi = world.limits()
    assert np.array_equal(a, b) and np.array_equal(a[0], world.q_start())
    assert (a[1:] >= lo).all() and (a[1:] <= hi).all() and np.abs(a[1] - a[2]).max() > 0.1


def test_a_restart_finds_other_feasible_keyframes() -> None:
    problem = lgp.load(f"{MODELS}/panda_pick_place")
    skeleton = lgp.read_skeleton("skeletons/panda_pick_place.yaml", problem)
    opts = RefineOptions()
    first = keyframe_bound(problem, skeleton, opts)
    again = keyframe_bound(problem, skeleton, opts, attempts=range(2, 3))
    same = keyframe_bound(problem, skeleton, opts, attempts=range(2, 3))
    assert first.feasible and again.feasible
    assert np.abs(again.q - first.q).max() > 1e-3  # another basin
    assert np.allclose(again.q, same.q)  # deterministic
    assert skeleton_rng(skeleton, 0, 2).integers(1 << 30) == skeleton_rng(skeleton, 0, 2).integers(1 << 30)


def test_a_failed_keyframe_program_is_retried_with_the_fallback_hessian(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """The retry of a keyframe program IPOPT gave up on (here: at its 2-iteration limit) solves
    with the limited-memory Hessian, the first attempt with the configured one; a first attempt
    that succeeds is not retried."""
    from lgp.refinement import keyframe_stage
    from lgp.refinement.nlp import NlpOptions
    from lgp.refinement.stage import FALLBACK_HESSIAN

    problem = lgp.load(f"{MODELS}/panda_pick_place")
    skeleton = lgp.read_skeleton("skeletons/panda_pick_place.yaml", problem)
    hessians: list[str] = []
    real = keyframe_stage.solve_stage

    def recorded(world, layout, modes, switches, x0, options, hessian, *rest, **kw):  # type: ignore[no-untyped-def]
        hessians.append(hessian)
        return real(world, layout, modes, switches, x0, options, hessian, *rest, **kw)

    monkeypatch.setattr(keyframe_stage, "solve_stage", recorded)
    opts = RefineOptions(nlp=NlpOptions(max_iter=2))
    bound = keyframe_bound(problem, skeleton, opts)
    assert not bound.feasible and hessians[:2] == [opts.keyframe_hessian, FALLBACK_HESSIAN]
    assert set(hessians[2:]) <= {opts.keyframe_hessian}  # the grasp's other side, if tried (grasp_sides)
    hessians.clear()
    assert keyframe_bound(problem, skeleton, RefineOptions()).feasible and hessians == [opts.keyframe_hessian]
