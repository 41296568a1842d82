"""Fixtures of the manipulation tests: the Panda and UR5 problems, each solved once per session.

`solved(name)` is `(problem, result)` of `models/<name>` solved with the default options: the
session's load and solve (tests/conftest.py), shared with the outside re-check and the verify
tests. Read-only: copy before editing.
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


@pytest.fixture(scope="session")
def solved(loaded, solved) -> Callable[[str], tuple[Any, Any]]:  # type: ignore[no-untyped-def]
    """`solved(name)` -> `(problem, result)`; overrides the session's `solved` (the result
    alone), which it asks for under the same name, as pytest allows."""
    return lambda name: (loaded(name), solved(name))
