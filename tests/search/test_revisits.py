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
