"""Homotopy first, then optimisation: a collision-free initial path for one segment.

When the straight joint-space interpolation between two consecutive keyframes collides
(`segment_collides`), a sampling-based planner (OMPL's RRT-Connect) finds a path around the
obstacles (`plan_segment`); the path program then smooths it, starting in the right homotopy
class instead of having to push the path through an obstacle.

Validity of a configuration q in the segment's mode (`SegmentValidity`):
- every robot link keeps `margin` from obstacles and objects, except the holder's hand from
  the object it holds, and a robot's hand from an object when (robot, object) is in `skip`
  (the object it is about to grasp or has just released); robots keep `margin` from other
  robots' links;
- a held object moves rigidly with its holder's gripper frame, at the pose relative to it that
  it has at q_a; it keeps `margin` from obstacles and other objects; resting objects stay put;
- SRDF self-collision pairs keep 0;
- a pair already closer than its margin at q_a or q_b (an object leaving or reaching its
  support, a hand at its grasp) keeps only what it has there, max(0, min(d(q_a), d(q_b))),
  less `Tolerances().contact`: the endpoints are valid unless something penetrates.
Pairs of which neither body moves in the segment are checked at the endpoints only.

Checks run in C++: every robot gets a Pinocchio `GeometryModel` of its links, the obstacles,
the resting objects and the objects it holds (attached to its gripper frame's joint), with one
collision pair per rule and the rule's margin as coal's `security_margin`, so one
`pinocchio.computeCollisions` call decides a state (coal's collision test with a security
margin is its signed distance against the margin). Pairs between two robots' bodies are
checked in Python with `PairDistance`, bounding spheres first. `SegmentValidity.slack` gives
exact distances (`PairDistance`) for diagnostics and tests.

Joints: every coordinate of each robot that moves (some coordinate differs between q_a and q_b
by more than `JOINT_EPS`) is planned; other robots stay at q_a's values. Finger coordinates are
never planned: they keep q_a's values along the plan and the last point is q_b itself.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Collection
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from lgp.errors import LgpError
from lgp.geometry.distance import PairDistance
from lgp.geometry.world import BodyRef, World
from lgp.modes.modes import Mode
from lgp.modes.tolerances import Tolerances

if TYPE_CHECKING:  # imported lazily at run time; pinocchio and coal have no stubs (Any to mypy)
    import coal
    import pinocchio as pin

log = logging.getLogger(__name__)

#: coordinates differing by less than this [rad or m] between q_a and q_b are not planned
JOINT_EPS = 1e-9
#: joint-space step [rad or m] between the states OMPL checks along a motion (its L2 metric)
RESOLUTION = 0.01
#: margin [m] added while planning to the pairs that keep their full margin, so that a distance
#: dipping between two checked states (second order in RESOLUTION) stays above the margin
PAD = 1e-3
#: straight-line check of `segment_collides`: no coordinate moves more than this between samples
STRAIGHT_RESOLUTION = 0.01
#: vertex-reduction attempts of OMPL's path simplifier (the path program smooths the rest)
SIMPLIFY_STEPS = 50
_FAILED = 1e100  # |d| beyond this is coal's failure value (-DBL_MAX), not a distance


@dataclass
class _Robot:
    """One robot's Pinocchio data and its collision world: its links (geometry indices as in
    the robot's own model), then the obstacles and objects (`index[ref]`)."""

    name: str
    model: pin.Model
    data: pin.Data
    gmodel: pin.GeometryModel
    gdata: pin.GeometryData  # None until SegmentValidity._classify
    q: slice
    moves: bool
    index: dict[BodyRef, int]
    pairs: list[int]  # indices into SegmentValidity.pairs of the pairs checked in this model


@dataclass(frozen=True)
class _Pair:
    a: BodyRef
    b: BodyRef
    rule: float  # the rule's margin [m]

    @property
    def name(self) -> str:
        return f"{self.a} vs {self.b}"


def _robots_coordinates(world: World, changed: np.ndarray) -> np.ndarray:
    """Every coordinate of each robot one of whose coordinates `changed`: a motion between two
    keyframes at the same height still needs the height to get over what stands between
    (measured: gantry_tight's carry planned in x alone found no path in its second)."""
    out = [np.arange(sl.start, sl.stop) for sl in world.q_slices.values()
           if np.isin(changed, np.arange(sl.start, sl.stop)).any()]
    return np.concatenate(out) if out else np.zeros(0, dtype=int)


