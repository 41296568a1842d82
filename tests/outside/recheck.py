"""Re-check an lgp result JSON (schema "lgp-result/2") from the outside, without lgp.

Only numpy, Pinocchio and coal: the robots are rebuilt from their URDFs, the trajectory is
swept densely and every claim of the result is checked against plain geometry:

1. collisions: no robot link, obstacle or object penetrates another deeper than
   `contact_tol` anywhere along the path (a hand and the object it holds excepted);
   a held object moves rigidly with its gripper; a `point` grasp's hand (the gripper point lies
   inside the object, the seed's lab) may also overlap the object over the whole segment before
   the grasp keyframe and the whole segment after the release;
2. supports: a resting object stands on the top face of some body under its centre, and
   stays where it is;
3. grip: fingers closed on a held box are exactly as far apart as the box is wide across
   them; a suction tool touches the box surface; a `point` grasp's gripper frame origin lies
   inside the box (within `POSE_TOL` of it); a hold that declares `frame_height` [lo, hi] (a
   side or top grasp: where the gripper frame's origin may lie above the object's centre along
   the object's z axis, from the grasp ranges of the domain) has it there (within `POSE_TOL`);
4. configurations: at every keyframe, each robot the result says is at a named configuration
   (`trajectory.at`) has its joints there within `tolerances.configuration` of it (max-norm).

    python tests/outside/recheck.py result.json      # prints the problems, exit 1 if any

Units: metres and radians; poses `[x, y, z, qx, qy, qz, qw]`; path intervals `[from, to]`
are inclusive path point indices.
"""

from __future__ import annotations

import itertools
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import coal
import numpy as np
import pinocchio as pin

MM = 1e-3
#: how far a frame may be from where the geometry puts it [m]
POSE_TOL = 1 * MM
#: GJK/EPA tolerance [m]; coarser ones make coal's distances noisy at 1e-7
GJK_TOL = 1e-9
#: grasp kinds whose gripper point lies inside the object held (lgp's ENCLOSING_GRASPS)
ENCLOSING_GRASPS = ("point",)
#: EPA tolerances [m] retried when EPA fails (coal then returns -DBL_MAX, rare, near cylinders)
EPA_FALLBACK = (1e-6, 1e-4)
#: how far [rad or m, max-norm] joints may be from a configuration, when the result gives none
CONFIGURATION_TOL = 1e-3


# ---------------------------------------------------------------- geometry of primitives


def pose_of(xyzquat: list[float]) -> pin.SE3:
    """`[x, y, z, qx, qy, qz, qw]` as a pinocchio SE3 (the quaternion normalised)."""
    v = np.array(xyzquat, dtype=float)
    v[3:] /= np.linalg.norm(v[3:])
    return pin.XYZQUATToSE3(v)


def make_shape(kind: str, size: list[float]) -> coal.CollisionGeometry:
    """A coal primitive: box = full extents [x, y, z], sphere [r], cylinder/capsule [r, length] on z."""
    makers = {"box": lambda s: coal.Box(*s), "sphere": lambda s: coal.Sphere(s[0]),
              "cylinder": lambda s: coal.Cylinder(s[0], s[1]), "capsule": lambda s: coal.Capsule(s[0], s[1])}
    return makers[kind](size)


def extent_along(kind: str, size: list[float], u: np.ndarray) -> float:
    """Width [m] of a primitive along the unit direction `u` given in the primitive's frame."""
    u = np.abs(np.asarray(u, dtype=float))
    if kind == "box":
        return float(u @ np.asarray(size))
    r = size[0]
    if kind == "sphere":
        return 2 * r
    if kind == "capsule":
        return float(u[2] * size[1] + 2 * r)
    return float(u[2] * size[1] + 2 * r * math.hypot(u[0], u[1]))  # cylinder


