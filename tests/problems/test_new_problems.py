"""Bundled problems written from their descriptions, as an outside user would: an x-z gantry
(gantry_tight, gantry_blocked, gantry_dual), a blocked Panda tower (panda_tower4_blocked) and a
planar 2R arm (planar2r_relay, planar2r_relay_flip, planar2r_relay_side).

Every problem's start is accepted and its skeleton file reads. Those that solved on at least 4
of seeds 0-4 when they were written are solved at seed 0: by the tree search, except
panda_tower4_blocked, whose search took 53-63 s there (its skeleton file: 6-10 s).
planar2r_relay_side solved on none (keyframes infeasible), so it has no solve test.
"""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

PROBLEMS = [
    "gantry_tight",
    "gantry_blocked",
    "gantry_dual",
    "panda_tower4_blocked",
    "planar2r_relay",
    "planar2r_relay_flip",
    "planar2r_relay_side",
]
SEARCH_SOLVES = ["gantry_tight", "gantry_blocked", "gantry_dual", "planar2r_relay", "planar2r_relay_flip",
                 "planar2r_relay_side"]
SKELETON_SOLVES = ["panda_tower4_blocked"]


@pytest.mark.parametrize("name", PROBLEMS)
def test_start_is_accepted(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    import lgp.solver

    lgp.solver.check_start(loaded(name))


@pytest.mark.parametrize("name", PROBLEMS)
def test_skeleton_file_reads(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    import lgp

    problem = loaded(name)
    skeleton = lgp.read_skeleton(REPO / "skeletons" / f"{name}.yaml", problem)
    assert len(skeleton) > 0
    assert problem.task.goal.satisfied(skeleton.states[-1])


@pytest.mark.slow
@pytest.mark.parametrize("name", SEARCH_SOLVES)
def test_search_solves_at_seed_0(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    import lgp

    result = lgp.solve(loaded(name), lgp.SolveOptions(seed=0, budget_s=120.0))
    assert result.status == "solved", result.reason
    assert result.best is not None and result.best.certificate.ok, result.reason


@pytest.mark.slow
@pytest.mark.parametrize("name", SKELETON_SOLVES)
def test_skeleton_solves_at_seed_0(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    import lgp

    problem = loaded(name)
    skeleton = lgp.read_skeleton(REPO / "skeletons" / f"{name}.yaml", problem)
    result = lgp.solve(problem, lgp.SolveOptions(seed=0, budget_s=120.0), skeleton=skeleton)
    assert result.status == "solved", result.reason
    assert result.best is not None and result.best.certificate.ok, result.reason
