"""The refinement sets R(s_k) at keyframes: grasp and placement constraints (seed §4).

Each function returns named constraint rows `(name, expr, lb, ub)` on casadi expressions of
the keyframe's gripper pose and object poses (pose = (R 3x3, p 3x1), world frame, [m]).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import Pose, compose
from lgp.geometry.scene import Body, Scene

Rows = list[tuple[str, Any, np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class Surface:
    """A support surface: rectangle `region` (xmin, ymin, xmax, ymax) in its frame, at `height`."""

    region: tuple[float, float, float, float]
    height: float
    body: str | None


def surface(scene: Scene, support: str) -> Surface:
    """The surface an object placed `on(b, support)` rests on: a declared support, or the top
    face of a body (stacking on a box)."""
    for s in scene.supports:
        if s.name == support and s.region is not None:
            return Surface(s.region, s.height, s.body)
        if s.name == support:
            support = str(s.body)
    body = scene.body(support)
    (x0, y0), (x1, y1) = body.footprint()[0], body.footprint()[2]
    return Surface((x0, y0, x1, y1), body.half_height(), support)


def grasp_rows(name: str, kind: str, gripper: Pose, obj: Body, obj_pose: Pose) -> Rows:
    """`point` grasp: the gripper point on the object's vertical axis, inside the object:
    o = R_bᵀ (p_g − p_b), o_x = o_y = 0, |o_z| ≤ half height."""
    r_b, p_b = obj_pose
    o = r_b.T @ (gripper[1] - p_b)
    h = obj.half_height()
    return [(f"{name}.grasp_point", o, np.array([0.0, 0.0, -h]), np.array([0.0, 0.0, h]))]


def placement_rows(name: str, kind: str, obj: Body, obj_pose: Pose, frame: Pose, surf: Surface,
                   stack_tol: float) -> Rows:
    """Object resting on a surface given in `frame`: bottom face on it, upright, footprint inside
    the region (`region`) or centre within `stack_tol` of the frame's origin (`stack`)."""
    r_l, p_l = compose((frame[0].T, -(frame[0].T @ frame[1])), obj_pose)
    rows: Rows = [
        (f"{name}.on_surface", p_l[2] - obj.half_height() - surf.height, np.zeros(1), np.zeros(1)),
        (f"{name}.upright", ca.vertcat(r_l[0, 2], r_l[1, 2]), np.zeros(2), np.zeros(2)),
    ]
    if kind == "stack":
        tol = np.full(2, stack_tol)
        rows.append((f"{name}.centred", p_l[:2], -tol, tol))
    corners = [r_l[:2, :2] @ ca.DM(c) + p_l[:2] for c in obj.footprint()]
    lo, hi = np.array(surf.region[:2]), np.array(surf.region[2:])
    rows.append((f"{name}.inside", ca.vertcat(*corners), np.tile(lo, 4), np.tile(hi, 4)))
    return rows