def half_extents(kind: str, size: list[float], rotation: np.ndarray) -> np.ndarray:
    """Half widths [m] along the world x, y, z of a primitive rotated by `rotation` (its AABB)."""
    return np.array([extent_along(kind, size, rotation.T @ e) / 2 for e in np.eye(3)])


def corners(kind: str, size: list[float]) -> np.ndarray:
    """The 8 corners (8, 3) of a primitive's bounding box in its own frame [m]."""
    h = half_extents(kind, size, np.eye(3))
    return np.array(list(itertools.product(*[(-v, v) for v in h])))


def signed_distance(a: coal.CollisionGeometry, ma: pin.SE3, b: coal.CollisionGeometry, mb: pin.SE3) -> float:
    """coal's signed distance [m] (< 0: penetration depth) between two convex shapes at world poses."""
    for epa in (GJK_TOL, *EPA_FALLBACK):
        req = coal.DistanceRequest()
        req.enable_signed_distance = True
        req.gjk_tolerance, req.epa_tolerance = GJK_TOL, epa
        res = coal.DistanceResult()
        d = coal.distance(a, coal.Transform3s(ma.rotation, ma.translation),
                          b, coal.Transform3s(mb.rotation, mb.translation), req, res)
        if abs(d) < 1e100:
            return float(d)
    raise RuntimeError(f"coal failed to compute a distance (last value {d})")


def bounding_sphere(shape: coal.CollisionGeometry) -> tuple[np.ndarray, float]:
    """Centre (in the shape's frame) and radius [m] of a sphere around the shape."""
    shape.computeLocalAABB()
    return np.array(shape.aabb_center), float(shape.aabb_radius)


# ---------------------------------------------------------------- the scene, rebuilt


@dataclass
class Robot:
    """One robot rebuilt from its URDF: base folded in, tool frame added, meshes made convex."""

    name: str
    model: Any  # pin.Model
    data: Any
    geom: Any  # pin.GeometryModel
    gdata: Any
    gripper: int  # frame id
    q_slice: slice
    hand: set[int]  # geometry indices of the hand
    fingers: list[int]  # indices into the full joint vector


@dataclass
class Body:
    """A collision body: a robot geometry ("robot/geometry") or an obstacle/object (its name)."""

    name: str
    shape: coal.CollisionGeometry
    centre: np.ndarray  # bounding sphere, in the body's frame
    radius: float
    robot: str | None = None
    geom: int | None = None
    movable: bool = False


@dataclass
class World:
    """Everything a check needs, built once from the result dict."""

    data: dict[str, Any]
    robots: dict[str, Robot]
    bodies: list[Body]
    q: np.ndarray  # (points, nq)
    frames: dict[str, list[pin.SE3]] = field(default_factory=dict)  # object/obstacle poses per point

    @property
    def objects(self) -> dict[str, Any]:
        return self.data["objects"]

    def movable(self) -> list[str]:
        return [name for name, o in self.objects.items() if o.get("movable")]


def fold_base(model: Any, base: pin.SE3) -> None:
    """Move every joint and frame hanging from the universe by `base`: placements become world poses."""
    for j in range(1, model.njoints):
        if model.parents[j] == 0:
            model.jointPlacements[j] = base * model.jointPlacements[j]
    for i, f in enumerate(model.frames):
        if f.parentJoint == 0 and f.name != "universe":
            f.placement = base * f.placement
            model.frames[i] = f


def add_tool(model: Any, name: str, tool: dict[str, Any]) -> None:
    """The tool frame `name` at `tool["pose"]` in frame `tool["parent"]`."""
    parent_id = model.getFrameId(tool["parent"])
    parent = model.frames[parent_id]
    placement = parent.placement * pose_of(tool["pose"])
    model.addFrame(pin.Frame(name, parent.parentJoint, parent_id, placement, pin.FrameType.OP_FRAME))


