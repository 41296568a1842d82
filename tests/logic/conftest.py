"""Shared fixtures for the symbolic layer: the tiny PDDL models, each parsed once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

from lgp.logic.pddl_reader import load_task
from lgp.logic.strips import Task

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "models" / "tiny"
DATA = Path(__file__).resolve().parent / "data"


MODELS = {
    "lab": (TINY / "lab" / "domain.pddl", TINY / "lab" / "problem.pddl"),
    "blocks": (TINY / "blocks" / "domain.pddl", TINY / "blocks" / "problem.pddl"),
    "blocks4": (TINY / "blocks" / "domain.pddl", TINY / "blocks" / "problem4.pddl"),
    "reach": (DATA / "reach" / "domain.pddl", DATA / "reach" / "problem.pddl"),
}


@pytest.fixture(scope="session")
def model_paths() -> dict[str, tuple[Path, Path]]:
    """name -> (domain file, problem file) of every good test model."""
    return dict(MODELS)


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """tests/logic/data: the deliberately broken PDDL files."""
    return DATA


@pytest.fixture(scope="session")
def lab() -> Task:
    return load_task(*MODELS["lab"])


@pytest.fixture(scope="session")
def blocks() -> Task:
    return load_task(*MODELS["blocks"])


@pytest.fixture(scope="session")
def blocks4() -> Task:
    return load_task(*MODELS["blocks4"])


@pytest.fixture(scope="session")
def reach() -> Task:
    return load_task(*MODELS["reach"])