def _sphere(geom: coal.CollisionGeometry) -> tuple[np.ndarray, float]:
    """Local centre (3,) and radius [m] of a sphere bounding a coal geometry."""
    geom.computeLocalAABB()
    return np.array(geom.aabb_center, dtype=float).reshape(3), float(geom.aabb_radius)


def _distance(pd: PairDistance, t_a: coal.Transform3s, t_b: coal.Transform3s) -> float:
    """Signed distance [m] of a pair at coal transforms, with its EPA fallback requests."""
    d = math.nan
    for req in pd.chain:
        pd.result.clear()
        d = pd.solver(t_a, t_b, req, pd.result)
        if abs(d) < _FAILED:
            return float(d)
    raise LgpError(f"homotopy: coal failed on a pair at every tolerance (last value {d})")


class SegmentValidity:
    """Validity of configurations q (nq,) in one segment, in mode `mode` from q_a to q_b; every
    pair, model and solver is built once. `frames[b]`: object b's 4x4 world pose at q_a (an
    object missing there: its scene pose). `pad` [m] is added to the margin of every pair not
    relaxed (see the module).

    Attributes: `pairs` (every pair with its rule's margin), `need[k]` the distance pair k
    must keep, `d_a`, `d_b` its distances at q_a and q_b, `relaxed[k]` whether an endpoint is
    closer than the rule's margin, `start_problem` / `goal_problem` why q_a / q_b are invalid
    ('' if valid), `dims` the coordinates planned."""

    def __init__(self, world: World, mode: Mode, frames: dict[str, np.ndarray], q_a: np.ndarray,
                 q_b: np.ndarray, margin: float, skip: Collection[tuple[str, str]] = frozenset(),
                 *, pad: float = 0.0, tol: float = Tolerances().contact) -> None:
        import pinocchio as pin

        self.pin, self.world, self.mode, self.tol, self.pad = pin, world, mode, tol, pad
        self.q_a = np.asarray(q_a, dtype=float).copy()
        self.q_b = np.asarray(q_b, dtype=float).copy()
        self.fingers = np.array(sorted(world.q_slices[n].start + f for n, r in world.robots.items()
                                       for f in r.finger_idx), dtype=int)
        changed = np.flatnonzero(np.abs(self.q_b - self.q_a) > JOINT_EPS)
        self.dims = np.setdiff1d(_robots_coordinates(world, changed), self.fingers)  # the coordinates planned
        self.pairs = self._rules(margin, set(skip))
        self.solvers = [PairDistance(world.shapes[p.a], world.shapes[p.b]) for p in self.pairs]
        self._build_models(frames, changed)
        self._classify()
        self._endpoints()

    # ---- rules --------------------------------------------------------------------------
    def _rules(self, margin: float, skip: set[tuple[str, str]]) -> list[_Pair]:
        """Every pair that must keep apart in the mode, with its rule's margin."""
        world, mode = self.world, self.mode
        pairs: list[_Pair] = []
        names = list(world.robots)
        objects = [b.name for b in world.scene.objects]
        for r in names:
            hand = world.hand(r)
            for link in world.links(r):
                pairs += [_Pair(link, ("obstacle", o.name), margin) for o in world.scene.obstacles]
                for b in objects:
                    if link in hand and (mode.holder(b) == r or (r, b) in skip):
                        continue
                    pairs.append(_Pair(link, ("object", b), margin))
            pairs += [_Pair(a, b, 0.0) for a, b in world.self_pairs(r)]
            for r2 in names[names.index(r) + 1:]:
                pairs += [_Pair(a, b, margin) for a in world.links(r) for b in world.links(r2)]
        for i, b in enumerate(objects):
            if mode.is_held(b):
                pairs += [_Pair(("object", b), ("obstacle", o.name), margin) for o in world.scene.obstacles]
            for c in objects[i + 1:]:
                if mode.is_held(b) or mode.is_held(c):
                    pairs.append(_Pair(("object", b), ("object", c), margin))
        return pairs

    def owner(self, ref: BodyRef) -> str | None:
        """The robot that moves a body (None: it stays put)."""
        if ref[0] == "link":
            return str(ref[1])
        return self.mode.holder(ref[1]) if ref[0] == "object" else None

    # ---- models -------------------------------------------------------------------------
    def _build_models(self, frames: dict[str, np.ndarray], changed: np.ndarray) -> None:
        """Per robot its collision world; the world pose of every body that stays put."""
        pin, world = self.pin, self.world
        self.fixed: dict[BodyRef, np.ndarray] = {("obstacle", o.name): np.asarray(o.pose, dtype=float)
                                                 for o in world.scene.obstacles}
        frames = {b.name: np.asarray(frames.get(b.name, b.pose), dtype=float) for b in world.scene.objects}
        for b in world.scene.objects:
            if not self.mode.is_held(b.name):
                self.fixed[("object", b.name)] = frames[b.name]
        self.robots: dict[str, _Robot] = {}
        for name, robot in world.robots.items():
            sl = world.q_slices[name]
            moves = bool(((changed >= sl.start) & (changed < sl.stop)).any())
            gm = pin.GeometryModel()
            for g in robot.geometry.geometryObjects:
                gm.addGeometryObject(pin.GeometryObject(g))
            links = range(len(robot.geometry.geometryObjects))
            index: dict[BodyRef, int] = {("link", name, i): i for i in links}
            for ref, pose in self.fixed.items():
                index[ref] = gm.addGeometryObject(pin.GeometryObject(
                    f"{ref[0]}/{ref[1]}", 0, 0, pin.SE3(pose[:3, :3], pose[:3, 3]), world.shapes[ref]))
            data = robot.model.createData()
            pin.framesForwardKinematics(robot.model, data, self.q_a[sl])
            gripper = robot.model.frames[robot.gripper_frame]
            for obj, holder in self.mode.held:
                if holder != name:
                    continue
                rel = np.linalg.inv(np.array(data.oMf[robot.gripper_frame].homogeneous)) @ frames[obj]
                joint = int(gripper.parentJoint)
                placement = gripper.placement * pin.SE3(rel[:3, :3], rel[:3, 3])
                shape = world.shapes[("object", obj)]
                index[("object", obj)] = gm.addGeometryObject(pin.GeometryObject(
                    f"object/{obj}", joint, int(robot.gripper_frame), placement, shape))
            self.robots[name] = _Robot(name, robot.model, data, gm, None, sl, moves, index, [])

    def _classify(self) -> None:
        """Each pair is checked in its robot's model (`_Robot.pairs`), between robots in Python
        (`cross`), or only at the endpoints (neither body moves)."""
        pin = self.pin
        self.cross: list[int] = []
        for k, p in enumerate(self.pairs):
            owners = {o for o in (self.owner(p.a), self.owner(p.b)) if o is not None}
            if not any(self.robots[r].moves for r in owners):
                continue
            if len(owners) == 1:
                rob = self.robots[owners.pop()]
                rob.pairs.append(k)
                rob.gmodel.addCollisionPair(pin.CollisionPair(rob.index[p.a], rob.index[p.b]))
            else:
                self.cross.append(k)
        for rob in self.robots.values():
            rob.gdata = rob.gmodel.createData()
        self._moving = [rob for rob in self.robots.values() if rob.moves]

    def update(self, q: np.ndarray) -> None:
        """Kinematics and geometry placements of every robot at q."""
        q = np.asarray(q, dtype=float)
        for rob in self.robots.values():
            self.pin.framesForwardKinematics(rob.model, rob.data, q[rob.q])
            self.pin.updateGeometryPlacements(rob.model, rob.data, rob.gmodel, rob.gdata)

    def pose(self, ref: BodyRef) -> tuple[np.ndarray, np.ndarray]:
        """World pose (R, p) of a body at the configuration last updated."""
        if ref in self.fixed:
            t = self.fixed[ref]
            return t[:3, :3], t[:3, 3]
        owner = self.owner(ref)
        assert owner is not None, f"{ref} neither stays put nor has a robot"
        rob = self.robots[owner]
        m = rob.gdata.oMg[rob.index[ref]]
        return np.array(m.rotation), np.array(m.translation)

    def distances(self, q: np.ndarray) -> np.ndarray:
        """Exact signed distance [m] of every pair at q (PairDistance)."""
        self.update(q)
        poses = {}
        for p in self.pairs:
            for ref in (p.a, p.b):
                if ref not in poses:
                    poses[ref] = self.pose(ref)
        return np.array([s.distance(poses[p.a], poses[p.b]) for p, s in zip(self.pairs, self.solvers)])

    # ---- endpoints ----------------------------------------------------------------------
    def _endpoints(self) -> None:
        """Distances at q_a and q_b, the distance each pair keeps, endpoint problems."""
        self.d_a, self.d_b = self.distances(self.q_a), self.distances(self.q_b)
        rule = np.array([p.rule for p in self.pairs])
        target = rule + self.pad
        closest = np.minimum(self.d_a, self.d_b)
        self.relaxed = closest < rule
        self.need = np.where(closest < target, np.maximum(0.0, closest) - self.tol, target)
        self.start_problem = self._problem(self.d_a, "q_a")
        self.goal_problem = self._problem(self.d_b, "q_b")
        for k in np.flatnonzero(self.relaxed):
            log.debug("homotopy: %s keeps %.4f m, not %.4f m (%.4f m at q_a, %.4f m at q_b)",
                      self.pairs[k].name, self.need[k], rule[k], self.d_a[k], self.d_b[k])
        for rob in self.robots.values():
            for c, pair in enumerate(rob.pairs):
                rob.gdata.collisionRequests[c].security_margin = float(self.need[pair])
        self._prepare_cross()
        self.update(self.q_a)

    def _problem(self, d: np.ndarray, which: str) -> str:
        bad = np.flatnonzero(d < -self.tol)
        if not bad.size:
            return ""
        k = int(bad[np.argmin(d[bad])])
        return f"{which} invalid: {self.pairs[k].name} at {d[k]:.4f} m (penetration tolerance {self.tol:g} m)"

    def _prepare_cross(self) -> None:
        """Bounding spheres of the pairs between robots."""
        spheres: dict[BodyRef, tuple[np.ndarray, float]] = {}
        for k in self.cross:
            for ref in (self.pairs[k].a, self.pairs[k].b):
                spheres.setdefault(ref, _sphere(self.world.shapes[ref]))
        self._spheres = spheres

    # ---- checks -------------------------------------------------------------------------
    def valid(self, q: np.ndarray) -> bool:
        """Every pair that moves keeps its distance at q."""
        pin = self.pin
        for rob in self._moving:
            qr = q[rob.q]
            if rob.pairs:
                if pin.computeCollisions(rob.model, rob.data, rob.gmodel, rob.gdata, qr, True):
                    return False
            elif self.cross:
                pin.framesForwardKinematics(rob.model, rob.data, qr)
                pin.updateGeometryPlacements(rob.model, rob.data, rob.gmodel, rob.gdata)
        return not self.cross or self._cross_valid()

    def _cross_valid(self) -> bool:
        """Pairs between robots at the placements last updated, bounding spheres first."""
        import coal

        poses: dict[BodyRef, tuple[np.ndarray, np.ndarray]] = {}
        for k in self.cross:
            p, need = self.pairs[k], float(self.need[k])
            for ref in (p.a, p.b):
                if ref not in poses:
                    poses[ref] = self.pose(ref)
            (ra, pa), (rb, pb) = poses[p.a], poses[p.b]
            (ca, sa), (cb, sb) = self._spheres[p.a], self._spheres[p.b]
            if float(np.linalg.norm(rb @ cb + pb - ra @ ca - pa)) - sa - sb >= need:
                continue
            t_a = coal.Transform3s(np.ascontiguousarray(ra), pa)
            t_b = coal.Transform3s(np.ascontiguousarray(rb), pb)
            if _distance(self.solvers[k], t_a, t_b) < need:
                return False
        return True

    def slack(self, q: np.ndarray) -> tuple[float, str]:
        """Smallest (distance − the distance kept) [m] over the pairs that move, exact
        (PairDistance), and its pair's name; ≥ 0 iff q is valid (up to coal's tolerances)."""
        moving = sorted(k for rob in self.robots.values() for k in rob.pairs) + self.cross
        if not moving:
            return math.inf, ""
        d = self.distances(q)
        s = d[moving] - self.need[moving]
        k = int(np.argmin(s))
        return float(s[k]), self.pairs[moving[k]].name

    def motion_valid(self, q0: np.ndarray, q1: np.ndarray, resolution: float = STRAIGHT_RESOLUTION) -> bool:
        """Every state of the straight motion q0 → q1, sampled so that no coordinate moves
        more than `resolution` [rad or m] between samples (both ends included), is valid."""
        n = max(1, math.ceil(float(np.abs(np.asarray(q1) - q0).max(initial=0.0)) / resolution))
        return all(self.valid(q0 + (q1 - q0) * (k / n)) for k in range(n + 1))