def convex_collision_model(model: Any, urdf: str, package_dirs: list[str]) -> Any:
    """The URDF's collision geometries, meshes replaced by their convex hulls (coal's mesh
    distances are unsigned: a penetration would read as a small positive distance)."""
    geom = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION, package_dirs=package_dirs)
    for g in geom.geometryObjects:
        if isinstance(g.geometry, coal.BVHModelBase):
            g.geometry.buildConvexHull(True, "Qt")
            g.geometry = g.geometry.convex
    return geom


def build_robot(name: str, spec: dict[str, Any]) -> Robot:
    """A robot of the result's "robots" section."""
    model = pin.buildModelFromUrdf(spec["urdf"])
    fold_base(model, pose_of(spec["base"]))
    if spec.get("tool"):
        add_tool(model, spec["gripper"], spec["tool"])
    geom = convex_collision_model(model, spec["urdf"], spec["package_dirs"])
    start, stop = spec["q_slice"]
    hand = {i for i, g in enumerate(geom.geometryObjects)
            if model.frames[g.parentFrame].name in spec["hand_links"]}
    fingers = [start + int(model.idx_qs[model.getJointId(j)]) for j in spec["fingers"]]
    return Robot(name, model, model.createData(), geom, pin.GeometryData(geom),
                 model.getFrameId(spec["gripper"]), slice(start, stop), hand, fingers)


def build_world(data: dict[str, Any]) -> World:
    """Robots, collision bodies and object frames of a result dict."""
    robots = {n: build_robot(n, s) for n, s in data["robots"].items()}
    bodies = []
    for r in robots.values():
        for i, g in enumerate(r.geom.geometryObjects):
            centre, radius = bounding_sphere(g.geometry)
            bodies.append(Body(f"{r.name}/{g.name}", g.geometry, centre, radius, robot=r.name, geom=i))
    for name, o in data["objects"].items():
        shape = make_shape(o["shape"], o["size"])
        bodies.append(Body(name, shape, *bounding_sphere(shape), movable=bool(o.get("movable"))))
    frames = {name: [pose_of(f) for f in o["frames"]] for name, o in data["objects"].items()}
    return World(data, robots, bodies, np.array(data["trajectory"]["q"], dtype=float), frames)


def gripper_pose(world: World, robot: Robot, q: np.ndarray) -> pin.SE3:
    """World pose of `robot`'s gripper frame at the full joint vector `q`."""
    pin.framesForwardKinematics(robot.model, robot.data, q[robot.q_slice])
    return pin.SE3(robot.data.oMf[robot.gripper])


# ---------------------------------------------------------------- who holds what, where


def holds(world: World, obj: str) -> list[dict[str, Any]]:
    return world.objects[obj].get("held", [])


def holder_on_step(world: World, obj: str, i: int) -> dict[str, Any] | None:
    """The hold interval covering the step from point i to i+1 (both points inside it), if any."""
    for h in holds(world, obj):
        if h["from"] <= i and i + 1 <= h["to"]:
            return h
    return None


def keyframe_before(world: World, p: int) -> int:
    """The keyframe before path point p (0 if none)."""
    return max((k for k in world.data["trajectory"]["keyframes"] if k < p), default=0)


def keyframe_after(world: World, p: int) -> int:
    """The keyframe after path point p (the last point if none)."""
    return min((k for k in world.data["trajectory"]["keyframes"] if k > p), default=len(world.q) - 1)


def free_hands_on_step(world: World, i: int) -> set[tuple[str, str]]:
    """(object, robot) pairs whose hand may overlap the object on the step from point i to i+1:
    the object held on the step, and for an enclosing (`point`) grasp the object over the
    whole segment before the grasp keyframe and the whole segment after the release."""
    out = set()
    for obj in world.movable():
        for h in holds(world, obj):
            holding = h["from"] <= i and i + 1 <= h["to"]
            enclosing = h.get("grasp") in ENCLOSING_GRASPS
            approaching = keyframe_before(world, h["from"]) <= i < h["from"]
            leaving = h["to"] <= i < keyframe_after(world, h["to"])
            if holding or (enclosing and (approaching or leaving)):
                out.add((obj, h["robot"]))
    return out


