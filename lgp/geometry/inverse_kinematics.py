"""Inverse kinematics of one robot's gripper frame: damped least squares on Pinocchio's frame
Jacobian (closed-loop IK as in Pinocchio's own example), within the joint limits.

It places a frame, nothing more: collisions and the other rows of a keyframe are the
programs' business. Its answers are starts for them (lgp.refinement.grasp_sides).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from lgp.geometry.robot import Robot

#: a pose within this of the target counts as reached [m and rad]
IK_TOLERANCE = 1e-3
#: damping of the least-squares step (Levenberg–Marquardt) and the longest step [rad or m]
IK_DAMPING, IK_STEP = 1e-4, 0.3


@dataclass(frozen=True)
class IkResult:
    """`q` (the robot's block of q), and how far its gripper frame is from the target: the norm
    of the SE(3) log error, translation [m] and rotation [rad] together."""

    q: np.ndarray
    error: float

    @property
    def reached(self) -> bool:
        return self.error <= IK_TOLERANCE


def gripper_pose(robot: Robot, q: np.ndarray) -> pin.SE3:
    """The world pose of `robot`'s gripper frame at its joint values q."""
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, np.asarray(q, dtype=float))
    return data.oMf[robot.gripper_frame].copy()


def solve_ik(robot: Robot, q0: np.ndarray, target: pin.SE3, iterations: int = 200,
             position_only: bool = False) -> IkResult:
    """The joint values nearest (in the damped sense) to reaching `target` with the gripper
    frame (its position alone if `position_only`: the error is then in metres), from q0, every
    step clipped to the joint limits. Returns the best iterate."""
    model, frame = robot.model, robot.gripper_frame
    data = model.createData()
    q = np.clip(np.asarray(q0, dtype=float), robot.lower, robot.upper)
    best = IkResult(q, np.inf)
    for _ in range(iterations):
        pin.framesForwardKinematics(model, data, q)
        error, jac = _error(model, data, q, frame, target, position_only)
        norm = float(np.linalg.norm(error))
        if norm < best.error:
            best = IkResult(q.copy(), norm)
        if norm <= IK_TOLERANCE:
            break
        step = jac.T @ np.linalg.solve(jac @ jac.T + IK_DAMPING * np.eye(len(error)), error)
        longest = float(np.abs(step).max())
        if longest > IK_STEP:
            step *= IK_STEP / longest
        q = np.clip(pin.integrate(model, q, step), robot.lower, robot.upper)
    return best


def _error(model: pin.Model, data: pin.Data, q: np.ndarray, frame: int, target: pin.SE3,
           position_only: bool) -> tuple[np.ndarray, np.ndarray]:
    """The error of the frame from the target and its Jacobian in q's tangent space: the SE(3)
    log in the frame's own axes (the world translation alone if `position_only`)."""
    if position_only:
        jac = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)[:3]
        return target.translation - data.oMf[frame].translation, jac
    here = data.oMf[frame].actInv(target)  # the target in the frame's own axes
    jac = pin.Jlog6(here.inverse()) @ pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL)
    return pin.log6(here).vector, jac
