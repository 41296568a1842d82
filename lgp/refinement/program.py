"""The trajectory program of one skeleton (seed §4, Problem 3), built but not solved.

Decide q_1 .. q_N (q_0 = start is fixed) minimising Σ_i ‖q_{i+1} − q_i‖² [rad² or m²]
so that
  - at keyframe k: q_k ∈ R(s_k): the grasp or placement of action a_{k−1} (`keyframes`);
  - while an object is held its pose is the gripper pose times a fixed relative pose, taken
    at the grasp keyframe, so it moves rigidly with the hand; once released it stays put;
  - at every check point (path points and points between them) every pair of `pairs` keeps
    d ≥ margin, with signed distances from coal;
  - joint limits hold.
The only unknowns are joint values: object poses are expressions of the keyframes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import pose_column
from lgp.geometry.world import World
from lgp.refinement.keyframes import grip_width
from lgp.refinement.layout import CheckPoint, Layout
from lgp.refinement.modes import Mode, Switch, gripped, hand_exclusions
from lgp.refinement.pairs import Pair, mode_pairs
from lgp.refinement.program_parts import ObjectTrack, gripper_function, robot_fk_functions


@dataclass
class Block:
    """Rows `start .. start+size` of g are the constraint block `name`."""

    name: str
    start: int
    size: int


@dataclass
class Program:
    """An inspectable NLP: min f(x) s.t. lbg ≤ g(x) ≤ ubg, lbx ≤ x ≤ ubx; x = vec(Q), Q = nq × (N+1)."""

    layout: Layout
    nq: int
    x: Any
    f: Any
    g: Any
    lbg: np.ndarray
    ubg: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    x0: np.ndarray
    blocks: list[Block]
    modes: list[Mode]
    switches: list[Switch | None]
    frames: Any  # casadi Function x -> one 12 × (N+1) matrix of pose columns per object
    objects: list[str]
    infeasible: list[str] = field(default_factory=list)
    keep: list[Any] = field(default_factory=list)  # callbacks the expressions use
    curved: Any = None  # the rows g[:len(curved)] on their own (all but the distance rows)
    poses: tuple[Any, Any] | None = None  # (Pa, Pb) 12 × M: the distance rows are dist(Pa, Pb) − margins
    candidates: Candidates | None = None
    active: np.ndarray | None = None  # which candidates are rows of the program
    margins: np.ndarray | None = None  # of the distance rows

    def q_of(self, x: np.ndarray) -> np.ndarray:
        """Joint array (N+1, nq) of a decision vector."""
        return np.asarray(x, dtype=float).reshape(self.layout.points, self.nq)

    def block(self, name: str) -> Block:
        return next(b for b in self.blocks if b.name == name)


#: distances beyond the largest margin plus this [m] are reported as that, without narrow phase
DISTANCE_CAP = 0.2
#: bodies allowed to touch (margin 0) keep this much between keyframes [m], so that the motion
#: between check points cannot cut into them; at keyframes they may touch
CONTACT_CLEARANCE = 0.002
#: distance rows enter the program when within this of their margin at the warm start [m];
#: after solving, rows left out are checked and the program re-solved with them if needed
ACTIVE_WINDOW = 0.1


class _Builder:
    """Collects constraint rows as MX expressions of x: kinematics is one call per check point
    in `used` (default all; separate calls, not a map, so that each row's Jacobian only sweeps
    the calls it depends on), bodies' poses are gathered from their outputs by index."""

    def __init__(self, world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                 used: list[int] | None = None):
        self.world, self.layout, self.modes, self.switches = world, layout, modes, switches
        self.nq = world.nq
        self.x = ca.MX.sym("x", self.nq * layout.points)
        self.q = ca.reshape(self.x, self.nq, layout.points)
        self.rows: list[tuple[str, Any, np.ndarray, np.ndarray]] = []
        self.checks = layout.check_points()
        self.used = list(range(len(self.checks))) if used is None else used
        self.local = {c: k for k, c in enumerate(self.used)}
        fks = robot_fk_functions(world)
        self.fk: dict[str, Any] = {}
        if self.used:
            qc = self._qc()[:, self.used]
            self.fk = {r: ca.horzcat(*[fn(qc[sl, j]) for j in range(len(self.used))]) for r, (fn, sl) in fks.items()}
        self._grip_fn = {r: (gripper_function(world.robots[r]), sl) for r, (_, sl) in fks.items()}
        self._grip: dict[tuple[str, int], Any] = {}
        self.tracks = ObjectTrack(world, layout, modes, switches, self.gripper_column)
        self._objects: dict[str, Any] = {}

    def _qc(self) -> Any:
        """q at every check point, in `Layout.check_points` order: path points, then each substep."""
        blocks = [self.q]
        for s in range(1, self.layout.substeps + 1):
            alpha = s / (self.layout.substeps + 1)
            blocks.append((1 - alpha) * self.q[:, :-1] + alpha * self.q[:, 1:])
        return ca.horzcat(*blocks)

    def _stride(self, robot: str) -> int:
        return 1 + len(self.world.robots[robot].geometry.geometryObjects)

    def gripper_column(self, robot: str, i: int) -> Any:
        """Pose column of robot's gripper at path point i, from its own kinematics call (so the
        keyframe rows do not depend on the kinematics of every check point)."""
        if (robot, i) not in self._grip:
            fn, sl = self._grip_fn[robot]
            self._grip[(robot, i)] = fn(self.q[sl, i])
        return self._grip[(robot, i)]

    def _gripper_at_used(self, robot: str, ks: list[int]) -> Any:
        return self.fk[robot][:, [k * self._stride(robot) for k in ks]]

    def body_matrix(self, ref: tuple, cs: list[int]) -> Any:
        """Pose columns of a body at check points cs (all of them in `used`)."""
        ks = [self.local[c] for c in cs]
        if ref[0] == "link":
            k = self._stride(ref[1])
            return self.fk[ref[1]][:, [j * k + 1 + ref[2] for j in ks]]
        if ref[0] == "object":
            if ref[1] not in self._objects:
                checks = [self.checks[c] for c in self.used]
                self._objects[ref[1]] = self.tracks.pose_matrix(ref[1], checks, self._gripper_at_used)
            return self._objects[ref[1]][:, ks]
        pose = self.world.scene.body(ref[1]).pose
        return ca.repmat(ca.DM(pose_column((pose[:3, :3], pose[:3, 3]))), 1, len(cs))

    def object_frames(self) -> list[Any]:
        """Per object, its 12 × (N+1) pose columns at the path points."""
        checks = [self.checks[i] for i in range(self.layout.points)]

        def grippers(robot: str, ks: list[int]) -> Any:
            return ca.horzcat(*[self.gripper_column(robot, checks[k].index) for k in ks])

        return [self.tracks.pose_matrix(o, checks, grippers) for o in self.tracks.objects]

    def cost(self) -> Any:
        dq = self.q[:, 1:] - self.q[:, :-1]
        return ca.sumsqr(dq)