def grasp_offset(world: World, obj: str, hold: dict[str, Any]) -> pin.SE3:
    """The object's pose in the gripper frame, taken at the first point of the hold."""
    robot = world.robots[hold["robot"]]
    g = gripper_pose(world, robot, world.q[hold["from"]])
    return g.inverse() * world.frames[obj][hold["from"]]


def point_label(x: float) -> str:
    """A path position as "41.7" (point 41, 70 % of the way to point 42)."""
    return f"{round(x, 2):g}"


def runs(indices: list[int]) -> list[tuple[int, int]]:
    """Consecutive integers grouped: [3, 4, 5, 9] -> [(3, 5), (9, 9)]."""
    out: list[tuple[int, int]] = []
    for i in indices:
        if out and out[-1][1] == i - 1:
            out[-1] = (out[-1][0], i)
        else:
            out.append((i, i))
    return out


def span(lo: int, hi: int, word: str = "points") -> str:
    return "" if lo == hi else f" ({word} {lo}-{hi})"


# ---------------------------------------------------------------- 1. collisions along the path


def body_poses(world: World, q: np.ndarray, i: int,
               offsets: dict[str, tuple[Robot, pin.SE3]]) -> list[pin.SE3]:
    """World pose of every body at joint vector `q` on the step from point i: robot geometries
    by forward kinematics, held objects (`offsets`: holder and grasp offset) with their
    gripper, everything else at its frame of point i."""
    for r in world.robots.values():
        pin.framesForwardKinematics(r.model, r.data, q[r.q_slice])
        pin.updateGeometryPlacements(r.model, r.data, r.geom, r.gdata)
    poses = []
    for b in world.bodies:
        if b.robot is not None:
            poses.append(pin.SE3(world.robots[b.robot].gdata.oMg[b.geom]))
        elif b.name in offsets:
            robot, offset = offsets[b.name]
            poses.append(pin.SE3(robot.data.oMf[robot.gripper]) * offset)
        else:
            poses.append(world.frames[b.name][i])
    return poses


def candidate_pairs(world: World) -> list[tuple[int, int]]:
    """Body index pairs to check: robot geometries against obstacles, objects and other robots'
    geometries; objects against obstacles and each other (no self-collision, no static pairs)."""
    pairs = []
    for a, b in itertools.combinations(range(len(world.bodies)), 2):
        ba, bb = world.bodies[a], world.bodies[b]
        if ba.robot is not None and ba.robot == bb.robot:
            continue
        if ba.robot is None and bb.robot is None and not (ba.movable or bb.movable):
            continue
        pairs.append((a, b))
    return pairs


def excluded(world: World, a: Body, b: Body, free: set[tuple[str, str]]) -> bool:
    """A hand and an object it may overlap on this step (`(obj, robot)` in `free`)."""
    return any(hand.robot is not None and (obj.name, hand.robot) in free
               and hand.geom in world.robots[hand.robot].hand for hand, obj in ((a, b), (b, a)))


Hit = tuple[float, float]  # (penetration depth [m], path position)


def step_penetrations(world: World, i: int, samples: int, contact_tol: float) -> dict[tuple[str, str], Hit]:
    """Per body pair: its deepest penetration beyond `contact_tol` on the step from point i to i+1."""
    held_by = {obj: h for obj in world.movable() if (h := holder_on_step(world, obj, i)) is not None}
    offsets = {obj: (world.robots[h["robot"]], grasp_offset(world, obj, h)) for obj, h in held_by.items()}
    free = free_hands_on_step(world, i)
    bodies = world.bodies
    pairs = [(a, b) for a, b in candidate_pairs(world) if not excluded(world, bodies[a], bodies[b], free)]
    worst: dict[tuple[str, str], Hit] = {}
    for s in np.linspace(0.0, 1.0, samples):
        poses = body_poses(world, (1 - s) * world.q[i] + s * world.q[i + 1], i, offsets)
        for a, b in pairs:
            ba, bb = bodies[a], bodies[b]
            gap = np.linalg.norm(poses[a].act(ba.centre) - poses[b].act(bb.centre)) - ba.radius - bb.radius
            if gap > 0:
                continue  # bounding spheres apart: no penetration possible
            depth = -signed_distance(ba.shape, poses[a], bb.shape, poses[b])
            if depth > contact_tol and depth > worst.get((ba.name, bb.name), (0.0, 0.0))[0]:
                worst[(ba.name, bb.name)] = (depth, i + s)
    return worst


