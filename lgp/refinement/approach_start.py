"""Warm starts of the approach points (lgp.refinement.approach): each pre-grasp, set-down and
post-release point starts at its keyframe's configuration moved, by a few Gauss-Newton steps
on the gripper's Jacobian, so that the gripper is backed off along its axis z_g (or raised
along the world's z) with its orientation kept, instead of where the straight line between
keyframes passes one step before or after the keyframe.

Measured on panda_tower4_blocked (seed 0): the straight start violated the approach rows by
up to 0.24 (rad, m) at 26 points, and the path's first solve ran into IPOPT's 300-iteration
limit with the dual infeasibility up to 3e9 before it converged.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lgp.geometry.world import World
from lgp.modes.modes import Mode, Switch
from lgp.refinement.approach import MAX_JOINT_STEP, Approach, approaches
from lgp.refinement.layout import Layout

#: the distance [m] the warm start backs off: the middle of the rows' range, at most this
START_DISTANCE = 0.03
#: Gauss-Newton steps and their damping (a few centimetres from the keyframe: 3 steps reach
#: the target pose to well under a millimetre)
STEPS, DAMPING = 3, 1e-4


def approach_start(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                   x: np.ndarray, distance: dict[str, float]) -> np.ndarray:
    """x (a path program's points, nq each) with every approach point (of a robot that has a
    gripper axis to back off along) moved to its approach pose."""
    out = x.reshape(layout.points, world.nq).copy()
    for a in approaches(layout, modes, switches, distance):
        sl = world.q_slices[a.robot]
        if a.distance is None:  # the other hand at a handover holds still
            out[a.point, sl] = out[a.keyframe, sl]
        else:
            out[a.point, sl] = _backed_off(world, a, out[a.keyframe, sl])
    return np.asarray(out.ravel())


def _backed_off(world: World, a: Approach, q_key: np.ndarray) -> np.ndarray:
    """The robot's joints with its gripper at the keyframe pose moved by the approach distance
    (damped least squares on the 6-D pose error; joints kept within limits and the step bound)."""
    robot = world.robots[a.robot]
    model, data, frame = robot.model, robot.model.createData(), robot.gripper_frame
    pin.framesForwardKinematics(model, data, q_key)
    key = data.oMf[frame].copy()
    d = min(START_DISTANCE, a.distance or 0.0)
    shift = np.array([0.0, 0.0, d]) if a.up else -d * key.rotation[:, 2]
    target = pin.SE3(key.rotation, key.translation + shift)
    q = q_key.copy()
    for _ in range(STEPS):
        pin.framesForwardKinematics(model, data, q)
        error = pin.log6(data.oMf[frame].actInv(target)).vector  # in the gripper's frame
        jac = pin.computeFrameJacobian(model, data, q, frame, pin.ReferenceFrame.LOCAL)
        dq = jac.T @ np.linalg.solve(jac @ jac.T + DAMPING * np.eye(6), error)
        q = np.clip(pin.integrate(model, q, dq), robot.lower, robot.upper)
    return np.asarray(np.clip(q, q_key - MAX_JOINT_STEP, q_key + MAX_JOINT_STEP))