@dataclass
class Candidates:
    """Every (pair, check point) distance row the program could hold, in a fixed order
    (`keys[m] = (body_a, body_b, check)`); `distances(x)` [m] evaluates them all, so rows
    left out of the program can be checked after solving."""

    pa: Any
    pb: Any
    geoms_a: list[Any]
    geoms_b: list[Any]
    margins: np.ndarray
    keys: list[tuple]
    x: Any

    def distances(self, x: np.ndarray) -> np.ndarray:
        """Every candidate's distance [m] at x (capped beyond margin + ACTIVE_WINDOW + 5 cm)."""
        if not self.margins.size:
            return np.zeros(0)
        return np.array(self._evaluator()(x)).ravel()

    def _evaluator(self) -> ca.Function:
        """x -> all candidate distances, capped above the active window (bounding spheres skip
        the far pairs), built on first use (its callback kept alive here)."""
        if not hasattr(self, "_all"):
            from lgp.geometry.distance import PairDistances

            cap = float(self.margins.max()) + ACTIVE_WINDOW + 0.05  # farther pairs only need to be far
            self._dist = PairDistances(self.geoms_a, self.geoms_b, cap=cap, name="all_pairs")
            self._all = ca.Function("all_pairs", [self.x], [self._dist(self.pa, self.pb)])
        return self._all

    def near(self, x: np.ndarray, window: float) -> np.ndarray:
        """Rows within `window` [m] of their margin at x."""
        return self.distances(x) < self.margins + window


