"""`lgp verify PROBLEM RESULT.json`: a solved result file re-certifies (exit 0), and results
broken on purpose fail (exit 1) with the last line naming the check that caught them; bad
files are bad input (exit 2).

The pick-place result has keyframes [0, 10, 20]: b1 rests on the table over points 0..10, is
held by the Panda (top grasp) over 10..20 and rests on `goal` at 20; q[7] and q[8] are the
finger joints (0..0.04 m each). Every edit below is made on a deep copy of the solved dict.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from lgp.cli import main
from lgp.io.result_json import result_dict, write_result

MODELS = Path(__file__).resolve().parents[2] / "models"
PICK_PLACE = MODELS / "panda_pick_place"
TOWER3 = MODELS / "panda_tower3"
FINGERS = (7, 8)
#: a configuration of the Panda with its open fingers pointing down 3 cm under the table top,
#: 0.72 m in front of its base (joint1 ≈ 0); swung ±1.6 rad about joint1 it stands beside the
#: table, clear of everything
LOW_REACH = [0.0077, 1.0612, -0.0103, -1.3637, 0.0192, 2.4318, 0.3859, 0.04, 0.04]


def solved_json(loaded, solved, folder: Path) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The result dict of the session's default solve of `folder` (tests/conftest.py): a new
    dict each time, but the session's result is shared: do not edit it."""
    data = result_dict(loaded(folder), solved(folder))
    assert data["status"] == "solved", data.get("reason")
    return data


@pytest.fixture(scope="module")
def pick_place_result(loaded, solved) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    data = solved_json(loaded, solved, PICK_PLACE)
    assert data["trajectory"]["keyframes"] == [0, 10, 20], data["trajectory"]["keyframes"]
    assert data["objects"]["b1"]["held"] == [{"robot": "panda", "from": 10, "to": 20, "grasp": "top",
                                              "frame_height": [0.0, 0.0]}]  # the frame at the centre
    return data


@pytest.fixture(scope="module")
def tower3_result(loaded, solved) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    return solved_json(loaded, solved, TOWER3)


Verify = Callable[..., tuple[int, str, str]]