def segment_collides(world: World, mode: Mode, frames: dict[str, np.ndarray], q_a: np.ndarray,
                     q_b: np.ndarray, steps: int, margin: float,
                     skip: Collection[tuple[str, str]] = frozenset(),
                     resolution: float = STRAIGHT_RESOLUTION) -> bool:
    """Whether the straight interpolation q_a → q_b (every coordinate, fingers included)
    violates the segment's validity: sampled at the `steps` + 1 path points and between them,
    so that no coordinate moves more than `resolution` [rad or m] between samples."""
    check = SegmentValidity(world, mode, frames, q_a, q_b, margin, skip)
    if check.start_problem or check.goal_problem:
        return True
    q_a, q_b = check.q_a, check.q_b
    need = math.ceil(float(np.abs(q_b - q_a).max(initial=0.0)) / resolution)
    n = max(1, steps) * max(1, math.ceil(need / max(1, steps)))
    return not all(check.valid(q_a + (q_b - q_a) * (k / n)) for k in range(n + 1))


def _quiet_ompl() -> None:
    """OMPL logs nothing (its warnings go to stderr otherwise)."""
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_NONE)


def ompl_seed(seed: int) -> int:
    """The OMPL seed of `seed`: OMPL rejects 0, so seeds are shifted into 1 .. 2**32 − 1."""
    return int(seed) % (2**32 - 1) + 1


