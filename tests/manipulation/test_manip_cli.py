"""`lgp solve` on the manipulation problems as a user runs it (by `lgp.cli.main` in this
process, tests/cli_in_process.py): skeleton files, one-line input errors (exit 2,
`lgp: error: FILE[:LINE]: what`, no traceback), HTML export.

Variants of the problems are copies in tmp_path with `models/domains` beside them.
"""

from __future__ import annotations

import json
import re
import subprocess
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from manipulation_helpers import MODELS, assert_input_error, lgp_cli, replace_once

from lgp.viz.recording import embedded_commands

TOWER = MODELS / "panda_tower3"
PICK_PLACE = MODELS / "panda_pick_place"
TOWER_STEPS = [["pick", "panda", "b1", "table"], ["place", "panda", "b1", "spot"],
               ["pick", "panda", "b2", "table"], ["stack", "panda", "b2", "b1"],
               ["pick", "panda", "b3", "table"], ["stack", "panda", "b3", "b2"]]
TOWER_LINE = ("pick(panda,b1,table) ; place(panda,b1,spot) ; pick(panda,b2,table) ; stack(panda,b2,b1) ; "
              "pick(panda,b3,table) ; stack(panda,b3,b2)")


def solve(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    return lgp_cli("solve", *args, cwd=cwd)


# --- skeleton files ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def tower_runs(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    """`--skeleton F --save-skeleton OUT --json J` on the tower, then `--skeleton OUT`."""
    tmp = tmp_path_factory.mktemp("tower")
    given = tmp / "tower.yaml"
    lines = ["problem: panda_tower3", "skeleton:"] + [f"  - [{', '.join(s)}]" for s in TOWER_STEPS]
    given.write_text("\n".join(lines) + "\n")
    saved, out = tmp / "saved.yaml", tmp / "out.json"
    first = solve(TOWER, "--skeleton", given, "--save-skeleton", saved, "--json", out, cwd=tmp)
    again = solve(TOWER, "--skeleton", saved, cwd=tmp) if saved.exists() else None
    return first, saved, json.loads(out.read_text()) if out.exists() else {}, again


def test_tower_skeleton_file_solves(tower_runs) -> None:  # type: ignore[no-untyped-def]
    proc, _, data, _ = tower_runs
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert proc.stderr == ""
    assert TOWER_LINE in proc.stdout and "certificate holds" in proc.stdout
    assert data["status"] == "solved" and data["certified"] is True and data["skeleton"] == TOWER_STEPS
    assert len(data["candidates"]) == 1  # the given skeleton only: no search


def test_saved_skeleton_is_that_skeleton_and_solves_again(tower_runs) -> None:  # type: ignore[no-untyped-def]
    _, saved, _, again = tower_runs
    assert saved.is_file()
    assert yaml.safe_load(saved.read_text()) == {"problem": "panda_tower3", "skeleton": TOWER_STEPS}
    assert again is not None and again.returncode == 0, (again.stdout, again.stderr)
    assert TOWER_LINE in again.stdout and "certificate holds" in again.stdout


# --- HTML export (and a skeleton saved from the search) ---------------------------------------


@pytest.fixture(scope="module")
def pick_place_html(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    tmp = tmp_path_factory.mktemp("html")
    html, saved = tmp / "out.html", tmp / "found.yaml"
    proc = solve(PICK_PLACE, "--html", html, "--save-skeleton", saved, cwd=tmp)
    return proc, html, saved, tmp


def test_html_export_is_one_self_contained_file(pick_place_html) -> None:  # type: ignore[no-untyped-def]
    proc, html, _, _ = pick_place_html
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert f"animation {html}" in proc.stdout
    assert html.is_file() and 0 < html.stat().st_size < 5 * 1024 * 1024
    page = html.read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    assert 'src="http' not in page and 'href="http' not in page
    assert not re.search(r"""\b(?:src|href)\s*=\s*["']?(?:https?:)?//""", page, re.IGNORECASE)
    commands = embedded_commands(page)
    paths = {c.get("path", "") for c in commands}
    assert any(p.startswith("/meshcat/robots/panda/") for p in paths)
    assert "/meshcat/objects/b1" in paths and "/meshcat/objects/table" in paths
    assert any(c.get("type") == "set_animation" for c in commands)


def test_skeleton_saved_from_the_search_solves_again(pick_place_html) -> None:  # type: ignore[no-untyped-def]
    _, _, saved, tmp = pick_place_html
    assert yaml.safe_load(saved.read_text())["skeleton"] == [["pick", "panda", "b1", "table"],
                                                             ["place", "panda", "b1", "goal"]]
    proc = solve(PICK_PLACE, "--skeleton", saved, cwd=tmp)
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert "pick(panda,b1,table) ; place(panda,b1,goal)" in proc.stdout


# --- bad input ----------------------------------------------------------------------------------


def test_unknown_robot_model_lists_the_known_ones(copy_problem: Callable[..., Path], tmp_path: Path) -> None:
    folder = copy_problem("panda_pick_place")
    scene = folder / "scene.yaml"
    replace_once(scene, "model: panda ", "model: pandaa ")
    err = assert_input_error(solve(folder, cwd=tmp_path), f"{scene}:5:", "'pandaa'")
    known = err.split("known: ")[1]
    assert "panda" in known and "ur5" in known


def _edited(name: str, old: str, new: str) -> Callable[[Callable[..., Path]], Path]:
    """A maker of a copy of problem `name` whose scene.yaml has `old` replaced by `new`."""

    def make(copy_problem: Callable[..., Path]) -> Path:
        folder = copy_problem(name)
        replace_once(folder / "scene.yaml", old, new)
        return folder

    return make


_PANDA_BASE = "    base: [0.0, 0.0, 0.0]\n"
_bad_gripper = _edited("panda_pick_place", _PANDA_BASE, _PANDA_BASE + "    gripper: panda_hand_tcpp\n")
_bad_tool_parent = _edited("ur5_pick_place", "parent: tool0,", "parent: tool00,")
_bad_finger = _edited("panda_pick_place", _PANDA_BASE, _PANDA_BASE + "    fingers: [panda_finger_joint9]\n")
_bad_start = _edited("ur5_pick_place", "start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]",
                     "start: [0.0, -1.5708, 1.5708]")


def test_unknown_gripper_frame_lists_the_frames(copy_problem: Callable[..., Path], tmp_path: Path) -> None:
    err = assert_input_error(solve(_bad_gripper(copy_problem), cwd=tmp_path), "'panda_hand_tcpp'",
                             "gripper frame")
    frames = err.split("frames: ", 1)[1].split(", ")
    assert {"panda_hand_tcp", "panda_hand", "panda_link8"} <= set(frames)


def test_unknown_tool_parent_lists_the_frames(copy_problem: Callable[..., Path], tmp_path: Path) -> None:
    err = assert_input_error(solve(_bad_tool_parent(copy_problem), cwd=tmp_path), "'tool00'", "tool parent")
    frames = err.split("frames: ", 1)[1].split(", ")
    assert {"tool0", "wrist_3_link", "ee_link"} <= set(frames)


@pytest.mark.parametrize("make", [_bad_gripper, _bad_tool_parent, _bad_finger, _bad_start],
                         ids=["gripper", "tool-parent", "finger-joint", "start-length"])
def test_robot_errors_name_the_scene_file(copy_problem: Callable[..., Path], tmp_path: Path,
                                          make: Callable[..., Path]) -> None:
    folder = make(copy_problem)
    assert_input_error(solve(folder, cwd=tmp_path), str(folder / "scene.yaml"))


def test_box_sunk_into_the_table_is_refused_at_the_start(copy_problem: Callable[..., Path],
                                                         tmp_path: Path) -> None:
    """b1 at z = 0 (its centre on the table's top face): s_0 says on(b1, table), geometry says no."""
    folder = copy_problem("panda_pick_place")
    scene = folder / "scene.yaml"
    replace_once(scene, "pose: [0.5, -0.2, 0.025]", "pose: [0.5, -0.2, 0.0]")
    proc = solve(folder, cwd=tmp_path)
    err = assert_input_error(proc, f"{scene}:10:", "b1", "table")  # the line of b1
    assert "on(b1,table)" in err or "penetrate" in err
    assert "keyframes" not in proc.stdout  # refused before any refinement


def test_skeleton_naming_an_object_the_problem_lacks(tmp_path: Path) -> None:
    sk = tmp_path / "sk.yaml"
    sk.write_text("problem: panda_pick_place\nskeleton:\n  - [pick, panda, b1, table]\n"
                  "  - [place, panda, b9, goal]\n")
    err = assert_input_error(solve(PICK_PLACE, "--skeleton", sk, cwd=tmp_path), f"{sk}:4:", "skeleton.1",
                             "'b9'")
    assert "objects: b1, goal, panda, table" in err