@pytest.fixture
def verify(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> Verify:
    """`verify(data, problem=PICK_PLACE)`: write `data` and run `lgp verify` on it in-process:
    (exit code, stdout, stderr)."""
    count = iter(range(1000))

    def run(data: dict[str, Any], problem: Path = PICK_PLACE) -> tuple[int, str, str]:
        path = tmp_path / f"result{next(count)}.json"
        write_result(path, data)
        capsys.readouterr()
        rc = main(["verify", str(problem), str(path)])
        out, err = capsys.readouterr()
        return rc, out, err

    return run


def last_line(out: str) -> str:
    return out.strip().splitlines()[-1]


def fail_lines(out: str) -> list[str]:
    return [line for line in out.splitlines() if line.startswith("FAIL ")]


def edited(data: dict[str, Any], edit: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    out = copy.deepcopy(data)
    edit(out)
    return out


def assert_not_certified(rc: int, out: str, *checks: str) -> str:
    """rc 1 and the last line `not certified: <one of checks>: ...`; returns that line."""
    line = last_line(out)
    assert rc == 1, out
    assert any(line.startswith(f"not certified: {c}: ") for c in checks), out
    assert f"FAIL {line.removeprefix('not certified: ')}" == fail_lines(out)[0], out  # the first FAIL line
    return line


# ---------------------------------------------------------------- 1. untouched


def test_an_untouched_result_is_certified(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    rc, out, err = verify(copy.deepcopy(pick_place_result))
    assert rc == 0, out + err
    assert last_line(out) == "certified"
    assert not fail_lines(out)
    for check in ("well-formed", "fluents", "modes", "limits", "collisions"):
        assert f"ok   {check}: " in out, out


def test_an_untouched_tower_is_certified(verify, tower3_result) -> None:  # type: ignore[no-untyped-def]
    rc, out, _ = verify(copy.deepcopy(tower3_result), TOWER3)
    assert rc == 0 and last_line(out) == "certified", out


# ---------------------------------------------------------------- 2, 3. the hand against boxes not held


def test_fingers_closed_through_a_released_box(verify, tower3_result) -> None:  # type: ignore[no-untyped-def]
    """Tower3 releases b1 on `spot` at keyframe 2; one point later the fingers, still around
    the box, snap shut: the step sweeps them through it (a top grasp, so the hand must keep
    out of what it has just left)."""
    k = tower3_result["trajectory"]["keyframes"][2]
    assert any(h["to"] == k for h in tower3_result["objects"]["b1"]["held"])

    def close(d: dict[str, Any]) -> None:
        for f in FINGERS:
            d["trajectory"]["q"][k + 1][f] = 0.0

    rc, out, _ = verify(edited(tower3_result, close), TOWER3)
    line = assert_not_certified(rc, out, "collisions")
    assert "finger–b1 at point " in line, line


def test_the_palm_inside_the_box_it_approaches(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    """Point 9 (just before the grasp keyframe 10) pushed past the grasp, 13 % further along
    the approach 8 → 10, fingers open: the palm sits 1.5 mm inside b1 while every finger stays
    clear of the table (and of the box: they are open around it)."""
    q = np.array(pick_place_result["trajectory"]["q"])

    def lower(d: dict[str, Any]) -> None:
        p = q[10] + (q[10] - q[8]) * 0.13
        p[list(FINGERS)] = 0.04
        d["trajectory"]["q"][9] = p.tolist()

    rc, out, _ = verify(edited(pick_place_result, lower))
    line = assert_not_certified(rc, out, "collisions")
    assert "panda/panda_hand_0–b1 at point 9" in line, line
    assert "robot–obstacle -" not in line, line  # nothing else penetrates


# ---------------------------------------------------------------- 4, 5. the grip


def set_fingers(d: dict[str, Any], value: float, points: range = range(10, 21)) -> None:
    for p in points:
        for f in FINGERS:
            d["trajectory"]["q"][p][f] = value


def test_fingers_closed_through_the_held_box(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    rc, out, _ = verify(edited(pick_place_result, lambda d: set_fingers(d, 0.0)))
    line = assert_not_certified(rc, out, "fluents", "modes")
    assert "fingers" in line, line
    assert any(x.startswith("FAIL collisions: ") and "finger–b1" in x for x in fail_lines(out)), out


def test_fingers_open_around_the_held_box(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    rc, out, _ = verify(edited(pick_place_result, lambda d: set_fingers(d, 0.04)))
    line = assert_not_certified(rc, out, "fluents", "modes")
    assert "fingers open 80.0 mm around b1" in line, line


# ---------------------------------------------------------------- 6, 7. supports


def test_a_box_floating_after_the_place(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    def lift(d: dict[str, Any]) -> None:
        d["objects"]["b1"]["frames"][20][2] += 0.02

    rc, out, _ = verify(edited(pick_place_result, lift))
    line = assert_not_certified(rc, out, "fluents", "modes")
    assert "b1" in line, line


def test_a_box_placed_beside_the_table(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    """b1 put down at x = 1.25 m (the table ends at 0.85 m), at the same height: nothing under it."""
    def move(d: dict[str, Any]) -> None:
        frames = d["objects"]["b1"]["frames"]
        for p in range(20, len(frames)):
            frames[p][0] = 1.25

    rc, out, _ = verify(edited(pick_place_result, move))
    line = assert_not_certified(rc, out, "fluents", "modes")
    assert "b1" in line, line


def problem_copy(tmp_path: Path, goal: str) -> Path:
    """models/panda_pick_place copied to tmp_path (its scene names the bundled domain) with its
    goal support declared as `goal` (YAML flow mapping)."""
    import shutil

    folder = tmp_path / "pick_place"
    shutil.copytree(PICK_PLACE, folder)
    scene = folder / "scene.yaml"
    text = scene.read_text()
    old_goal = "goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}"
    assert "domain: blocks" in text and old_goal in text
    scene.write_text(text.replace(old_goal, f"goal: {goal}"))
    return folder


def test_a_goal_region_beside_the_table_cannot_be_solved(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    folder = problem_copy(tmp_path, "{region: [1.2, 0.15, 1.3, 0.25], height: 0.0}")
    rc = main(["solve", str(folder)])
    out = capsys.readouterr().out
    assert rc == 1, out
    assert "support goal floats" in out, out


# ---------------------------------------------------------------- 8, 9. well-formed


def test_a_first_point_off_the_start(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    def nudge(d: dict[str, Any]) -> None:
        d["trajectory"]["q"][0][0] += 0.01

    rc, out, _ = verify(edited(pick_place_result, nudge))
    line = assert_not_certified(rc, out, "well-formed")
    assert "panda_joint1" in line and "start" in line, line


def test_a_nan_joint(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    def nan(d: dict[str, Any]) -> None:
        d["trajectory"]["q"][5][2] = math.nan

    rc, out, _ = verify(edited(pick_place_result, nan))
    line = assert_not_certified(rc, out, "well-formed")
    assert "panda_joint3 is nan at point 5" in line, line


def test_a_nan_frame(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    def nan(d: dict[str, Any]) -> None:
        d["objects"]["b1"]["frames"][5][1] = math.nan

    rc, out, _ = verify(edited(pick_place_result, nan))
    line = assert_not_certified(rc, out, "well-formed")
    assert "b1's frame is not finite at point 5" in line, line


# ---------------------------------------------------------------- 10. between samples


def test_a_straight_step_through_the_table_between_clear_points(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    """The clean construction (not the simpler "arm swept down" one): the approach 0..9 is
    rewritten so that points 2 and 3 are LOW_REACH swung to joint1 = ±1.6 rad, both beside
    the table, and the straight joint-space step 2 → 3 swings the low hand through the table.
    A control path visits the same points and every other step of it, but goes round
    (2 → up → over → down to 3): it is certified, so the points themselves and every other
    step are clear and only the step 2 → 3 is caught."""
    q = np.array(pick_place_result["trajectory"]["q"])
    start, low = q[0], np.array(LOW_REACH)
    a, b, up_a, up_b = low.copy(), low.copy(), start.copy(), start.copy()
    a[0] += 1.6
    b[0] -= 1.6
    up_a[0], up_b[0] = 1.6, -1.6
    mid = (up_b + q[8]) / 2  # on the straight line up_b → q[8]
    swept = [start, up_a, a, b, up_b, mid, q[8], q[8], q[8], q[9]]
    round_ = [start, up_a, a, up_a, up_b, b, up_b, mid, q[8], q[9]]

    def approach(points: list[np.ndarray]) -> Callable[[dict[str, Any]], None]:
        def edit(d: dict[str, Any]) -> None:
            d["trajectory"]["q"][:10] = [p.tolist() for p in points]
        return edit

    rc, out, _ = verify(edited(pick_place_result, approach(round_)))
    assert rc == 0 and last_line(out) == "certified", out
    rc, out, _ = verify(edited(pick_place_result, approach(swept)))
    line = assert_not_certified(rc, out, "collisions")
    assert "–table at point 2+" in line and "(between samples)" in line, line


# ---------------------------------------------------------------- 11, 12. modes, limits


def test_a_held_box_drifting_from_its_gripper(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    """b1 5 mm off in x over points 12..19 of its hold (10..20): the keyframes are untouched,
    so only the rigid-grasp check of the modes can see it."""
    def drift(d: dict[str, Any]) -> None:
        for p in range(12, 20):
            d["objects"]["b1"]["frames"][p][0] += 0.005

    rc, out, _ = verify(edited(pick_place_result, drift))
    line = assert_not_certified(rc, out, "modes")
    assert "b1 moves relative to panda's gripper at point 12" in line, line


def test_a_held_box_drifting_up_to_the_place(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    """The same drift over 12..20: the place keyframe sees it too (first), modes still fails."""
    def drift(d: dict[str, Any]) -> None:
        for p in range(12, 21):
            d["objects"]["b1"]["frames"][p][0] += 0.005

    rc, out, _ = verify(edited(pick_place_result, drift))
    assert_not_certified(rc, out, "fluents", "modes")
    assert any(x.startswith("FAIL modes: b1 moves relative to panda's gripper") for x in fail_lines(out)), out


def test_a_joint_past_its_limit(verify, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    def bend(d: dict[str, Any]) -> None:
        d["trajectory"]["q"][15][3] = -0.0698 + 0.05  # panda_joint4's upper limit is -0.0698

    rc, out, _ = verify(edited(pick_place_result, bend))
    assert rc == 1, out
    assert last_line(out).startswith("not certified: "), out
    failed = fail_lines(out)
    assert any(x.startswith("FAIL limits: joint panda_joint4 = -0.0198 at point 15") for x in failed), out


# ---------------------------------------------------------------- 13. bad input


def test_a_file_that_is_not_json(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "result.json"
    path.write_text("certainly not json {")
    rc = main(["verify", str(PICK_PLACE), str(path)])
    out, err = capsys.readouterr()
    assert rc == 2, out + err
    assert err.startswith("lgp: error: ") and "not JSON" in err, err
    assert "certified" not in out


def test_a_result_without_trajectory(tmp_path: Path, capsys, pick_place_result) -> None:  # type: ignore[no-untyped-def]
    data = copy.deepcopy(pick_place_result)
    del data["trajectory"]
    path = tmp_path / "result.json"
    write_result(path, data)
    rc = main(["verify", str(PICK_PLACE), str(path)])
    out, err = capsys.readouterr()
    assert rc == 2, out + err
    assert err.startswith("lgp: error: ") and "trajectory" in err, err