def plan_segment(world: World, mode: Mode, frames: dict[str, np.ndarray], q_a: np.ndarray,
                 q_b: np.ndarray, steps: int, *, margin: float, seed: int, time_s: float = 1.0,
                 skip: Collection[tuple[str, str]] = frozenset(), resolution: float = RESOLUTION,
                 pad: float = PAD) -> np.ndarray | None:
    """A collision-free path (steps + 1, nq) from q_a to q_b in `mode`, from OMPL's RRT-Connect
    simplified and spread over `steps` steps, or None (no path within `time_s` [s], or q_a or
    q_b invalid: the reason is logged at debug level).

    `frames[b]`: object b's 4x4 world pose at q_a. Motions are checked at `resolution` [rad or
    m] in the planned coordinates, with `pad` [m] added to the margins not relaxed. The same
    `seed` gives the same path: OMPL's global seed is set before planning (so concurrent plans
    in threads of one process are not reproducible; processes are), and RRT-Connect's result
    does not depend on the time left, as long as it finds its path within `time_s`. The time
    spent is about `time_s` at most for the search, plus the simplification (a few ms)."""
    check = SegmentValidity(world, mode, frames, q_a, q_b, margin, skip, pad=pad)
    problem = check.start_problem or check.goal_problem
    if problem:
        log.debug("plan_segment: %s", problem)
        return None
    q_a, q_b = check.q_a, check.q_b
    goal = q_a.copy()
    goal[check.dims] = q_b[check.dims]  # q_b with q_a's fingers
    if not check.valid(goal):
        worst, where = check.slack(goal)
        log.debug("plan_segment: q_b with q_a's finger values invalid: %s by %.4f m", where, -worst)
        return None
    curved = [n for n, rob in check.robots.items() if rob.moves and rob.model.nq != rob.model.nv]
    if curved:  # a continuous joint's (cos, sin) pair is no real vector: OMPL would break it
        log.warning("plan_segment: robot %s has continuous joints (nq != nv), not planned", curved[0])
        return None
    if not check.dims.size:
        path = np.tile(q_a, (steps + 1, 1))
        path[-1] = q_b
        return path
    states = _rrt_connect(check, goal, time_s, seed, resolution, steps + 1)
    if states is None:
        log.debug("plan_segment: no path within %.3g s", time_s)
        return None
    path = np.tile(q_a, (steps + 1, 1))
    path[:, check.dims] = _spread(check, states, steps, resolution)
    path[0], path[-1] = q_a, q_b
    return path


