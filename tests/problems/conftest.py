"""Fixtures for the search benchmark problems: each (problem, skeleton file) solved once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def solved_file(loaded, refined):  # type: ignore[no-untyped-def]
    """`solved_file(problem, skeleton_file)` -> (problem, skeleton, result): the session's load and
    skeleton solve (tests/conftest.py), shared with the other tests that solve that file. Read-only."""
    import lgp

    def get(name: str, skeleton_file: str):  # type: ignore[no-untyped-def]
        problem = loaded(name)
        skeleton = lgp.read_skeleton(REPO / "skeletons" / f"{skeleton_file}.yaml", problem)
        return problem, skeleton, refined(name, skeleton_file)

    return get