def candidates(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None]) -> Candidates:
    """All distance rows of a skeleton's program (kinematics at every check point)."""
    return _collisions(_Builder(world, layout, modes, switches))


def build_program(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                  x0: np.ndarray | None = None, active: np.ndarray | None = None,
                  cands: Candidates | None = None) -> Program:
    """Assemble the NLP of one skeleton; nothing is solved here. Distance rows: the candidates
    in `active` (a mask), else those near at x0 (all without x0); kinematics is evaluated only
    at the check points these rows need."""
    cands = cands if cands is not None else candidates(world, layout, modes, switches)
    if active is None:
        active = cands.near(x0, ACTIVE_WINDOW) if x0 is not None else np.ones(cands.margins.size, dtype=bool)
    idx = np.flatnonzero(active).tolist()
    b = _Builder(world, layout, modes, switches, sorted({cands.keys[i][2] for i in idx}))
    b.rows += b.tracks.keyframe_rows()
    g, lbg, ubg, blocks, infeasible = _stack_rows(b)
    curved = g
    pa, pb, margins, dist = _select(b, cands, idx)
    if dist is not None:
        g = ca.vertcat(g, dist(pa, pb).T - ca.DM(margins))
        blocks.append(Block("collisions", int(lbg.size), int(margins.size)))
        lbg = np.concatenate([lbg, np.zeros(margins.size)])
        ubg = np.concatenate([ubg, np.full(margins.size, np.inf)])
    lbx, ubx = _bounds(world, layout, modes, switches)
    frames = ca.Function("frames", [b.x], b.object_frames())
    start = np.tile(world.q_start(), layout.points) if x0 is None else x0
    return Program(layout, b.nq, b.x, b.cost(), g, lbg, ubg, lbx, ubx, start, blocks, modes, switches,
                   frames, b.tracks.objects, infeasible, [dist], curved, None if dist is None else (pa, pb),
                   cands, active, margins if dist is not None else None)


def _select(b: _Builder, cands: Candidates, idx: list[int]) -> tuple[Any, Any, np.ndarray, Any]:
    """Poses of the rows idx gathered pair by pair, margins, one batched distance callback."""
    from lgp.geometry.distance import PairDistances

    if not idx:
        return None, None, np.zeros(0), None
    groups: dict[tuple, list[int]] = {}
    for i in idx:
        groups.setdefault(cands.keys[i][:2], []).append(i)
    blocks_a, blocks_b, order = [], [], []
    for (ra, rb), rows in groups.items():
        cs = [cands.keys[i][2] for i in rows]
        blocks_a.append(b.body_matrix(ra, cs))
        blocks_b.append(b.body_matrix(rb, cs))
        order += rows
    margins = cands.margins[order]
    dist = PairDistances([cands.geoms_a[i] for i in order], [cands.geoms_b[i] for i in order],
                         cap=float(margins.max()) + DISTANCE_CAP, name="collisions")
    return ca.horzcat(*blocks_a), ca.horzcat(*blocks_b), margins, dist


