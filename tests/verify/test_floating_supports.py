"""A goal on a support nothing carries is refused before any search (lgp.solver.floating_goal,
lgp.verify.supports.floating): `lgp solve` exits 1 and says which support floats.

panda_pick_place's table is a 0.6 x 1.0 x 0.04 m slab centred at (0.55, 0, -0.02): its top
face is at z = 0 in the world, 0.02 in its own frame, and the goal region
[0.45, 0.15, 0.55, 0.25] (world) is [-0.10, 0.15, 0.00, 0.25] in the table's frame.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

import lgp
from lgp.cli import main
from lgp.solver import floating_goal

MODELS = Path(__file__).resolve().parents[2] / "models"
PICK_PLACE = MODELS / "panda_pick_place"
GOAL = "goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}"


def problem_with_goal(tmp_path: Path, goal: str) -> Path:
    """models/panda_pick_place copied to tmp_path (its scene names the bundled domain, so the
    copy loads anywhere), its support `goal` declared as `goal` (a YAML flow mapping)."""
    folder = tmp_path / "pick_place"
    shutil.copytree(PICK_PLACE, folder)
    scene = folder / "scene.yaml"
    text = scene.read_text()
    assert "domain: blocks" in text and GOAL in text
    scene.write_text(text.replace(GOAL, f"goal: {goal}"))
    return folder


FLOATING = {
    "region raised to 0.2 m": "{region: [0.45, 0.15, 0.55, 0.25], height: 0.2}",
    "on the table, 8 cm above its top": "{body: table, region: [-0.1, 0.15, 0.0, 0.25], height: 0.10}",
}
#: the same supports where a body carries them (controls: not floating)
CARRIED = {
    "region at the table top": "{region: [0.45, 0.15, 0.55, 0.25], height: 0.0}",
    "on the table, at its top": "{body: table, region: [-0.1, 0.15, 0.0, 0.25], height: 0.02}",
}


@pytest.mark.parametrize("goal", FLOATING.values(), ids=FLOATING.keys())
def test_a_floating_goal_support_is_refused(tmp_path: Path, capsys, goal: str) -> None:  # type: ignore[no-untyped-def]
    folder = problem_with_goal(tmp_path, goal)
    rc = main(["solve", str(folder)])
    out, err = capsys.readouterr()
    assert rc == 1, out + err
    status = next(line for line in out.splitlines() if line.startswith("status"))
    assert status.startswith("status    infeasible: the goal on(b1,goal) can never hold: support goal"), \
        status
    assert "floats" in status, status


@pytest.mark.parametrize("goal", CARRIED.values(), ids=CARRIED.keys())
def test_a_carried_goal_support_is_not_refused(tmp_path: Path, goal: str) -> None:
    assert floating_goal(lgp.load(problem_with_goal(tmp_path, goal))) == ""
