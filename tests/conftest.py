"""Fixtures shared by the end-to-end tests: the repository's models and the solved seed lab."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
MODELS = REPO / "models"
SEED_LAB = MODELS / "seed_lab"


@pytest.fixture
def make_lab(tmp_path: Path) -> Callable[[str], Path]:
    """Factory: `make_lab(name)` copies models/seed_lab to tmp_path/name, with models/robots
    beside it so the scene's `../robots/point_xy/point_xy.urdf` still resolves. Edit the copy,
    never the original."""

    def make(name: str = "lab") -> Path:
        robots = tmp_path / "robots"
        if not robots.exists():
            shutil.copytree(MODELS / "robots", robots)
        lab = tmp_path / name
        shutil.copytree(SEED_LAB, lab)
        return lab

    return make


@pytest.fixture(scope="session")
def seed_lab_problem():  # type: ignore[no-untyped-def]
    import lgp

    return lgp.load(SEED_LAB)


@pytest.fixture(scope="session")
def seed_lab_result(seed_lab_problem):  # type: ignore[no-untyped-def]
    """`lgp.solve` of the seed lab with the default options, solved once per session."""
    import lgp

    return lgp.solve(seed_lab_problem)
