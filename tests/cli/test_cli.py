"""`lgp solve` end to end, as a user runs it: its exit code, stdout and stderr.

Exit codes (DESIGN.md): 0 solved and certified; 1 no solution, with the reason; 2 bad input,
one line `lgp: error: FILE[:LINE]: what`, never a traceback. Variants of the seed lab are
copies in tmp_path (with models/robots beside them) edited one line at a time. Two runs go
through the installed console script in a subprocess (a solve, a bad input); the others call
`lgp.cli.main` in this process (tests/cli_in_process.py), which saves a second of start-up each.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

REPO = Path(__file__).resolve().parents[2]
SEED_LAB = REPO / "models" / "seed_lab"


def lgp_solve(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    """`lgp solve ARGS...` in this process."""
    return lgp_cli("solve", *args, cwd=cwd)


def console_script(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    """`lgp ARGS...` by the console script installed beside this interpreter, in a subprocess."""
    script = Path(sys.executable).with_name("lgp")
    assert script.is_file(), f"no console script {script}: pip install -e ."
    cmd = [str(script), *map(str, args)]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=120, check=False)


def replace_once(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {path}"
    path.write_text(text.replace(old, new))


def set_line(path: Path, lineno: int, new: str) -> None:
    """Replace line `lineno` (1-based) of a text file."""
    lines = path.read_text().splitlines()
    lines[lineno - 1] = new
    path.write_text("\n".join(lines) + "\n")


def assert_input_error(proc: subprocess.CompletedProcess[str], where: str, *words: str) -> str:
    """Exit 2 with one stderr line `lgp: error: ...` that contains `where` (file[:line]) and `words`."""
    err = proc.stderr.strip()
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr
    assert len(err.splitlines()) == 1, err
    assert err.startswith("lgp: error: "), err
    assert where in err, err
    for w in words:
        assert w in err, (w, err)
    return err


# --- solving ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def script_solve(tmp_path_factory: pytest.TempPathFactory) -> tuple[subprocess.CompletedProcess[str], dict]:
    """The console script in a subprocess: the seed lab solved, its result JSON written."""
    out = tmp_path_factory.mktemp("solve") / "out.json"
    proc = console_script("solve", SEED_LAB, "--json", out, cwd=out.parent)
    return proc, json.loads(out.read_text()) if out.exists() else {}


def test_solve_seed_lab_exits_0_and_reports(script_solve: tuple) -> None:
    proc, _ = script_solve
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    assert "pick(r,box,table) ; place(r,box,shelf)" in proc.stdout
    assert "certificate holds" in proc.stdout


def test_solve_json_has_the_design_keys(script_solve: tuple) -> None:
    _, data = script_solve
    assert data["problem"] == "seed_lab"
    assert data["status"] == "solved"
    assert data["skeleton"] == [["pick", "r", "box", "table"], ["place", "r", "box", "shelf"]]
    assert isinstance(data["cost"], float) and data["cost"] > 0
    assert data["certified"] is True
    assert data["times"]["total_s"] > 0
    assert data["joint_names"] == ["x", "y"]
    robot = data["robots"]["r"]
    assert robot["model"].endswith("point_xy.urdf")
    assert robot["base"] == [0.0, 0.0, 0.035, 0.0, 0.0, 0.0, 1.0]
    assert robot["gripper"] == "gripper"
    traj = data["trajectory"]
    n = len(traj["t"])
    assert n == 25 and len(traj["q"]) == n and all(len(q) == 2 for q in traj["q"])
    assert traj["q"][0] == [0.1, 0.1]
    assert set(data["objects"]) == {"box", "disc", "table_top", "shelf_top"}
    assert data["objects"]["box"]["shape"] == "box" and data["objects"]["box"]["size"] == [0.04, 0.04, 0.04]
    assert data["objects"]["disc"]["shape"] == "cylinder" and data["objects"]["disc"]["size"] == [0.2, 0.1]
    for obj in data["objects"].values():
        assert len(obj["frames"]) == n
        assert all(len(f) == 7 for f in obj["frames"])
    assert data["objects"]["disc"]["frames"][0] == [0.5, 0.5, 0.05, 0.0, 0.0, 0.0, 1.0]
    assert data["candidates"][0]["skeleton"] == data["skeleton"]
    assert data["candidates"][0]["status"] == "solved"
    assert data["candidates"][0]["cost"] == pytest.approx(data["cost"])


def test_solve_without_argument_solves_the_bundled_demo(tmp_path: Path) -> None:
    proc = lgp_solve(cwd=tmp_path)  # cwd elsewhere: the demo is found from the package
    assert proc.returncode == 0, proc.stderr
    assert "seed_lab" in proc.stdout and "certificate holds" in proc.stdout


# --- bad input: exit 2, one line naming the file --------------------------------------------


def test_pddl_syntax_error_names_file_and_line(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    domain = lab / "domain.pddl"
    assert domain.read_text().splitlines()[8] == "  (:action pick"
    set_line(domain, 9, "  (:actoin pick")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{domain}:9:", "syntax error", ":actoin")


def test_undefined_object_in_goal(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    replace_once(lab / "problem.pddl", "(on box shelf)", "(on box shelf2)")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'problem.pddl'}:5:", "shelf2", "goal")


def test_undefined_predicate_in_goal(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    replace_once(lab / "problem.pddl", "(on box shelf)", "(onn box shelf)")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'problem.pddl'}:5:", "onn", "predicate")


def test_missing_problem_folder(tmp_path: Path) -> None:
    """The console script in a subprocess: exit 2 and one line on stderr, no traceback."""
    missing = tmp_path / "no_such_lab"
    assert_input_error(console_script("solve", missing, cwd=tmp_path), str(missing))


def test_missing_scene_file(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    (lab / "scene.yaml").unlink()
    assert_input_error(lgp_solve(lab, cwd=tmp_path), str(lab / "scene.yaml"), "not found")


def test_unknown_robot_model_lists_known_robots(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    replace_once(lab / "scene.yaml", "urdf: ../robots/point_xy/point_xy.urdf", "model: pandaa")
    err = assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'scene.yaml'}:5:", "pandaa")
    assert "known: " in err and "panda" in err.split("known: ")[1] and "ur5" in err


def test_bad_urdf_path(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    replace_once(lab / "scene.yaml", "point_xy/point_xy.urdf", "point_xy/nowhere.urdf")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'scene.yaml'}:5:", "nowhere.urdf", "not found")


def test_start_in_collision(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    """Seed Problem 2: a start inside the disc is refused before any refinement."""
    lab = make_lab()
    replace_once(lab / "scene.yaml", "start: [0.1, 0.1]", "start: [0.5, 0.45]")
    # its start
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'scene.yaml'}:7:", "collision", "disc")


def test_scene_yaml_syntax_error_names_line(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    scene = lab / "scene.yaml"
    set_line(scene, 10, "  disc: {shape: cylinder, size: [0.2, 0.1], pose: [0.5, 0.5, 0.05]}}")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{scene}:10:", "YAML syntax error")


def test_box_with_two_sizes(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    replace_once(lab / "scene.yaml", "size: [0.04, 0.04, 0.04]", "size: [0.04, 0.04]")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{lab / 'scene.yaml'}:14:", "objects.box.size",
                       "3 numbers")


def test_refinement_names_an_action_the_domain_lacks(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    lab = make_lab()
    ref = lab / "refinement.yaml"
    lines = ref.read_text().splitlines()
    assert lines[3].startswith("  place:")
    lines.insert(4, '  push: {switch: grasp, object: "?b"}')  # line 5, the last entry of `actions:`
    ref.write_text("\n".join(lines) + "\n")
    assert_input_error(lgp_solve(lab, cwd=tmp_path), f"{ref}:5:", "push", "pick, place")


# --- no solution: exit 1 with the reason ------------------------------------------------------


def _reachable_states() -> set[frozenset[str]]:
    """Every state of the seed lab's domain from its s_0, by hand (pick/place over table, shelf)."""
    surfaces = ("table", "shelf")
    init = frozenset({"handempty", "on table"})
    seen, frontier = {init}, [init]
    while frontier:
        s = frontier.pop()
        for surf in surfaces:
            nxt = []
            if "handempty" in s and f"on {surf}" in s:  # pick(r, box, surf)
                nxt.append((s - {"handempty", f"on {surf}"}) | {"holding"})
            if "holding" in s and f"on {surf}" not in s:  # place(r, box, surf)
                nxt.append((s - {"holding"}) | {f"on {surf}", "handempty"})
            for n in nxt:
                if n not in seen:
                    seen.add(n)
                    frontier.append(n)
    return seen


