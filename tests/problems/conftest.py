"""Fixtures for the search benchmark problems: each (problem, skeleton file) solved once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def solved_file():  # type: ignore[no-untyped-def]
    """`solved_file(problem, skeleton_file)` -> (problem, skeleton, result), cached per session."""
    import lgp

    cache: dict[tuple[str, str], tuple] = {}

    def get(name: str, skeleton_file: str):  # type: ignore[no-untyped-def]
        key = (name, skeleton_file)
        if key not in cache:
            problem = lgp.load(REPO / "models" / name)
            skeleton = lgp.read_skeleton(REPO / "skeletons" / f"{skeleton_file}.yaml", problem)
            cache[key] = (problem, skeleton, lgp.solve(problem, skeleton=skeleton))
        return cache[key]

    return get
