"""Fixtures of the manipulation tests: the Panda and UR5 problems, each solved once per session.

`solved(name)` solves `models/<name>` with the default options the first time it is asked for
and returns the same `(problem, result)` afterwards, so the solution tests share one solve.
`copy_problem(name)` copies a problem folder into tmp_path with `models/domains` beside it
(the scenes name their domain as `../domains/blocks`); edit the copy, never the original.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from manipulation_helpers import MODELS


@pytest.fixture
def copy_problem(tmp_path: Path) -> Callable[[str], Path]:
    def make(name: str, as_name: str | None = None) -> Path:
        domains = tmp_path / "domains"
        if not domains.exists():
            shutil.copytree(MODELS / "domains", domains)
        dest = tmp_path / (as_name or name)
        shutil.copytree(MODELS / name, dest)
        return dest

    return make


class _Solved:
    """Lazy per-session cache of `(problem, lgp.solve(problem))` by problem name."""

    def __init__(self) -> None:
        self._cache: dict[str, tuple[Any, Any]] = {}

    def __call__(self, name: str) -> tuple[Any, Any]:
        if name not in self._cache:
            import lgp

            problem = lgp.load(MODELS / name)
            self._cache[name] = (problem, lgp.solve(problem))
        return self._cache[name]


@pytest.fixture(scope="session")
def solved() -> _Solved:
    return _Solved()
