"""Every bundled problem, solved by the search, passes a re-check that imports nothing from lgp
(tests/outside/recheck.py); and that re-check catches results broken on purpose."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from .recheck import recheck

MODELS = Path(__file__).resolve().parents[2] / "models"
slow = pytest.mark.slow

PROBLEMS = [
    "seed_lab",
    "panda_pick_place",
    "ur5_pick_place",
    "panda_wall",
    "panda_tower3",
    pytest.param("panda_handover", marks=slow),
    pytest.param("panda_nonmonotonic", marks=slow),
    pytest.param("panda_ceiling", marks=slow),
    pytest.param("panda_tower5", marks=slow),
]


@pytest.fixture(scope="module")
def result_json(loaded, solved) -> Callable[[str], dict[str, Any]]:  # type: ignore[no-untyped-def]
    """`result_json(name)`: the result dict of models/<name> solved by the search with the
    default options (the session's solve, tests/conftest.py), once per module. Copy to edit."""
    import lgp
    from lgp.io.result_json import result_dict

    cache: dict[str, dict[str, Any]] = {}

    def get(name: str) -> dict[str, Any]:
        if name not in cache:
            cache[name] = result_dict(loaded(name), solved(name), lgp.SolveOptions())
        return cache[name]

    return get


def explain(problems: list[str], limit: int = 25) -> str:
    """The problems as an assertion message: how many, then the first `limit` of them."""
    more = f"\n  ... and {len(problems) - limit} more" if len(problems) > limit else ""
    return f"{len(problems)} problem(s):\n  " + "\n  ".join(problems[:limit]) + more


def test_the_recheck_imports_nothing_from_lgp() -> None:
    """Only the standard library, numpy, Pinocchio and coal: a user can copy the file."""
    import ast
    import sys

    tree = ast.parse((Path(__file__).parent / "recheck.py").read_text())
    imported = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert imported - set(sys.stdlib_module_names) <= {"numpy", "pinocchio", "coal"}, imported


@pytest.mark.parametrize("name", PROBLEMS)
def test_bundled_problem_passes_the_outside_recheck(result_json, name: str) -> None:  # type: ignore[no-untyped-def]
    data = result_json(name)
    assert data["status"] == "solved", data.get("reason")
    problems = recheck(data)
    assert problems == [], explain(problems)


# ---------------------------------------------------------------- broken on purpose


@pytest.fixture
def pick_place(result_json) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """A copy of the solved panda_pick_place result, free to edit (keyframes [0, g, r])."""
    data = copy.deepcopy(result_json("panda_pick_place"))
    assert data["status"] == "solved"
    return data


def new_problems(data: dict[str, Any], edited: dict[str, Any]) -> list[str]:
    """What the re-check finds in `edited` that it does not find in `data`."""
    before = set(recheck(data))
    return [p for p in recheck(edited) if p not in before]


def held_interval(data: dict[str, Any]) -> tuple[int, int]:
    (hold,) = data["objects"]["b1"]["held"]
    return hold["from"], hold["to"]


def test_untouched_pick_place_passes(pick_place) -> None:  # type: ignore[no-untyped-def]
    problems = recheck(pick_place)
    assert problems == [], explain(problems)


def test_a_finger_closed_through_the_held_box_is_found(pick_place) -> None:  # type: ignore[no-untyped-def]
    lo, hi = held_interval(pick_place)
    p = (lo + hi) // 2
    finger = pick_place["joint_names"].index("panda_finger_joint1")
    edited = copy.deepcopy(pick_place)
    edited["trajectory"]["q"][p][finger] -= 0.01  # 1 cm into the 5 cm box
    found = new_problems(pick_place, edited)
    assert any(f"b1 not gripped by panda at point {p}" in x for x in found), explain(found)


def test_a_box_slipping_in_the_hand_is_found(pick_place) -> None:  # type: ignore[no-untyped-def]
    lo, hi = held_interval(pick_place)
    p = (lo + hi) // 2
    edited = copy.deepcopy(pick_place)
    edited["objects"]["b1"]["frames"][p][0] += 0.005
    found = new_problems(pick_place, edited)
    drift = f"b1 drifts in panda's hand at point {p}: its frame is 5.0 mm off the rigid grasp"
    assert any(x.startswith(drift) for x in found), explain(found)


def test_a_box_resting_in_the_air_is_found(pick_place) -> None:  # type: ignore[no-untyped-def]
    p = held_interval(pick_place)[0] // 2  # b1 rests on the table before the grasp
    edited = copy.deepcopy(pick_place)
    edited["objects"]["b1"]["frames"][p][2] += 0.02
    found = new_problems(pick_place, edited)
    assert any(x.startswith(f"b1 floats at point {p}: nothing under it") for x in found), explain(found)
    assert any("b1 moves while resting" in x for x in found), explain(found)


def test_the_arm_driven_through_the_table_is_found(pick_place) -> None:  # type: ignore[no-untyped-def]
    p = held_interval(pick_place)[0] // 2
    shoulder = pick_place["joint_names"].index("panda_joint2")
    edited = copy.deepcopy(pick_place)
    edited["trajectory"]["q"][p][shoulder] += 0.8  # the hand swings down, 5 cm under the table top
    found = new_problems(pick_place, edited)
    hits = [x for x in found if x.startswith("panda/panda_hand") and " penetrates table at point " in x]
    assert hits and all(" mm deep" in x for x in hits), explain(found)


def test_a_suction_tool_off_the_box_is_found(result_json) -> None:  # type: ignore[no-untyped-def]
    data = result_json("ur5_pick_place")
    (hold,) = data["objects"]["b1"]["held"]
    edited = copy.deepcopy(data)
    for p in range(hold["from"], hold["to"] + 1):  # the whole held box 5 mm lower: rigid, but off the tool
        edited["objects"]["b1"]["frames"][p][2] -= 0.005
    found = new_problems(data, edited)
    assert any(f"b1 not gripped by ur5 at point {hold['from']}: the tool is 5.0 mm from its surface" in x
               for x in found), explain(found)


# ---------------------------------------------------------------- point grasps (the seed lab)


@pytest.fixture
def seed_lab(result_json) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """A copy of the solved seed lab result: a `point` grasp, the gripper sphere inside the box."""
    data = copy.deepcopy(result_json("seed_lab"))
    assert data["status"] == "solved"
    (hold,) = data["objects"]["box"]["held"]
    assert hold["grasp"] == "point"
    return data


def test_a_box_held_off_the_gripper_point_is_found(seed_lab) -> None:  # type: ignore[no-untyped-def]
    """The whole held box 3 cm off in x (rigid, but the gripper point 1 cm outside it)."""
    (hold,) = seed_lab["objects"]["box"]["held"]
    edited = copy.deepcopy(seed_lab)
    for p in range(hold["from"], hold["to"] + 1):
        edited["objects"]["box"]["frames"][p][0] += 0.03
    found = new_problems(seed_lab, edited)
    message = f"box not gripped by r at point {hold['from']}: the gripper point is 10.0 mm outside it"
    assert any(x.startswith(message) for x in found), explain(found)


def extended(data: dict[str, Any], offsets: list[float], keyframe: int | None) -> dict[str, Any]:
    """The seed lab result with one path point per x offset appended after the last one (the
    robot at the release point moved by it, everything else where it was), and `keyframe`
    (a point index) added to the keyframes if given."""
    out = copy.deepcopy(data)
    traj = out["trajectory"]
    last = len(traj["q"]) - 1
    for dx in offsets:
        traj["q"].append([traj["q"][last][0] + dx, *traj["q"][last][1:]])
        traj["t"].append(traj["t"][-1] + 1.0)
        for o in out["objects"].values():
            o["frames"].append(o["frames"][last])
    out["objects"]["box"]["rests"][-1]["to"] = len(traj["q"]) - 1
    if keyframe is not None:
        traj["keyframes"].append(keyframe)
    return out


def test_the_point_gripper_is_free_only_next_to_its_grasp_and_release(seed_lab) -> None:  # type: ignore[no-untyped-def]
    """After the release (the last point, 24) the robot leaves the box and comes back into it.
    Without a later keyframe the whole way is the segment after the release: free. With a
    keyframe once it is out (point 27), the way back is another segment: caught."""
    last = len(seed_lab["trajectory"]["q"]) - 1
    away_and_back = [0.02, 0.04, 0.06, 0.04, 0.02, 0.0]  # the sphere (r 1 cm) is out of the box from 0.03
    free = extended(seed_lab, away_and_back, None)
    assert new_problems(seed_lab, free) == [], explain(new_problems(seed_lab, free))
    strict = extended(seed_lab, away_and_back, last + 3)
    found = new_problems(seed_lab, strict)
    hits = [x for x in found if x.startswith("r/gripper_0 penetrates box at point ")]
    assert hits and all(x.endswith(f"(steps {last + 4}-{last + 5})") for x in hits), explain(found)
