"""Fixtures of the handover tests: the two-Panda problem `models/panda_handover` and its skeleton
pick(a) ; handover(a, b) ; place(b); the problem is the session's (`loaded`, tests/conftest.py)."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from handover_helpers import MODELS, PROBLEM, SKELETON


@pytest.fixture(scope="module")
def handover(loaded) -> tuple[Any, Any, list, list]:  # type: ignore[no-untyped-def]
    """(problem, skeleton, switches, modes) of the handover skeleton; the world is loaded lazily."""
    import lgp

    problem = loaded(PROBLEM)
    skeleton = lgp.read_skeleton(SKELETON, problem)
    switches, modes = problem.modes(skeleton)
    return problem, skeleton, switches, modes


@pytest.fixture
def copy_handover(tmp_path: Path) -> Callable[[], Path]:
    """Copy panda_handover into tmp_path with its domain beside it; edit the copy only."""

    def make() -> Path:
        shutil.copytree(MODELS / "domains" / "handover", tmp_path / "domains" / "handover")
        return Path(shutil.copytree(PROBLEM, tmp_path / "panda_handover"))

    return make
