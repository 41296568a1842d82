"""How deep a gripper with fingers can reach into an object before its palm touches it.

A top grasp holds the gripper frame some depth below the object's top face. Below the palm
only the fingers fit beside the object, so the depth can be no more than the distance, along
the gripper's axis z_g, from the gripper frame back to the palm (every hand geometry that is
not on a finger joint): `palm_reach`. Measured with coal, as the signed distance from each palm
geometry to the half-space ahead of the gripper frame (z_g ≥ 0), at the robot's start pose:
3.74 cm on the Panda (its fingers reach 9.5 mm beyond the frame). A 12 cm can grasped from the
top at its centre (6 cm down) had the Panda's palm 2.3 cm inside it, which the certificate
refused on every skeleton ("infeasible: every skeleton there is was tried").
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from lgp.geometry.robot import Robot


def palm_reach(robot: Robot) -> float:
    """The largest depth [m] of the gripper frame below an object's top face that leaves its palm
    outside (0 if the palm lies ahead of the frame; infinite for a gripper without fingers or
    without a palm geometry)."""
    import coal
    import pinocchio as pin

    if not robot.finger_idx:
        return math.inf
    model, geom = robot.model, robot.geometry
    data, gdata = model.createData(), geom.createData()
    pin.framesForwardKinematics(model, data, robot.q_start)
    pin.updateGeometryPlacements(model, data, geom, gdata)
    frame = data.oMf[robot.gripper_frame]
    ahead = coal.Halfspace(np.array([0.0, 0.0, -1.0]), 0.0)  # {z_g ≥ 0} in the gripper frame
    at = coal.Transform3s(frame.rotation, frame.translation)
    finger_joints = {j for j in range(1, model.njoints) if model.idx_qs[j] in robot.finger_idx}
    reach = math.inf
    for i in robot.gripper_geoms:
        g = geom.geometryObjects[i]
        if g.parentJoint in finger_joints:
            continue
        placed = coal.Transform3s(gdata.oMg[i].rotation, gdata.oMg[i].translation)
        d = coal.distance(g.geometry, placed, ahead, at, coal.DistanceRequest(), coal.DistanceResult())
        reach = min(reach, max(float(d), 0.0))
    return reach
