"""The grip as physics has it (the certificate's own): whether a robot's gripper holds an object.

- A `point` grasp (the seed's lab): the gripper point lies inside the object.
- A gripper with fingers: the opening (the sum of the finger joints [m]) equals the object's
  width across the closing axis y_g (a box's Σ|u_i|·size_i for u = y_g in the box frame),
  every finger touches the object (distance in [−contact, touch]) and no part of the hand
  penetrates it.
- A tool without fingers (suction): the tool frame's origin lies on the object's surface and
  its axis z_g points into the face it touches.
- A `side` or `top` grasp, either way: the gripper frame's height above the object's centre
  (along its z axis) lies within the declared range of the grasp kind (`GraspRanges`: a side
  grasp's height, a top grasp's depth), within `touch`.
"""

from __future__ import annotations

import numpy as np

from lgp.geometry.distance import PairDistance
from lgp.geometry.robot import Robot
from lgp.geometry.scene import Body
from lgp.geometry.world import World
from lgp.modes.declaration import DEFAULT_GRASPS, ENCLOSING_GRASPS, GraspRanges
from lgp.modes.tolerances import Tolerances
from lgp.verify.poser import Poser

#: how far a suction tool's axis may turn from its face's inward normal [rad]
SUCTION_TILT = np.deg2rad(10.0)


def width_across(body: Body, axis: np.ndarray) -> float:
    """The object's extent [m] along a unit direction given in its own frame."""
    u = np.abs(axis)
    if body.shape == "box":
        return float(u @ np.array(body.size))
    if body.shape == "sphere":
        return 2 * body.size[0]
    r, length = body.size[0], body.size[1] + (2 * body.size[0] if body.shape == "capsule" else 0.0)
    axial = length if body.shape == "cylinder" else length - 2 * r
    return float(2 * r * np.hypot(u[0], u[1]) + axial * u[2])


def _surface_distance(body: Body, p: np.ndarray) -> float:
    """Signed distance [m] of a point (object frame) to a box's surface (negative inside);
    for round shapes from their radius."""
    if body.shape != "box":
        return float(np.linalg.norm(p) - body.size[0])
    q = np.abs(p) - np.array(body.size) / 2
    return float(np.linalg.norm(np.maximum(q, 0.0)) + min(q.max(), 0.0))


def grip_problem(world: World, poser: Poser, robot: str, obj: str, frame: np.ndarray, kind: str,
                 q: np.ndarray, tol: Tolerances, grasps: GraspRanges = DEFAULT_GRASPS) -> str | None:
    """Why robot's gripper (posed by `poser` at q) does not hold obj at `frame` (None: it does)
    with a `kind` grasp within the declared ranges `grasps`."""
    body, grip = world.scene.body(obj), poser.gripper(robot)
    local = np.linalg.inv(frame) @ grip
    r = world.robots[robot]
    if kind in ENCLOSING_GRASPS:
        if _surface_distance(body, local[:3, 3]) > tol.touch:
            return f"{robot}'s gripper point is outside {obj}"
        return None
    off = _height_problem(r, obj, body, kind, local, grasps, tol)
    if off is not None:
        return off
    if not r.finger_idx:
        return _suction(robot, obj, body, local, tol)
    return _fingers(world, poser, robot, obj, frame, local, q, tol)


def _height_problem(r: Robot, obj: str, body: Body, kind: str, local: np.ndarray, grasps: GraspRanges,
                    tol: Tolerances) -> str | None:
    """Why the gripper frame (`local`: its pose in the object's frame) is not at a height the
    declared range of a `kind` grasp allows (None: it is, or the kind has no range)."""
    span = grasps.frame_heights(kind, body.half_height(), r.spec.grasp_depth, bool(r.finger_idx),
                                r.palm_reach)
    if span is None:
        return None
    z, (lo, hi) = float(local[2, 3]), span
    if lo - tol.touch <= z <= hi + tol.touch:
        return None
    return (f"{r.name}'s gripper frame is {z * 1e3:+.1f} mm above {obj}'s centre, outside the {kind} "
            f"grasp's declared range [{lo * 1e3:+.1f}, {hi * 1e3:+.1f}] mm")


def _suction(robot: str, obj: str, body: Body, local: np.ndarray, tol: Tolerances) -> str | None:
    d = _surface_distance(body, local[:3, 3])
    if abs(d) > tol.touch:
        return f"{robot}'s tool is {d * 1e3:+.1f} mm from {obj}'s surface (must touch it)"
    p = local[:3, 3]
    axis = int(np.argmax(np.abs(p) / (np.array(body.size) / 2))) if body.shape == "box" else 2
    inward = np.zeros(3)
    inward[axis] = -np.sign(p[axis])
    if local[:3, 2] @ inward < np.cos(SUCTION_TILT):
        return f"{robot}'s tool axis is not normal to the face of {obj} it touches"
    return None


def _fingers(world: World, poser: Poser, robot: str, obj: str, frame: np.ndarray, local: np.ndarray,
             q: np.ndarray, tol: Tolerances) -> str | None:
    r = world.robots[robot]
    body = world.scene.body(obj)
    start = world.q_slices[robot].start
    opening = float(sum(q[start + i] for i in r.finger_idx))
    width = width_across(body, local[:3, 1])
    if abs(opening - width) > tol.touch:
        return (f"{robot}'s fingers open {opening * 1e3:.1f} mm around {obj}, "
                f"which is {width * 1e3:.1f} mm wide across them")
    fingers = _finger_geoms(r)
    for g in sorted(world.hand(robot)):
        pose = poser.link(robot, g[2])
        d = _distance(poser, world, g, obj, pose, frame)
        name = r.geometry.geometryObjects[g[2]].name
        if d < -tol.contact:
            return f"{robot}/{name} penetrates {obj} by {-d * 1e3:.1f} mm"
        if g[2] in fingers and d > tol.touch:
            return f"{robot}/{name} does not touch {obj} (gap {d * 1e3:.1f} mm)"
    return None


def _finger_geoms(robot: Robot) -> set[int]:
    """Collision geometries carried by the finger joints."""
    model = robot.model
    joints = {j for j in range(1, model.njoints) if model.idx_qs[j] in robot.finger_idx}
    return {i for i, g in enumerate(robot.geometry.geometryObjects) if g.parentJoint in joints}


def _distance(
    poser: Poser, world: World, link: tuple, obj: str, pose: np.ndarray, frame: np.ndarray
) -> float:
    key = (link, ("object", obj))
    if key not in poser.pair_distances:
        poser.pair_distances[key] = PairDistance(world.shapes[link], world.shapes[("object", obj)])
    return poser.pair_distances[key].distance((pose[:3, :3], pose[:3, 3]), (frame[:3, :3], frame[:3, 3]))
