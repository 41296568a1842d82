"""`lgp new NAME` writes a working problem folder: `lgp check NAME` passes, `lgp solve NAME`
solves it, every scene key carries a comment, and the optional keys it shows commented out load
when uncommented. It overwrites nothing.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml
from cli_in_process import lgp_cli

import lgp
from lgp.new_problem import pddl_name
from lgp.problem.scene_file import ROBOT_KEYS, TOP_KEYS


def test_new_writes_a_problem_that_checks_and_solves(tmp_path: Path) -> None:
    proc = lgp_cli("new", "my_task", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "my_task").iterdir()) == ["problem.pddl", "scene.yaml"]
    assert "lgp solve my_task" in proc.stdout
    check = lgp_cli("check", "my_task", cwd=tmp_path)
    assert check.returncode == 0 and "shortest plan    2 actions" in check.stdout, check.stdout + check.stderr
    solve = lgp_cli("solve", "my_task", "--json", "out.json", cwd=tmp_path)
    assert solve.returncode == 0, solve.stdout + solve.stderr
    assert solve.stdout.splitlines()[0].split()[:3] == ["problem", "my_task", "(my_task)"]
    assert lgp.read_result(tmp_path / "out.json")["skeleton"] == [["pick", "panda", "b1", "table"],
                                                                  ["place", "panda", "b1", "goal"]]


def test_every_key_of_the_scene_has_a_comment(tmp_path: Path) -> None:
    folder = tmp_path / "commented"
    lgp_cli("new", folder, cwd=tmp_path)
    lines = (folder / "scene.yaml").read_text().splitlines()
    data = yaml.safe_load("\n".join(lines))
    assert data["domain"] == "blocks" and set(data) <= set(TOP_KEYS)
    for i, line in enumerate(lines):
        if re.match(r"^\s*\w+:", line):  # a key: a comment on its line or just above
            above = lines[i - 1].strip() if i else ""
            assert "#" in line or above.startswith("#"), f"line {i + 1} has no comment: {line!r}"


def test_the_optional_robot_keys_shown_load_when_uncommented(tmp_path: Path) -> None:
    folder = tmp_path / "optional"
    lgp_cli("new", folder, cwd=tmp_path)
    scene = folder / "scene.yaml"
    text = scene.read_text()
    shown = re.findall(r"^    # (\w+): ", text, flags=re.MULTILINE)
    assert shown and set(shown) <= set(ROBOT_KEYS)
    scene.write_text(re.sub(r"^    # (\w+): ", r"    \1: ", text, flags=re.MULTILINE))
    problem = lgp.load(folder)
    spec = problem.scene.robots[0]
    assert spec.start is not None and spec.gripper == "panda_hand_tcp" and spec.grasp_depth == 0.02


def test_new_overwrites_nothing(tmp_path: Path) -> None:
    (tmp_path / "taken").mkdir()
    proc = lgp_cli("new", "taken", cwd=tmp_path)
    assert proc.returncode == 2 and "taken: already exists" in proc.stderr
    assert list((tmp_path / "taken").iterdir()) == []
    proc = lgp_cli("new", "nowhere/task", cwd=tmp_path)
    assert proc.returncode == 2 and "does not exist" in proc.stderr and not (tmp_path / "nowhere").exists()


def test_the_pddl_name_is_a_pddl_name() -> None:
    assert pddl_name("my_task") == "my_task" and pddl_name("2 boxes!") == "p-2-boxes-"
