"""Copies of the configuration problems to edit: `copied(name)` copies models/<name> with the
domains and robots beside it (so its `../domains/...` and `../robots/...` still resolve)."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture
def copied(tmp_path: Path) -> Callable[[str], Path]:
    """`copied(name)`: tmp_path/models/<name>, a copy of models/<name>, to edit."""

    def copy(name: str) -> Path:
        models = tmp_path / "models"
        for shared in ("domains", "robots"):
            if not (models / shared).exists():
                shutil.copytree(MODELS / shared, models / shared)
        shutil.copytree(MODELS / name, models / name)
        return models / name

    return copy


def replace_once(path: Path, old: str, new: str) -> None:
    """Replace the one occurrence of `old` in the file `path` (fails if it is not there once)."""
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {path}"
    path.write_text(text.replace(old, new))
