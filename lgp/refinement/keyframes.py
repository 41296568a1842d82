"""The refinement sets R(s_k) at keyframes: grasp and placement constraints (seed §4), and
the named configurations the state puts robots at.

Each grasp or placement function returns named constraint rows `(name, expr, lb, ub)` on
casadi expressions of the keyframe's gripper pose and object poses (pose = (R 3x3, p 3x1),
world frame, [m]); a configuration (`at(r, c)` ∈ s_k) fixes the robot's joints at keyframe k
through the bounds of the decision variables (`pin_configurations`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import Pose, compose
from lgp.geometry.scene import Body, Scene
from lgp.geometry.world import World
from lgp.modes.declaration import FIXED_GRASPS, GraspRanges
from lgp.modes.modes import Mode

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


@dataclass(frozen=True)
class Hand:
    """What a grasp needs to know of a gripper: how far below the grasped face its frame sits
    (`depth` [m], None = at the object's centre), its widest opening `max_open` [m], whether it
    has `fingers` (a suction tool has none: it holds at its face), and where along the object it
    may hold it (`ranges`, the declaration's; None: at one point, the centre height of a side
    grasp and `depth` of a top grasp); `reach`: how deep below the face its palm allows
    (lgp.geometry.palm)."""

    depth: float | None = None
    max_open: float = float("inf")
    ranges: GraspRanges | None = None
    fingers: bool = True
    reach: float = float("inf")

    def heights(self, kind: str, obj: Body) -> tuple[float, float]:
        """The range [m] of the gripper frame's height above `obj`'s centre (object z) a `kind`
        grasp (side or top) allows."""
        span = (self.ranges or FIXED_GRASPS).frame_heights(kind, obj.half_height(), self.depth, self.fingers,
                                                           self.reach)
        assert span is not None, kind
        return span


def grasp_residuals(kind: str, r_rel: Any, p_rel: Any, obj: Body, hand: Hand) -> Rows:
    """The grasp relation of gripper and object as rows `(name, value, lb, ub)`, in the object
    frame: r_rel = R_bᵀ R_g, p_rel = R_bᵀ (p_g − p_b). Works on casadi and numpy alike.

    point: the gripper point on the object's vertical axis, inside it.
    top:   gripper z down along −z_b, its frame on the axis at a depth below the top face within
           the hand's range (`Hand.heights`), fingers (closing along y_g) across the x or the y
           faces, whichever fit (a round body: at any angle).
    side:  gripper z horizontal along a face normal (a round body: any horizontal
           direction), x_g vertical, frame `depth` inside the face at a height within the
           hand's range; fingers across the horizontal faces.
    The free offset (the height, the depth) is the z entry of `grasp_at`, a range row (lb < ub)
    where the range is not one point; its x and y entries are equalities.
    """
    cat = _cat(p_rel)
    if kind == "point":
        h = obj.half_height()
        return [("grasp_point", p_rel, np.array([0.0, 0.0, -h]), np.array([0.0, 0.0, h]))]
    sx, sy = _extents(obj)
    lo, hi = hand.heights(kind, obj)
    at_lo, at_hi = np.array([0.0, 0.0, lo]), np.array([0.0, 0.0, hi])
    if kind == "top":
        fingers = _fit_rows(cat, r_rel[0, 1], sx, sy, hand.max_open) if _round(obj) else \
            _finger_rows(cat, r_rel[0, 1], r_rel[1, 1], sx, sy, hand.max_open)  # a round body: any angle
        down = cat(r_rel[0, 2], r_rel[1, 2], r_rel[2, 2])
        return [("grasp_down", down, np.array([0, 0, -np.inf]), np.array([0, 0, -0.5])),
                ("grasp_at", p_rel, at_lo, at_hi)] + fingers
    a0, a1 = r_rel[0, 2], r_rel[1, 2]  # approach direction z_g in the object frame
    half = a0 * a0 * sx / 2 + a1 * a1 * sy / 2
    inside = 0.0 if hand.depth is None else half - hand.depth
    # the fingers close across the narrower horizontal extent: approach along the wider one
    face = a0 * a1 if sx == sy else (a0 if sx < sy else a1)
    faces = [] if _round(obj) else [("grasp_face", cat(face), np.zeros(1), np.zeros(1))]  # round: any azimuth
    return [("grasp_level", cat(r_rel[2, 2], r_rel[2, 1]), np.zeros(2), np.zeros(2))] + faces + \
        [("grasp_at", p_rel + inside * r_rel[:, 2], at_lo, at_hi)] + \
        _fit_rows(cat, a0, sx, sy, hand.max_open)


def grip_width(obj: Body) -> float:
    """The finger opening that holds `obj` [m]: its narrower horizontal extent."""
    return min(_extents(obj))


def _fit_rows(cat: Any, any_entry: Any, sx: float, sy: float, max_open: float) -> Rows:
    """A row nothing can change that fails when the object is wider than the hand opens."""
    if min(sx, sy) <= max_open:
        return []
    what = f"fingers_fit (the object is {min(sx, sy) * 1e3:.0f} mm wide, " \
        f"the gripper opens {max_open * 1e3:.0f} mm)"
    return [(what, cat(min(sx, sy) + 0.0 * any_entry), np.zeros(1), np.array([max_open]))]


def _finger_rows(cat: Any, yx: Any, yy: Any, sx: float, sy: float, max_open: float) -> Rows:
    """The closing axis y_g = (yx, yy, ·) (object frame) spans the narrower extent, either if equal."""
    if sx == sy:
        faces = cat(yx * yy)
    else:
        along_x = sx < sy  # closing along x_b: y_g ⟂ y_b
        faces = cat(yy if along_x else yx)
    return [("grasp_faces", faces, np.zeros(1), np.zeros(1))] + _fit_rows(cat, yx, sx, sy, max_open)


def _round(obj: Body) -> bool:
    """A body round about its vertical axis (a cylinder or capsule standing, a sphere): it can
    be grasped at any angle about that axis."""
    return obj.shape in ("cylinder", "capsule", "sphere")


def _extents(obj: Body) -> tuple[float, float]:
    if obj.shape == "box":
        return obj.size[0], obj.size[1]
    return 2 * obj.size[0], 2 * obj.size[0]


def _cat(like: Any) -> Any:
    if isinstance(like, np.ndarray):
        return lambda *v: np.array([float(np.asarray(x).ravel()[0]) for x in v])
    return ca.vertcat


def grasp_rows(name: str, kind: str, gripper: Pose, obj: Body, obj_pose: Pose, hand: Hand) -> Rows:
    """Grasp rows of a keyframe, on world poses of the gripper and the object."""
    r_b, p_b = obj_pose
    r_rel, p_rel = r_b.T @ gripper[0], r_b.T @ (gripper[1] - p_b)
    return [(f"{name}.{n}", v, lo, hi) for n, v, lo, hi in grasp_residuals(kind, r_rel, p_rel, obj, hand)]


def placement_rows(name: str, kind: str, obj: Body, obj_pose: Pose, frame: Pose, surf: Surface) -> Rows:
    """Object resting on a surface given in `frame`: bottom face on it, upright, footprint inside
    the region (`region`) or centre on the axis of the body below (`stack`: the program aims
    at the centre, exactly; the stack tolerance is only the certificate's limit)."""
    r_l, p_l = compose((frame[0].T, -(frame[0].T @ frame[1])), obj_pose)
    rows: Rows = [
        (f"{name}.on_surface", p_l[2] - obj.half_height() - surf.height, np.zeros(1), np.zeros(1)),
        (f"{name}.upright", ca.vertcat(r_l[0, 2], r_l[1, 2], r_l[2, 2]), np.array([0, 0, 0.5]),
         np.array([0, 0, np.inf])),
    ]
    if kind == "stack":  # towers stand centred, not leaning to the edge of the tolerance
        return rows + [(f"{name}.centred", p_l[:2], np.zeros(2), np.zeros(2))]
    corners = [r_l[:2, :2] @ ca.DM(c) + p_l[:2] for c in obj.footprint()]
    lo, hi = np.array(surf.region[:2]), np.array(surf.region[2:])
    rows.append((f"{name}.inside", ca.vertcat(*corners), np.tile(lo, 4), np.tile(hi, 4)))
    return rows


#: how far [rad or m] a configuration may lie outside the bounds a joint already has at its
#: keyframe (the joint limits, a finger the mode holds open or closed) and still be met there
PIN_SLACK = 1e-6


def pin_configurations(world: World, modes: list[Mode], keyframes: list[int], lbx: np.ndarray,
                       ubx: np.ndarray) -> list[str]:
    """R(s_k) of the `at(r, c)` fluents: robot r's joints at keyframe k (path point
    `keyframes[k]`, k ≥ 1; q_0 is the start, which the start check holds to s_0) equal the
    scene's configuration c, set as equal bounds in `lbx`, `ubx` (points × nq, changed in place:
    the program aims at c exactly, the certificate accepts `configuration_tolerance`). Returns
    why a configuration cannot be met where the bounds already fix a joint otherwise (a finger
    closed on an object, another configuration at the same keyframe), one message per clash."""
    clashes = []
    for k in range(1, len(keyframes)):
        i = keyframes[k]
        for robot, conf in modes[k].at:
            c, sl = np.asarray(world.scene.configurations[robot][conf], dtype=float), world.q_slices[robot]
            lo, hi = lbx[i, sl], ubx[i, sl]
            off = np.flatnonzero((c < lo - PIN_SLACK) | (c > hi + PIN_SLACK))
            if off.size:
                j = int(off[0])
                name = world.robots[robot].joint_names()[j]
                clashes.append(f"k{k}.at({robot},{conf}): {name} must be {c[j]:.6g} there, but is held "
                               f"in [{lo[j]:.6g}, {hi[j]:.6g}] at that keyframe")
                continue
            lbx[i, sl] = ubx[i, sl] = np.clip(c, lo, hi)
    return clashes
