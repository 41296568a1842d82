"""Every arm lgp knows by name (lgp.geometry.known_robots) picks a box from a table and places it
in a goal region: a scene written for it (tests/robots/arm_scenes.py), solved by the search
within 30 s, certified, and re-checked from its result JSON by tests/outside/recheck.py (which
imports nothing from lgp, so it checks the tool frames the JSON declares too).

An arm that cannot is listed in EXPECTED_FAILURES with why; its test checks that it fails for
that reason (a strict entry that solves makes the test fail: remove the entry) and is then an
xfail.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from arm_scenes import Layout, write_problem

import lgp
from lgp.geometry.robot import KNOWN_ROBOTS

BUDGET_S = 30.0

#: the UR arms' tables [m]: UR3 reaches 0.5 m, UR5 0.85 m, UR10 1.3 m
_UR3 = Layout((0.1, -0.4, 0.5, 0.4), 0.0, 0.04, (0.3, -0.15), (0.3, 0.15))
_PANDA = Layout((0.25, -0.5, 0.85, 0.5), 0.0, 0.05, (0.5, -0.2), (0.5, 0.2))
_UR10 = Layout((0.3, -0.7, 1.1, 0.7), 0.0, 0.06, (0.7, -0.3), (0.7, 0.3))

#: where each arm works: a table within reach, a box its gripper takes, a goal region
LAYOUTS: dict[str, Layout] = {
    "panda": _PANDA,
    "ur3": _UR3, "ur3_limited": _UR3, "ur3_gripper": _UR3,
    "ur5": _PANDA, "ur5_limited": _PANDA, "ur5_gripper": _PANDA,
    "ur10": _UR10, "ur10_limited": _UR10,
    "kinova": _PANDA,
    "xarm7": Layout((0.2, -0.5, 0.7, 0.5), 0.0, 0.05, (0.4, -0.2), (0.4, 0.2)),
    "z1": Layout((0.15, -0.35, 0.5, 0.35), 0.0, 0.04, (0.3, -0.12), (0.3, 0.12)),
    # the SO-100 faces -y; a 3 cm box
    "so100": Layout((-0.25, -0.35, 0.25, -0.1), 0.0, 0.03, (-0.1, -0.22), (0.1, -0.22), 0.06),
    "so101": Layout((0.08, -0.25, 0.35, 0.25), 0.0, 0.03, (0.2, -0.05), (0.2, 0.05), 0.05),
    # the left arm over a table 15 cm below its shoulders, in front of it
    "baxter": Layout((0.45, -0.1, 1.0, 0.7), -0.15, 0.05, (0.7, 0.45), (0.7, 0.15)),
    # Talos' wrist cannot point its hand straight down: a side grasp of a 16 cm tall box, the
    # hand level in front of the shoulder to start
    "talos_arm": Layout((0.35, -0.1, 0.75, 0.5), -0.43, 0.05, (0.5, 0.27), (0.5, 0.08), grasp="side",
                        height=0.16, start={"arm_left_2_joint": 1.2625, "arm_left_3_joint": -1.4029,
                                            "arm_left_4_joint": -1.6916, "arm_left_5_joint": -0.4082,
                                            "arm_left_6_joint": 1.3879, "arm_left_7_joint": 0.4223}),
}

_TILTED = ("5 DoF whose pan axis is {tilt} rad off vertical (URDF rpy {rpy}): no configuration "
           "points the tool exactly down, and the top grasp's rows grasp_down are equalities "
           "(violated by ~5e-6; IPOPT: Infeasible_Problem_Detected); with them within 1e-4 both SO "
           "arms solve in < 2 s")


@dataclass(frozen=True)
class Failure:
    """Why an arm cannot pick and place today: `says` is in the solve's reason. `strict`: it
    always fails (a solve means the cause is gone); else IPOPT may find its way round it on some
    runs (the same solve went either way with the state other tests left in the process), and
    a solve must then pass every check."""

    says: str
    why: str
    strict: bool = True


#: arms that cannot pick and place today, for causes outside their description in lgp
EXPECTED_FAILURES: dict[str, Failure] = {
    "so100": Failure("grasp_down", _TILTED.format(tilt="6.3e-6", rpy="1.57079"), strict=False),
    "so101": Failure("grasp_down", _TILTED.format(tilt="2.7e-6", rpy="3.14159, 1.5708"), strict=False),
}  # kinova solves since continuous joints keep cos² + sin² = 1 (lgp.refinement.program._circle_rows)


def test_every_known_arm_has_a_scene():
    """A name added to KNOWN_ROBOTS needs a layout here, or it goes untested."""
    assert sorted(LAYOUTS) == sorted(KNOWN_ROBOTS)
    assert set(EXPECTED_FAILURES) <= set(KNOWN_ROBOTS)


@pytest.mark.parametrize("name", sorted(KNOWN_ROBOTS))
def test_arm_picks_and_places(name: str, tmp_path: Path) -> None:
    from outside.recheck import recheck

    from lgp.io.result_json import result_dict

    layout = LAYOUTS[name]
    problem = lgp.load(write_problem(tmp_path, name, layout))
    robot = problem.world.robots["arm"]
    assert min(layout.edge, layout.height or layout.edge) < robot.max_open, "the box must fit the gripper"
    expected = EXPECTED_FAILURES.get(name)
    # an expected failure tries the one direct skeleton (pick ; place), not the whole tree
    options = lgp.SolveOptions(budget_s=BUDGET_S, max_length=2 if expected else None)
    t0 = time.perf_counter()
    result = lgp.solve(problem, options)
    took = time.perf_counter() - t0
    if expected is not None and (expected.strict or result.status != "solved"):
        assert result.status != "solved", f"{name} now solves: remove it from EXPECTED_FAILURES"
        assert expected.says in result.reason, result.reason
        pytest.xfail(f"{name}: {expected.why}")
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.certificate is not None and best.certificate.ok, best
    assert [a.name for a in best.skeleton.actions] == ["pick", "place"]
    assert took < BUDGET_S
    assert recheck(result_dict(problem, result, options)) == []
    _assert_placed(best.trajectory.frames["b1"][-1], layout)


def _assert_placed(frame: np.ndarray, layout: Layout) -> None:
    """The box ends upright, standing on the table inside the goal square."""
    half = layout.goal_side / 2
    assert np.all(np.abs(frame[:2, 3] - np.array(layout.goal)) <= half), frame[:3, 3]
    assert frame[2, 3] == pytest.approx(layout.top + (layout.height or layout.edge) / 2, abs=1e-3)
    assert frame[2, 2] > 0.99
