"""`lgp check PROBLEM`: loads, checks the start and the goal's symbolic reachability, prints the
grounded sizes, solves nothing. Exit 0 fine, 1 the goal cannot be reached, 2 bad input.

Variants are copies of models/panda_pick_place (its scene names the bundled domain, so a copy
works alone) edited one line at a time.
"""

from __future__ import annotations

import shutil
from collections import deque
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

import lgp
from lgp.check import check_problem
from lgp.logic.strips import Task, successor

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"


def report(stdout: str) -> dict[str, str]:
    """The report's lines as {key: value} (keys are the words before the value column)."""
    out = {}
    for line in stdout.splitlines():
        key, value = line[:17].strip(), line[17:].strip()
        out[key] = value
    return out


def reachable_states(task: Task) -> int:
    """States reachable from s_0 without expanding goal states, by a plain breadth-first search."""
    seen, queue = {task.init}, deque([task.init])
    while queue:
        s = queue.popleft()
        if task.goal.satisfied(s):
            continue
        for a in task.applicable_actions(s):
            t = successor(s, a)
            if t not in seen:
                seen.add(t)
                queue.append(t)
    return len(seen)


def variant(tmp_path: Path, old: str, new: str, file: str = "problem.pddl") -> Path:
    folder = tmp_path / "pick_place"
    shutil.copytree(MODELS / "panda_pick_place", folder)
    path = folder / file
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} in {path}"
    path.write_text(text.replace(old, new))
    return folder


def test_check_prints_the_grounded_sizes_of_a_bundled_problem(tmp_path: Path) -> None:
    proc = lgp_cli("check", "panda_tower3", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    lines = report(proc.stdout)
    task = lgp.load(MODELS / "panda_tower3").task
    assert lines["problem"] == f"panda_tower3 (bundled: {MODELS / 'panda_tower3'})"
    assert lines["start"].startswith("ok")
    assert lines["objects"] == "6 (3 movable, 1 robot, 2 surface)"
    assert lines["ground actions"] == str(len(task.actions))
    assert lines["fluents in s_0"] == "7"  # handempty, 3 on, 3 clear
    assert lines["reachable states"] == f"{reachable_states(task)} (goal states not expanded)"
    assert lines["shortest plan"] == "6 actions"  # skeletons/panda_tower3.yaml
    assert lines["verdict"].startswith("ok (")


def test_a_capped_exploration_says_so(tmp_path: Path) -> None:
    proc = lgp_cli("check", "panda_tower5", "--max-states", "50", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    lines = report(proc.stdout)
    assert lines["reachable states"] == "≥ 50 (capped; goal states not expanded)"
    assert lines["shortest plan"].startswith("undecided: no goal state within 50 states")


def test_an_unreachable_goal_exits_1(tmp_path: Path) -> None:
    """holding(panda, b1) and on(b1, goal) never hold together in the blocks domain."""
    folder = variant(tmp_path, "(:goal (on b1 goal))", "(:goal (and (on b1 goal) (holding panda b1)))")
    proc = lgp_cli("check", folder, cwd=tmp_path)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    lines = report(proc.stdout)
    assert lines["shortest plan"] == "none: the goal is unreachable from s_0"
    assert lines["verdict"].startswith("no solution possible")


def test_a_floating_goal_support_exits_1(tmp_path: Path) -> None:
    folder = variant(tmp_path, "height: 0.0}", "height: 0.2}", "scene.yaml")
    proc = lgp_cli("check", folder, cwd=tmp_path)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    lines = report(proc.stdout)
    assert lines["shortest plan"] == "2 actions" and "can never hold" in lines["goal supports"]


@pytest.mark.parametrize("old, new, file, message", [
    ("pose: [0.5, -0.2, 0.025]", "pose: [0.5, -0.2, 0.125]", "scene.yaml", "on(b1,table)"),
    ("(on b1 table)", "(on b1 tabel)", "problem.pddl", "tabel"),
])
def test_bad_input_exits_2_naming_the_file(tmp_path: Path, old: str, new: str, file: str,
                                           message: str) -> None:
    """A start that is not s_0 (b1 lifted 10 cm off the table) is bad input, as is an unknown object."""
    folder = variant(tmp_path, old, new, file)
    proc = lgp_cli("check", folder, cwd=tmp_path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith(f"lgp: error: {folder / file}") and message in proc.stderr
    assert len(proc.stderr.splitlines()) == 1


def test_check_problem_refuses_a_cap_below_one() -> None:
    with pytest.raises(lgp.OptionError):
        check_problem(MODELS / "panda_pick_place", max_states=0)