def check_collisions(world: World, samples: int, contact_tol: float) -> list[str]:
    """Penetrations deeper than `contact_tol` anywhere on the path, one line per pair and run of steps."""
    found: dict[tuple[str, str], dict[int, Hit]] = {}
    for i in range(len(world.q) - 1):
        for pair, hit in step_penetrations(world, i, samples, contact_tol).items():
            found.setdefault(pair, {})[i] = hit
    out = []
    for (a, b), steps in found.items():
        for lo, hi in runs(sorted(steps)):
            depth, at = max(steps[i] for i in range(lo, hi + 1))
            out.append(f"{a} penetrates {b} at point {point_label(at)}: {depth / MM:.2f} mm deep"
                       + span(lo, hi, "steps"))
    return out


def check_held_rigid(world: World) -> list[str]:
    """A held object's frame at every point of its hold is where its gripper carries it."""
    out = []
    for obj in world.movable():
        local = corners(world.objects[obj]["shape"], world.objects[obj]["size"])
        for h in holds(world, obj):
            offset, robot = grasp_offset(world, obj, h), world.robots[h["robot"]]
            off = {}
            for p in range(h["from"], h["to"] + 1):
                predicted = gripper_pose(world, robot, world.q[p]) * offset
                actual = world.frames[obj][p]
                off[p] = max(np.linalg.norm(predicted.act(c) - actual.act(c)) for c in local)
            for lo, hi in runs([p for p, d in off.items() if d > POSE_TOL]):
                worst = max(off[p] for p in range(lo, hi + 1))
                out.append(f"{obj} drifts in {h['robot']}'s hand at point {lo}: its frame is "
                           f"{worst / MM:.1f} mm off the rigid grasp" + span(lo, hi))
    return out


# ---------------------------------------------------------------- 2. supports


def top_face_under(world: World, name: str, p: int, xy: np.ndarray) -> float | None:
    """Height [m] of body `name`'s top face at point p if it lies under `xy`, else None (a box's
    top rectangle in its own frame; any other shape's world AABB)."""
    o, m = world.objects[name], world.frames[name][p]
    h = half_extents(o["shape"], o["size"], m.rotation)
    top = float(m.translation[2] + h[2])
    if o["shape"] == "box":
        up = int(np.argmax(np.abs(m.rotation[2, :])))
        local = m.rotation.T @ (np.array([*xy, top]) - m.translation)
        inside = all(abs(local[k]) <= o["size"][k] / 2 + 1e-9 for k in range(3) if k != up)
    else:
        inside = bool(np.all(np.abs(xy - m.translation[:2]) <= h[:2] + 1e-9))
    return top if inside else None


def rest_points(world: World, obj: str) -> list[int]:
    return sorted({p for r in world.objects[obj].get("rests", []) for p in range(r["from"], r["to"] + 1)})


