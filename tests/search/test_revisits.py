"""Revisits (lgp.search.anytime._revisit): once the tree is exhausted with nothing certified,
the skeletons whose keyframes were feasible but whose paths failed are solved again, each round
with another seed, before the search answers. The first path is made to fail (its Solution
replaced by a failed one); the rest is the real search on seed_lab's one skeleton of 2 actions."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest

import lgp
from lgp.search import anytime
from lgp.search.anytime import revisit_seed


def _first_path_fails(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """The seeds refined_path is called with; its first call's Solution is made a failure."""
    seeds: list[int] = []
    real = anytime.refined_path

    def failing_once(problem: Any, bound: Any, options: Any, deadline: Any = None) -> Any:
        seeds.append(options.seed)
        sol = real(problem, bound, options, deadline)
        return replace(sol, status="uncertified", reason="made to fail") if len(seeds) == 1 else sol

    monkeypatch.setattr(anytime, "refined_path", failing_once)
    return seeds


def test_a_failed_path_is_solved_again_with_another_seed_once_the_tree_is_exhausted(
        loaded, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    seeds = _first_path_fails(monkeypatch)
    result = lgp.solve(loaded("seed_lab"), lgp.SolveOptions(seed=5, max_length=2))
    assert result.status == "solved", result.reason
    assert seeds == [5, revisit_seed(5, 1)] and result.search["revisits"] == 1
    assert result.search["skeletons"] == 1 and result.best.certificate.ok


def test_without_revisits_the_search_answers_at_once(loaded, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    seeds = _first_path_fails(monkeypatch)
    result = lgp.solve(loaded("seed_lab"), lgp.SolveOptions(seed=5, max_length=2, revisits=0))
    assert result.status != "solved" and seeds == [5] and result.search["revisits"] == 0


def test_revisit_seeds_differ_and_stay_valid_seeds() -> None:
    seeds = [revisit_seed(2**32 - 1, k) for k in range(1, 5)]
    assert len(set(seeds)) == 4 and all(0 <= s < 2**32 for s in seeds) and 2**32 - 1 not in seeds


def _first_keyframes_stall(monkeypatch: pytest.MonkeyPatch, violation: float, status: str) -> list[int]:
    """The seeds PrefixBounds solves the whole skeleton's keyframe program with; the first such
    result is made a stop short of feasible (`status`, `violation`)."""
    from lgp.search import bounds as bounds_module

    seeds: list[int] = []
    real = bounds_module.keyframe_bound

    def stalling(problem: Any, skeleton: Any, options: Any, *args: Any, **kw: Any) -> Any:
        bound = real(problem, skeleton, options, *args, **kw)
        if len(skeleton) < 2:  # a prefix
            return bound
        seeds.append(options.seed)
        if len(seeds) > 1:
            return bound
        failed = replace(bound.result, success=False, status=status, violation=violation)
        return replace(bound, result=failed, blame=1)

    monkeypatch.setattr(bounds_module, "keyframe_bound", stalling)
    return seeds


def test_keyframes_stopped_just_short_of_feasible_are_solved_again_with_another_seed(
        loaded, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    """IPOPT's iteration limit 1 mm short of feasible is a local verdict: once the tree is
    exhausted the keyframes are solved again with the revisit seed, and the path certified."""
    seeds = _first_keyframes_stall(monkeypatch, 1e-3, "Maximum_Iterations_Exceeded")
    result = lgp.solve(loaded("seed_lab"), lgp.SolveOptions(seed=5, max_length=2))
    assert result.status == "solved", result.reason
    assert seeds[0] == 5 and revisit_seed(5, 1) in seeds and result.search["revisits"] == 1
    assert result.best.certificate.ok


@pytest.mark.parametrize("violation, status", [(1e-3, "Infeasible_Problem_Detected"),  # IPOPT's verdict
                                               (0.05, "Maximum_Iterations_Exceeded")])  # 5 cm short
def test_keyframes_infeasible_or_far_from_feasible_are_not_revisited(
        loaded, monkeypatch: pytest.MonkeyPatch, violation: float, status: str) -> None:  # type: ignore[no-untyped-def]
    seeds = _first_keyframes_stall(monkeypatch, violation, status)
    result = lgp.solve(loaded("seed_lab"), lgp.SolveOptions(seed=5, max_length=2))
    assert result.status != "solved" and seeds == [5] and result.search["revisits"] == 0
