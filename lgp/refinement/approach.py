"""Approach and retreat: the way into a grasp and out of a release (program side).

The path point just before a grasp keyframe k is the grasp pose backed off along the
gripper's approach axis z_g (pre-grasp), by between MIN_DISTANCE and the grasp kind's
declared distance d, and the point just after a release keyframe likewise (post-release), so
that the hand comes in and leaves along z_g instead of sweeping sideways through the object.
An object is set straight down before its release (the point before is the release pose
raised along the world's z, `up`), so it does not clip what stands beside its place. (A
straight lift after a grasp was tried too: it made tower-3's path infeasible on one seed of
three, where b3 sits near the workspace's edge.) No joint moves more than MAX_JOINT_STEP on
these steps.
For robot r, at that point i, with (R, p) the gripper pose and Δ = R_kᵀ (p_i − p_k):

    Δ_x = Δ_y = 0 [m],   −Δ_z ∈ [min(MIN_DISTANCE, d), d] [m],
    |½ vee(R_kᵀ R_i − R_iᵀ R_k)| ≤ ANGLE [rad] per axis

(a range, not d itself: under a low ceiling the hand backs off as far as there is room). Rows no
joint can change (a planar robot's z) are dropped.
At a handover the other hand holds still meanwhile (`distance` None: q_i = q_k for that
robot): the giver while the receiver comes in, the receiver while the giver backs off, so
the object never moves between fingers that are opening or closing around it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import pose_from_column
from lgp.modes.modes import Mode, Switch
from lgp.refinement.layout import Layout

#: how far the gripper may turn between the pre-grasp (post-release) point and the keyframe [rad]
ANGLE = 0.02
#: steps per action below which there is no room for an approach point
MIN_STEPS = 3
#: the shortest approach the path may take [m]
MIN_DISTANCE = 0.01
#: the most any joint may move on an approach step [rad or m]: a few centimetres of straight
#: motion stay on one IK branch (measured: a tower-4 retreat that jumped branches in one step,
#: joint 5 by 1.5 rad, swept a finger through the box it had just released)
MAX_JOINT_STEP = 1.0


@dataclass(frozen=True)
class Approach:
    """Robot `robot`'s gripper at path point `point` is its pose at `keyframe` backed off by
    `distance` [m] along its z axis (None: the robot's joints at `point` are those at
    `keyframe`); `name` names the rows."""

    name: str
    robot: str
    point: int
    keyframe: int
    distance: float | None
    up: bool = False  # backed off along the world's z axis instead of the gripper's


def approaches(layout: Layout, modes: list[Mode], switches: list[Switch | None],
               distance: dict[str, float], axis: dict[str, str] | None = None) -> list[Approach]:
    """Pre-grasp points of every taker and post-release points of every leaver of a skeleton;
    `distance[grasp kind]` [m], `axis[grasp kind]` "gripper" (along z_g, the default) or
    "vertical" (along the world's z)."""
    axis = axis or {}
    if layout.steps < MIN_STEPS:
        return []
    out = []
    for k, sw in enumerate(switches, start=1):
        if sw is None:
            continue
        key = layout.keyframe(k)
        d_in = distance.get(sw.grasp, 0.0)
        if sw.taker is not None and d_in > 0:
            out.append(Approach(f"k{k}.{sw.action}.pre_grasp", sw.taker, key - 1, key, d_in,
                                up=axis.get(sw.grasp) == "vertical"))
            if sw.kind == "handover":
                out.append(Approach(f"k{k}.{sw.action}.giver_still", sw.robot, key - 1, key, None))
        d_out = distance.get(modes[k - 1].grasp(sw.object), 0.0)
        if sw.leaver is not None and d_out > 0:
            if sw.kind == "release":  # set it straight down onto its support
                out.append(Approach(f"k{k}.{sw.action}.set_down", sw.leaver, key - 1, key, d_out, up=True))
            if key + 1 < layout.points:
                out.append(Approach(f"k{k}.{sw.action}.post_release", sw.leaver, key + 1, key, d_out,
                                    up=axis.get(modes[k - 1].grasp(sw.object)) == "vertical"))
            if sw.kind == "handover" and sw.to is not None and key + 1 < layout.points:
                out.append(Approach(f"k{k}.{sw.action}.receiver_still", sw.to, key + 1, key, None))
    return out


def approach_rows(
    a: Approach, column_at: Any, joints_at: Any
) -> list[tuple[str, Any, np.ndarray, np.ndarray]]:
    """The rows of one approach; `column_at(robot, point)` is the gripper's pose column there,
    `joints_at(robot, point)` the robot's joint values."""
    if a.distance is None:
        still = joints_at(a.robot, a.point) - joints_at(a.robot, a.keyframe)
        return [(f"{a.name}", still, np.zeros(still.shape[0]), np.zeros(still.shape[0]))]
    r_i, p_i = pose_from_column(column_at(a.robot, a.point))
    r_k, p_k = pose_from_column(column_at(a.robot, a.keyframe))
    turn = r_k.T @ r_i - r_i.T @ r_k
    vee = 0.5 * ca.vertcat(turn[2, 1], turn[0, 2], turn[1, 0])
    delta = (p_i - p_k) if a.up else -(r_k.T @ (p_i - p_k))  # along +z of the world, or −z_g
    dq = joints_at(a.robot, a.point) - joints_at(a.robot, a.keyframe)
    return [(f"{a.name}.axis", delta[:2], np.zeros(2), np.zeros(2)),
            (f"{a.name}.back", delta[2], np.array([min(MIN_DISTANCE, a.distance)]), np.array([a.distance])),
            (f"{a.name}.turn", vee, np.full(3, -ANGLE), np.full(3, ANGLE)),
            (f"{a.name}.joints", dq, np.full(dq.shape[0], -MAX_JOINT_STEP),
             np.full(dq.shape[0], MAX_JOINT_STEP))]