def support_problem(world: World, obj: str, p: int) -> str | None:
    """Why `obj`, resting at point p, does not stand on a body (None: it does)."""
    o, m = world.objects[obj], world.frames[obj][p]
    bottom = float(m.translation[2] - half_extents(o["shape"], o["size"], m.rotation)[2])
    xy = m.translation[:2]
    tops = {n: t for n in world.objects if n != obj and (t := top_face_under(world, n, p, xy)) is not None}
    if any(abs(bottom - t) <= POSE_TOL for t in tops.values()):
        return None
    below = {n: t for n, t in tops.items() if t <= bottom + POSE_TOL}
    nearest = max(below, key=below.get) if below else None  # type: ignore[arg-type]
    detail = f"{nearest}'s top face at z = {below[nearest]:.4f} m" if nearest else "no body below at all"
    return f"nothing under it (bottom at z = {bottom:.4f} m; {detail})"


def check_supports(world: World) -> list[str]:
    """Every resting object stands on some body's top face, and does not move while it rests."""
    out = []
    for obj in world.movable():
        why = {p: w for p in rest_points(world, obj) if (w := support_problem(world, obj, p)) is not None}
        for lo, hi in runs(sorted(why)):
            out.append(f"{obj} floats at point {lo}: {why[lo]}" + span(lo, hi))
        frames = world.frames[obj]
        for r in world.objects[obj].get("rests", []):
            for p in range(r["from"], r["to"]):
                moved = np.linalg.norm(frames[p + 1].translation - frames[p].translation)
                if moved > POSE_TOL:
                    out.append(f"{obj} moves while resting from point {p} to {p + 1}: {moved / MM:.1f} mm")
    return out


# ---------------------------------------------------------------- 3. grip


def grip_width(world: World, obj: str, robot: Robot, p: int) -> float:
    """Width [m] of `obj` at point p across `robot`'s closing axis (its gripper frame's y axis)."""
    o = world.objects[obj]
    y = gripper_pose(world, robot, world.q[p]).rotation[:, 1]
    return extent_along(o["shape"], o["size"], world.frames[obj][p].rotation.T @ y)


def check_fingers(world: World, obj: str, hold: dict[str, Any]) -> list[str]:
    """At every point of the hold the fingers are as far apart as the object is wide across them."""
    robot = world.robots[hold["robot"]]
    gap = {}
    for p in range(hold["from"], hold["to"] + 1):
        opening, width = float(sum(world.q[p][robot.fingers])), grip_width(world, obj, robot, p)
        if abs(opening - width) > POSE_TOL:
            gap[p] = (opening, width)
    return [f"{obj} not gripped by {robot.name} at point {lo}: fingers {gap[lo][0]:.4f} m apart, "
            f"the {obj} is {gap[lo][1]:.4f} m wide across them" + span(lo, hi)
            for lo, hi in runs(sorted(gap))]


def check_suction(world: World, obj: str, hold: dict[str, Any]) -> list[str]:
    """At the grasp keyframe the tool frame's origin lies on the object's surface."""
    robot, p = world.robots[hold["robot"]], hold["from"]
    tip = gripper_pose(world, robot, world.q[p])
    o = world.objects[obj]
    tiny = 1e-6  # a point, as a sphere coal can measure
    shape = make_shape(o["shape"], o["size"])
    d = signed_distance(coal.Sphere(tiny), tip, shape, world.frames[obj][p]) + tiny
    if abs(d) <= POSE_TOL:
        return []
    return [f"{obj} not gripped by {robot.name} at point {p}: the tool is {d / MM:.1f} mm from its surface"]


def check_point(world: World, obj: str, hold: dict[str, Any]) -> list[str]:
    """At every point of the hold the gripper frame's origin lies inside the object (or within
    `POSE_TOL` of its surface)."""
    robot, o = world.robots[hold["robot"]], world.objects[obj]
    tiny = 1e-6  # a point, as a sphere coal can measure
    shape = make_shape(o["shape"], o["size"])
    out = {}
    for p in range(hold["from"], hold["to"] + 1):
        tip = gripper_pose(world, robot, world.q[p])
        d = signed_distance(coal.Sphere(tiny), tip, shape, world.frames[obj][p]) + tiny
        if d > POSE_TOL:
            out[p] = d
    return [f"{obj} not gripped by {robot.name} at point {lo}: the gripper point is "
            f"{out[lo] / MM:.1f} mm outside it" + span(lo, hi) for lo, hi in runs(sorted(out))]


