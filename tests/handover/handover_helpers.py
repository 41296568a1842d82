"""Helpers of the handover tests (imported by the test modules and conftest.py)."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
PROBLEM = MODELS / "panda_handover"
SKELETON = REPO / "skeletons" / "panda_handover.yaml"


def write_skeleton(path: Path, *actions: str) -> Path:
    """A skeleton file of `actions` ("pick a b1 table_a", ...) for panda_handover."""
    lines = ["problem: panda_handover", "skeleton:"] + [f"- [{', '.join(a.split())}]" for a in actions]
    path.write_text("\n".join(lines) + "\n")
    return path
