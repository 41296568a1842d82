"""Inverse kinematics of a gripper frame (lgp.geometry.inverse_kinematics) against Pinocchio's
forward kinematics: targets made by FK at random configurations are reached, within the joint
limits; an unreachable target is reported as not reached, with the best iterate."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import lgp
from lgp.geometry.inverse_kinematics import IK_TOLERANCE, gripper_pose, solve_ik


@pytest.mark.parametrize("problem", ["panda_pick_place", "ur5_pick_place"])
def test_fk_targets_are_reached_within_the_limits(problem: str) -> None:
    robot = next(iter(lgp.load(f"models/{problem}").world.robots.values()))
    rng = np.random.default_rng(3)
    reached = 0
    for _ in range(10):
        mid, half = (robot.lower + robot.upper) / 2, (robot.upper - robot.lower) / 2 * 0.7
        target = gripper_pose(robot, rng.uniform(mid - half, mid + half))
        ik = solve_ik(robot, robot.q_start, target)
        assert (ik.q >= robot.lower).all() and (ik.q <= robot.upper).all()
        data = robot.model.createData()  # Pinocchio itself, not gripper_pose, is the reference
        pin.framesForwardKinematics(robot.model, data, ik.q)
        error = np.linalg.norm(pin.log6(data.oMf[robot.gripper_frame].actInv(target)).vector)
        assert error == pytest.approx(ik.error, abs=1e-9)
        reached += ik.reached
    assert reached >= 8  # damped least squares from one start: a few targets may need another


def test_an_unreachable_target_is_not_reached() -> None:
    robot = lgp.load("models/panda_pick_place").world.robots["panda"]
    far = pin.SE3(np.eye(3), np.array([2.0, 0.0, 0.5]))  # 2 m out: the Panda reaches 0.855 m
    ik = solve_ik(robot, robot.q_start, far)
    assert not ik.reached and ik.error > 1.0 > IK_TOLERANCE
    assert ik.error < np.linalg.norm(pin.log6(gripper_pose(robot, robot.q_start).actInv(far)).vector)
