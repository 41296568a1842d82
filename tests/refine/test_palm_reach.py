"""A top grasp without a declared depth holds the gripper frame at the object's centre, but no
deeper than PALM_CLEARANCE short of the palm (lgp.geometry.palm): a 12 cm can taken at its
centre had the Panda's palm 2.3 cm inside it, refused by the certificate on every skeleton, and
the search answered "infeasible: every skeleton there is was tried"."""

from __future__ import annotations

import math
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin
import pytest

import lgp
from lgp.modes.declaration import DEFAULT_GRASPS, PALM_CLEARANCE

CAN = """
domain: blocks
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.8, 1.2, 0.04], pose: [0.5, 0.0, -0.02]}
objects:
  can: {shape: cylinder, size: [0.033, 0.12], pose: [0.5, -0.2, 0.06]}
supports:
  table: {body: table}
  goal: {region: [0.4, 0.15, 0.6, 0.3], height: 0.0}
"""
PDDL = """(define (problem can) (:domain blocks)
  (:objects panda - robot can - movable table goal - surface)
  (:init (handempty panda) (on can table) (clear can)) (:goal (on can goal)))"""


def test_the_pandas_palm_lies_3_74_cm_behind_its_gripper_frame(loaded) -> None:  # type: ignore[no-untyped-def]
    robot = loaded("panda_pick_place").world.robots["panda"]
    assert robot.palm_reach == pytest.approx(0.0374, abs=5e-4)
    # the palm's deepest point, from Pinocchio + coal directly: a box ahead of the frame (along
    # z_g) whose face lies 2 mm short of the reach behind it clears the palm by 2 mm, one whose
    # face lies 2 mm beyond overlaps it by 2 mm
    model, geom = robot.model, robot.geometry
    data, gdata = model.createData(), geom.createData()
    pin.framesForwardKinematics(model, data, robot.q_start)
    pin.updateGeometryPlacements(model, data, geom, gdata)
    palm = next(i for i in robot.gripper_geoms if geom.geometryObjects[i].name.startswith("panda_hand"))
    frame = data.oMf[robot.gripper_frame]
    for top, sign in ((robot.palm_reach + 0.002, -1), (robot.palm_reach - 0.002, 1)):
        centre = frame.act(np.array([0.0, 0.0, -top + 0.5]))  # a 1 m box below the face at -top along z_g
        box = coal.Transform3s(frame.rotation, centre)
        placed = coal.Transform3s(gdata.oMg[palm].rotation, gdata.oMg[palm].translation)
        d = coal.distance(geom.geometryObjects[palm].geometry, placed, coal.Box(0.3, 0.3, 1.0), box,
                          coal.DistanceRequest(), coal.DistanceResult())
        assert np.sign(d) == sign and abs(d) == pytest.approx(0.002, abs=2e-4)


def test_a_gripper_without_fingers_reaches_any_depth(loaded) -> None:  # type: ignore[no-untyped-def]
    robot = loaded("ur5_pick_place").world.robots["ur5"]
    assert not robot.finger_idx and math.isinf(robot.palm_reach)


def test_the_default_top_depth_is_the_centre_or_short_of_the_palm() -> None:
    reach = 0.0374
    for half in (0.025, 0.06, 0.11):  # a 5 cm box, a 12 cm can, a 22 cm bottle
        depth = min(half, reach - PALM_CLEARANCE)
        span = DEFAULT_GRASPS.frame_heights("top", half, None, True, reach)
        assert span == pytest.approx((half - depth,) * 2)
    declared = DEFAULT_GRASPS.frame_heights("top", 0.11, 0.08, True, reach)
    assert declared == pytest.approx((0.03, 0.03))  # a declared grasp_depth stands
    assert DEFAULT_GRASPS.frame_heights("top", 0.11, None, True) == pytest.approx((0.0, 0.0))  # no palm


def test_a_can_is_taken_short_of_the_palm_and_certified(tmp_path: Path) -> None:
    (tmp_path / "scene.yaml").write_text(CAN)
    (tmp_path / "problem.pddl").write_text(PDDL)
    problem = lgp.load(tmp_path)
    result = lgp.solve(problem, lgp.SolveOptions(seed=1, budget_s=60))
    assert result.status == "solved" and result.best is not None and result.best.certificate.ok