def _bounds(
    world: World, dims: np.ndarray, q_a: np.ndarray, q_b: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits of the planned coordinates, widened to hold both endpoints; infinite
    limits become ±π around the endpoints."""
    lo, hi = world.limits()
    lo, hi = lo[dims].astype(float), hi[dims].astype(float)
    a, b = q_a[dims], q_b[dims]
    lo = np.where(np.isfinite(lo), lo, np.minimum(a, b) - math.pi)
    hi = np.where(np.isfinite(hi), hi, np.maximum(a, b) + math.pi)
    return np.minimum(lo, np.minimum(a, b)), np.maximum(hi, np.maximum(a, b))


def _rrt_connect(check: SegmentValidity, goal: np.ndarray, time_s: float, seed: int,
                 resolution: float, count: int) -> np.ndarray | None:
    """The simplified RRT-Connect path (K, n) in the planned coordinates, spread to `count`
    states if it has no more (K = count then), or None."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    _quiet_ompl()
    dims, q = check.dims, check.q_a.copy()
    n = int(dims.size)
    lo, hi = _bounds(check.world, dims, check.q_a, goal)
    ou.RNG.setSeed(ompl_seed(seed))  # before any sampler exists: they draw their seeds from it
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for i in range(n):
        bounds.setLow(i, float(lo[i]))
        bounds.setHigh(i, float(hi[i]))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)

    def valid(state: ob.State) -> bool:
        q[dims] = [state[i] for i in range(n)]
        return check.valid(q)

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(min(0.5, resolution / space.getMaximumExtent()))
    start, end = space.allocState(), space.allocState()
    for i, c in enumerate(dims):
        start[i], end[i] = float(check.q_a[c]), float(goal[c])
    ss.setStartAndGoalStates(start, end)
    ss.setPlanner(og.RRTConnect(si))
    ss.solve(float(time_s))
    if not ss.haveExactSolutionPath():
        return None
    path = ss.getSolutionPath()
    simplifier = og.PathSimplifier(si)  # a bounded number of steps, no time limit: deterministic and cheap
    simplifier.reduceVertices(path, SIMPLIFY_STEPS)
    simplifier.collapseCloseVertices(path, SIMPLIFY_STEPS)
    if path.getStateCount() <= count:
        path.interpolate(count)
    states: np.ndarray = np.array([[path.getState(k)[i] for i in range(n)]
                                   for k in range(path.getStateCount())])
    return states