def test_unreachable_goal_exits_1_and_says_why(make_lab: Callable[..., Path], tmp_path: Path) -> None:
    # holding(r, box) and on(box, shelf) never hold together in this domain:
    assert not any({"holding", "on shelf"} <= s for s in _reachable_states())
    lab = make_lab()
    replace_once(lab / "problem.pddl", "(:goal (on box shelf))",
                 "(:goal (and (holding r box) (on box shelf)))")
    out = tmp_path / "out.json"
    proc = lgp_solve(lab, "--json", out, cwd=tmp_path)
    assert proc.returncode == 1, (proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr
    assert "unreachable" in proc.stdout
    data = json.loads(out.read_text())
    assert data["status"] == "unreachable" and data["certified"] is False and data["skeleton"] is None


def test_spent_budget_says_budget_not_no_skeleton(tmp_path: Path) -> None:
    proc = lgp_solve(SEED_LAB, "--budget", "0", cwd=tmp_path)
    assert proc.returncode == 1
    assert "budget" in proc.stdout
    assert "no skeleton reaches the goal" not in proc.stdout


# --- skeleton files ---------------------------------------------------------------------------


def test_skeleton_file_solves(tmp_path: Path) -> None:
    sk = tmp_path / "sk.yaml"
    sk.write_text("skeleton: [[pick, r, box, table], [place, r, box, shelf]]\n")
    proc = lgp_solve(SEED_LAB, "--skeleton", sk, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "pick(r,box,table) ; place(r,box,shelf)" in proc.stdout and "certificate holds" in proc.stdout


@pytest.mark.parametrize(
    "step, words",
    [("[drop, r, box, shelf]", ("drop", "pick, place")), ("[place, r, box, shelf9]", ("shelf9",))],
    ids=["unknown-action", "unknown-object"],
)
def test_bad_skeleton_file_names_it(tmp_path: Path, step: str, words: tuple[str, ...]) -> None:
    sk = tmp_path / "sk.yaml"
    sk.write_text(f"skeleton: [[pick, r, box, table], {step}]\n")
    assert_input_error(lgp_solve(SEED_LAB, "--skeleton", sk, cwd=tmp_path), f"{sk}:1:", "skeleton.1", *words)


# --- output files -----------------------------------------------------------------------------


def test_unwritable_json_path_is_a_one_line_error(tmp_path: Path) -> None:
    out = tmp_path / "no_such_dir" / "out.json"
    assert_input_error(lgp_solve(SEED_LAB, "--json", out, cwd=tmp_path), str(out))


def test_html_option_writes_the_animation(tmp_path: Path) -> None:
    out = tmp_path / "anim.html"
    proc = lgp_solve(SEED_LAB, "--html", out, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert out.is_file() and out.stat().st_size > 0