def _bounds(world: World, layout: Layout, modes: list[Mode],
            switches: list[Switch | None]) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits; q_0 fixed; fingers fixed per point: open, or closed on the object gripped."""
    lo, hi = world.limits()
    lbx, ubx = np.tile(lo, (layout.points, 1)), np.tile(hi, (layout.points, 1))
    lbx[0] = ubx[0] = world.q_start()
    for i in range(1, layout.points):
        held = gripped(modes, switches, layout.segments_of_point(i))
        for name, robot in world.robots.items():
            width = grip_width(world.scene.body(held[name])) if name in held else None
            for f in robot.finger_idx:
                k = world.q_slices[name].start + f
                lbx[i, k] = ubx[i, k] = hi[k] if width is None else min(width / len(robot.finger_idx), hi[k])
    return lbx.ravel(), ubx.ravel()


def _active_pairs(b: _Builder, c: CheckPoint, cache: dict[int, list[Pair]]) -> dict[tuple, float]:
    """Pairs constrained at check point c with their margin: moving pairs active in every
    segment c belongs to; static pairs only at the keyframe that starts their mode."""
    per_segment = []
    for j in c.segments:
        if j not in cache:
            excl = hand_exclusions(b.switches, b.modes, j)
            cache[j] = mode_pairs(b.world, b.modes[j], excl, b.world.scene.options.margin)
        per_segment.append({(p.a, p.b): p for p in cache[j]})
    common = set.intersection(*[set(d) for d in per_segment])
    at_keyframe = c.is_point and c.index % b.layout.steps == 0
    floor = 0.0 if at_keyframe else CONTACT_CLEARANCE
    active = {k: max(floor, min(d[k].margin for d in per_segment)) for k in common if per_segment[0][k].moving}
    last = c.segments[-1]
    if c.is_point and c.index == b.layout.keyframe(last) and last > 0:
        active.update({(p.a, p.b): p.margin for p in cache[last] if not p.moving})
    return active


def _collisions(b: _Builder) -> Candidates:
    """Poses (12 × M) of both bodies of every pair at every check point where it must keep
    apart, gathered pair by pair, with their margins. Pairs no decision variable can move are
    left out (the start check covers them)."""
    cache: dict[int, list[Pair]] = {}
    where: dict[tuple, list[tuple[int, float]]] = {}
    for ci, c in enumerate(b.checks):
        if c.is_point and c.index == 0:
            continue  # q_0 is given; its validity is checked before solving
        for key, margin in _active_pairs(b, c, cache).items():
            where.setdefault(key, []).append((ci, margin))
    blocks_a, blocks_b, geoms_a, geoms_b, margins, keys = [], [], [], [], [], []
    for (ra, rb), hits in sorted(where.items(), key=repr):
        cs = [c for c, _ in hits]
        pa, pb = b.body_matrix(ra, cs), b.body_matrix(rb, cs)
        if not (ca.depends_on(pa, b.x) or ca.depends_on(pb, b.x)):
            continue
        blocks_a.append(pa)
        blocks_b.append(pb)
        geoms_a += [b.world.shapes[ra]] * len(cs)
        geoms_b += [b.world.shapes[rb]] * len(cs)
        margins += [m for _, m in hits]
        keys += [(ra, rb, c) for c in cs]
    if not margins:
        return Candidates(ca.MX(12, 0), ca.MX(12, 0), [], [], np.zeros(0), [], b.x)
    return Candidates(ca.horzcat(*blocks_a), ca.horzcat(*blocks_b), geoms_a, geoms_b, np.array(margins), keys, b.x)


def _stack_rows(b: _Builder) -> tuple[Any, np.ndarray, np.ndarray, list[Block], list[str]]:
    """Concatenate rows; rows no decision variable can change are checked now and dropped."""
    exprs = [ca.reshape(expr, -1, 1) for _, expr, _, _ in b.rows]
    stacked = ca.vertcat(*exprs) if exprs else ca.MX(0, 1)
    free = np.zeros(stacked.shape[0], dtype=bool)
    free[np.array(ca.jacobian_sparsity(stacked, b.x).get_triplet()[0], dtype=int)] = True
    values = np.array(ca.Function("rows", [b.x], [stacked])(np.zeros(b.x.shape[0]))).ravel()
    keep, lbs, ubs, blocks, infeasible, start, at = [], [], [], [], [], 0, 0
    for (name, expr, lb, ub), e in zip(b.rows, exprs):
        n = e.shape[0]
        lo, hi = np.broadcast_to(np.asarray(lb, float), (n,)), np.broadcast_to(np.asarray(ub, float), (n,))
        mask = free[at:at + n]
        infeasible += _check_constant(name, values[at:at + n], lo, hi, ~mask)
        idx = np.flatnonzero(mask)
        if idx.size:
            keep += (at + idx).tolist()
            lbs.append(lo[idx])
            ubs.append(hi[idx])
            blocks.append(Block(name, start, int(idx.size)))
            start += int(idx.size)
        at += n
    cat = (lambda v: np.concatenate(v) if v else np.zeros(0))
    return stacked[keep], cat(lbs), cat(ubs), blocks, infeasible


def _check_constant(name: str, values: np.ndarray, lo: np.ndarray, hi: np.ndarray, fixed: np.ndarray) -> list[str]:
    """Messages for constant rows outside their bounds (tolerance 1e-6)."""
    bad = fixed & ((values < lo - 1e-6) | (values > hi + 1e-6))
    return [f"{name}: row {int(i)} is {values[i]:.4g}, must be in [{lo[i]:.4g}, {hi[i]:.4g}] and nothing can change it"
            for i in np.flatnonzero(bad)]