def _spread(check: SegmentValidity, states: np.ndarray, steps: int, resolution: float) -> np.ndarray:
    """`steps` + 1 points along the polyline `states` (K, n). OMPL has spread K ≤ steps + 1
    vertices already (`PathGeometric.interpolate`: all vertices kept, more points on longer
    edges). More vertices are resampled at equal arc length, which may cut the polyline's
    corners: checked, and logged if it does."""
    count = steps + 1
    if len(states) == count:
        return states
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(states, axis=0), axis=1))])
    t = np.linspace(0.0, s[-1], count)
    out: np.ndarray = np.array([np.interp(t, s, states[:, i]) for i in range(states.shape[1])]).T
    full = np.tile(check.q_a, (count, 1))
    full[:, check.dims] = out
    bad = [k for k in range(steps) if not check.motion_valid(full[k], full[k + 1], resolution)]
    if bad:
        log.warning("plan_segment: %d vertices resampled to %d points cut corners at steps %s",
                    len(states), count, bad)
    return out


def path_slack(check: SegmentValidity, path: np.ndarray, substeps: int = 20) -> tuple[float, str]:
    """Smallest `check.slack` [m] along a path (K, nq) and where, `substeps` samples per step."""
    path = np.asarray(path, dtype=float)
    worst, where = math.inf, ""
    for k in range(len(path) - 1):
        for j in range(substeps + (k == len(path) - 2)):
            s, w = check.slack(path[k] + (path[k + 1] - path[k]) * (j / substeps))
            if s < worst:
                worst, where = s, w
    return worst, where
