"""The result JSON describes itself (schema lgp-result/2): robot files, tool frame, fingers,
hand links, q blocks, hold and rest intervals, supports, tolerances, seed and options."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.fixture(scope="module")
def results(loaded, solved) -> dict[str, tuple[Any, Any, dict[str, Any]]]:  # type: ignore[no-untyped-def]
    """name -> (problem, result, result dict with options) of the two pick-and-place problems
    solved at seed 3 (the session's solves, tests/conftest.py: read-only)."""
    import lgp
    from lgp.io.result_json import result_dict

    out = {}
    for name in ("panda_pick_place", "ur5_pick_place"):
        problem = loaded(name)
        options = lgp.SolveOptions(seed=3)
        result = solved(name, seed=3)
        assert result.status == "solved", result.reason
        out[name] = (problem, result, result_dict(problem, result, options))
    return out


def test_schema_and_strict_json(results) -> None:  # type: ignore[no-untyped-def]
    for _, _, data in results.values():
        assert data["schema"] == "lgp-result/2"
        assert json.loads(json.dumps(data, allow_nan=False)) == json.loads(json.dumps(data))


def test_panda_robot_entry(results) -> None:  # type: ignore[no-untyped-def]
    from lgp.geometry.robot import robots_share_dir

    _, _, data = results["panda_pick_place"]
    robot = data["robots"]["panda"]
    assert {"model", "base", "gripper", "joints"} <= set(robot)
    assert Path(robot["urdf"]).is_absolute() and Path(robot["urdf"]).is_file()
    assert robot["urdf"].endswith("panda_description/urdf/panda.urdf")
    assert robot["srdf"].endswith("panda_description/srdf/panda.srdf") and Path(robot["srdf"]).is_file()
    assert robot["package_dirs"] == [str(robots_share_dir()), str(Path(robot["urdf"]).parent)]
    assert robot["tool"] is None
    assert robot["fingers"] == ["panda_finger_joint1", "panda_finger_joint2"]
    assert robot["hand_links"] == ["panda_hand", "panda_leftfinger", "panda_rightfinger"]
    assert robot["q_slice"] == [0, 9] == [0, len(data["joint_names"])]


def test_ur5_tool_frame_and_suction(results) -> None:  # type: ignore[no-untyped-def]
    _, _, data = results["ur5_pick_place"]
    robot = data["robots"]["ur5"]
    assert robot["gripper"] == "suction"
    assert robot["tool"] == {"parent": "tool0", "pose": [0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 1.0]}
    assert robot["fingers"] == []
    assert robot["urdf"].endswith("ur_description/urdf/ur5_robot.urdf")
    assert robot["srdf"].endswith("ur_description/srdf/ur5.srdf")
    assert "wrist_3_link" in robot["hand_links"] and len(set(robot["hand_links"])) == len(robot["hand_links"])
    assert robot["q_slice"] == [0, 6]


@pytest.mark.parametrize("name", ["panda_pick_place", "ur5_pick_place"])
def test_held_from_grasp_to_release_and_rests_around(results, name: str) -> None:  # type: ignore[no-untyped-def]
    _, result, data = results[name]
    robot = next(iter(data["robots"]))
    kf = data["trajectory"]["keyframes"]
    last = len(data["trajectory"]["t"]) - 1
    assert kf == list(result.best.trajectory.keyframes) and len(kf) == 3
    b1 = data["objects"]["b1"]
    top = {"panda_pick_place": 0.0, "ur5_pick_place": 0.025}[name]  # frame at the centre; on the top face
    assert b1["held"] == [{"robot": robot, "from": kf[1], "to": kf[2], "grasp": "top",
                           "frame_height": [top, top]}]
    assert b1["rests"] == [{"support": "table", "from": 0, "to": kf[1]},
                           {"support": "goal", "from": kf[2], "to": last}]
    assert "held" not in data["objects"]["table"] and not data["objects"]["table"]["movable"]


def test_supports_tolerances_seed_options(results) -> None:  # type: ignore[no-untyped-def]
    problem, _, data = results["panda_pick_place"]
    assert data["supports"] == {"table": {"body": "table", "region": None, "height": 0.0},
                                "goal": {"body": None, "region": [0.45, 0.15, 0.55, 0.25], "height": 0.0}}
    tol = data["tolerances"]
    assert tol["contact"] == pytest.approx(5e-4)
    if not hasattr(problem, "tolerances"):
        assert tol == {"contact": 0.0005, "margin": 0.01}
    assert data["seed"] == 3
    opts = data["options"]
    assert opts["seed"] == 3 and opts["budget_s"] == 60.0 and opts["max_length"] is None
    assert isinstance(opts["nlp"], dict) and "max_iter" in opts["nlp"]


def test_options_are_optional_and_non_finite_floats_become_null(results) -> None:  # type: ignore[no-untyped-def]
    import lgp
    from lgp.io.result_json import result_dict

    problem, result, _ = results["panda_pick_place"]
    plain = result_dict(problem, result)
    assert "seed" not in plain and "options" not in plain and plain["schema"] == "lgp-result/2"
    data = result_dict(problem, result, lgp.SolveOptions(budget_s=float("inf"), seed=7))
    assert data["seed"] == 7 and data["options"]["budget_s"] is None
    json.dumps(data, allow_nan=False)


def test_a_handover_splits_the_hold_between_the_hands() -> None:
    """Modes a-holds, b-holds (a handover keyframe between): two holds meeting at that keyframe;
    consecutive modes of the same holder merge into one."""
    from lgp.io.result_json import _held_and_rests
    from lgp.modes.modes import Mode

    rest = Mode((), (("b1", "table_a"),))
    by_a = Mode((("b1", "a"),), (), (("b1", "top"),))
    by_b = Mode((("b1", "b"),), (), (("b1", "side"),))
    placed = Mode((), (("b1", "goal"),))
    traj = SimpleNamespace(t=list(range(51)), keyframes=[0, 10, 20, 30, 40],
                           modes=[rest, by_a, by_a, by_b, placed])
    out = _held_and_rests(SimpleNamespace(trajectory=traj), "b1")  # type: ignore[arg-type]
    assert out["held"] == [{"robot": "a", "from": 10, "to": 30, "grasp": "top"},
                           {"robot": "b", "from": 30, "to": 40, "grasp": "side"}]
    assert out["rests"] == [{"support": "table_a", "from": 0, "to": 10},
                            {"support": "goal", "from": 40, "to": 50}]
