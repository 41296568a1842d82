"""Notebooks are committed without outputs and executed headless here (cwd = notebooks/, as a
reader runs them), so they cannot drift: each must run without error, draw at least one picture
(an image/png output) and print what it teaches (the texts below)."""

from __future__ import annotations

from pathlib import Path

import pytest

FOLDER = Path(__file__).resolve().parents[2] / "notebooks"
NOTEBOOKS = sorted(FOLDER.glob("*.ipynb"))

#: per notebook, texts its outputs must contain
EXPECTED = {
    "seed_lesson.ipynb": [
        "G ⊆ s_2: True",
        "s_k ⊆ Φ(q_k): True",
        "not certified: fluents: keyframe 2",  # Problem 2 (a): the box let go short of the shelf
        "not certified: collisions",  # Problem 2 (b): a path point inside the disc
    ],
    "panda_tower.ipynb": ["panda_pick_place: solved", "panda_tower3: solved", "certificate holds",
                          "<iframe srcdoc="],
    "search_tree.ipynb": ["INFEASIBLE", "blames action", "solved "],
    "benchmark.ipynb": ["exit code 0", "certified=True"],
}


def test_every_notebook_is_checked() -> None:
    assert sorted(p.name for p in NOTEBOOKS) == sorted(EXPECTED)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_runs_and_draws(path: Path) -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("matplotlib")  # matplotlib and networkx: the notebooks' own dependencies
    pytest.importorskip("networkx")
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert all(not c.outputs and c.execution_count is None for c in code), "commit notebooks without outputs"
    assert all(c.get("id") for c in nb.cells), "cells need ids (write notebooks with nbformat v4.5+)"
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(FOLDER)}}).execute()
    outputs = [o for c in code for o in c.outputs]
    assert any("image/png" in o.get("data", {}) for o in outputs), "a notebook here teaches with pictures"
    text = "".join(o.get("text", "") + o.get("data", {}).get("text/html", "") for o in outputs)
    missing = [t for t in EXPECTED.get(path.name, []) if t not in text]
    assert not missing, f"{path.name}: outputs lack {missing}"