def check_height(world: World, obj: str, hold: dict[str, Any]) -> list[str]:
    """At the first point of the hold the gripper frame's origin lies at a height above the
    object's centre (object z) within the hold's `frame_height` (none given: nothing to check;
    the grasp is rigid, so the first point stands for all)."""
    if hold.get("frame_height") is None:
        return []
    lo, hi = hold["frame_height"]
    robot, p = world.robots[hold["robot"]], hold["from"]
    z = float((world.frames[obj][p].inverse() * gripper_pose(world, robot, world.q[p])).translation[2])
    if lo - POSE_TOL <= z <= hi + POSE_TOL:
        return []
    why = (f"{obj} gripped by {robot.name} at point {p} with its gripper frame {z / MM:+.1f} mm above its "
           f"centre, outside the declared [{lo / MM:+.1f}, {hi / MM:+.1f}] mm")
    return [why]


def check_grips(world: World) -> list[str]:
    """Fingers closed on the width of what they hold; suction tools on the surface; a `point`
    grasp's gripper point inside the object; side and top grasps at a declared height."""
    out = []
    for obj in world.movable():
        for h in holds(world, obj):
            if h.get("grasp") in ENCLOSING_GRASPS:
                check = check_point
            else:
                check = check_fingers if world.robots[h["robot"]].fingers else check_suction
            out += check(world, obj, h) + check_height(world, obj, h)
    return out


# ---------------------------------------------------------------- 4. configurations


def check_configurations(world: World) -> list[str]:
    """At keyframe k, every `[robot, configuration]` of `trajectory.at[k]` holds: the robot's
    block of q is within the configuration tolerance of the named joint values."""
    traj, named = world.data["trajectory"], world.data.get("configurations") or {}
    tol = (world.data.get("tolerances") or {}).get("configuration") or CONFIGURATION_TOL
    out = []
    for k, (p, pins) in enumerate(zip(traj["keyframes"], traj.get("at") or [])):
        for robot_name, conf in pins:
            values = named.get(robot_name, {}).get(conf)
            if values is None:
                out.append(f"keyframe {k}: {robot_name} is said to be at {conf}, which the result "
                           "does not name")
                continue
            q = world.q[p][world.robots[robot_name].q_slice]
            if len(values) != q.size:
                out.append(f"keyframe {k}: {conf} has {len(values)} values, {robot_name} {q.size} joints")
                continue
            off = np.abs(q - np.asarray(values, dtype=float))
            if off.max() > tol:
                worst = int(np.argmax(off))
                out.append(f"keyframe {k} (point {p}): {robot_name} is not at {conf}: joint {worst} is "
                           f"{q[worst]:.6f}, {conf} has {values[worst]:.6f} ({off[worst]:.3g} > {tol:g})")
    return out


# ---------------------------------------------------------------- all of it


def recheck(data: dict[str, Any], contact_tol: float = 5e-4, samples: int = 50) -> list[str]:
    """The problems an outside check finds in a result dict (empty: it passes). `contact_tol` [m]
    is the deepest penetration accepted, `samples` the number of checks per path step."""
    if data.get("trajectory") is None:
        return [f"no trajectory (status {data.get('status')})"]
    world = build_world(data)
    return (check_collisions(world, samples, contact_tol) + check_held_rigid(world)
            + check_supports(world) + check_grips(world) + check_configurations(world))


def main(argv: list[str]) -> int:
    """Re-check result files (.json, or .jsonl with one result a line); exit 1 if any problem."""
    problems = []
    for path in argv:
        text = Path(path).read_text()
        for line in text.splitlines() if path.endswith(".jsonl") else [text]:
            if line.strip():
                problems += [f"{path}: {p}" for p in recheck(json.loads(line))]
    print("\n".join(problems) or "ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
