"""`--budget` is kept within 10 % + 50 ms from the start of `lgp.solve` to its return, for generated
towers of 5-8 boxes and the bundled problems, with a status and reason that name the limit.
Wall-clock assertions: run with `-m timing` on an idle machine (2 shared cores make them flaky)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from towers import write_tower

import lgp

MODELS = Path(__file__).resolve().parents[2] / "models"
BUNDLED = sorted(p.name for p in MODELS.iterdir() if (p / "problem.pddl").is_file())
BUDGETS = (0.5, 1.0, 5.0)


def _kept(problem, budget: float) -> None:  # type: ignore[no-untyped-def]
    _ = problem.world  # the robot loaded: loading is not part of the solve
    t0 = time.perf_counter()
    result = lgp.solve(problem, lgp.SolveOptions(budget_s=budget))
    took = time.perf_counter() - t0
    assert took <= 1.1 * budget + 0.05, f"{problem.name} at --budget {budget}: {took:.3f} s ({result.status})"
    if result.status == "capped":  # the state cap reached within the budget (towers of 7, 8 in 5 s)
        assert "capped at 200000 states (max_states)" in result.reason, result.reason
    elif result.status in ("infeasible", "length-limit"):  # the tree ran out before the budget did
        assert took < budget and "budget" not in result.reason, result.reason  # (ur5_gripper_shelf, 2 s)
    elif result.status != "solved":
        assert result.status == "budget", result.reason
        assert result.reason.startswith(f"budget of {budget:g} s spent"), result.reason


@pytest.mark.timing
@pytest.mark.parametrize("boxes", [5, 6, 7, 8])
def test_towers_of_5_to_8_boxes_keep_every_budget(boxes: int, tmp_path: Path) -> None:
    problem = lgp.load(write_tower(tmp_path / f"tower{boxes}", boxes))
    for budget in BUDGETS:
        _kept(problem, budget)


@pytest.mark.timing
@pytest.mark.parametrize("name", BUNDLED)
def test_bundled_problems_keep_every_budget(name: str) -> None:
    problem = lgp.load(MODELS / name)
    for budget in BUDGETS:
        _kept(problem, budget)
