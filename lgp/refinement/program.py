"""The trajectory program of one skeleton (seed §4, Problem 3), built but not solved.

Decide q_1 .. q_N (q_0 = start is fixed) minimising Σ_i ‖q_{i+1} − q_i‖² [rad² or m²]
so that
  - at keyframe k: q_k ∈ R(s_k): the grasp or placement of action a_{k−1} (`keyframes`);
  - while an object is held its pose is the gripper pose times a fixed relative pose, taken
    at the grasp keyframe, so it moves rigidly with the hand; once released it stays put;
  - at every check point (path points and points between them) every pair of `pairs` keeps
    d ≥ margin, with signed distances from coal;
  - joint limits hold; at keyframe k, a robot the state puts at a named configuration
    (`at(r, c)` ∈ s_k) has its joints fixed to it (its bounds).
The only unknowns are joint values: object poses are expressions of the keyframes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import compose, pose_column, pose_from_column
from lgp.geometry.world import World
from lgp.modes.declaration import APPROACH
from lgp.modes.modes import Mode, Switch
from lgp.refinement.approach import approach_rows, approaches
from lgp.refinement.callbacks import VectorFunction
from lgp.refinement.contacts import gripped
from lgp.refinement.distance_rows import DistanceRows, Offsets, Placement
from lgp.refinement.keyframes import grip_width, pin_configurations
from lgp.refinement.layout import CheckPoint, Layout
from lgp.refinement.named_rows import Block, NamedRows, named_rows
from lgp.refinement.pairs import CONTACT, Pair, segment_pairs
from lgp.refinement.program_parts import ObjectTrack, gripper_function
from lgp.resources import checkpoint


@dataclass
class Program:
    """An inspectable NLP: min f(x) s.t. lbg ≤ g(x) ≤ ubg, lbx ≤ x ≤ ubx; x = vec(Q),
    Q = nq × (N+1)."""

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
    named: NamedRows | None = None  # the rows g[:named.size]: named.rows(x[named_cols])
    named_cols: np.ndarray | None = None
    approach: NamedRows | None = None  # then the approach rows: approach.rows(x[approach.cols])
    distances: DistanceRows | None = None  # the distance rows are distances(x) − margins
    candidates: Candidates | None = None
    active: np.ndarray | None = None  # which candidates are rows of the program
    margins: np.ndarray | None = None  # of the distance rows

    def q_of(self, x: np.ndarray) -> np.ndarray:
        """Joint array (N+1, nq) of a decision vector."""
        return np.asarray(x, dtype=float).reshape(self.layout.points, self.nq)

    def row_parts(self) -> list[tuple[NamedRows, list[int]]]:
        """The SX row functions of g before the distance rows, each with the x indices it takes."""
        parts = [(self.named, self.named_cols.tolist())]  # type: ignore[union-attr]
        if self.approach is not None:
            parts.append((self.approach, self.approach.cols.tolist()))
        return [(p, cols) for p, cols in parts if p.size]  # type: ignore[union-attr,misc]

    @property
    def named_size(self) -> int:
        """How many rows of g come before the distance rows."""
        return sum(part.size for part, _ in self.row_parts())

    @property
    def curved(self) -> Any:
        """The named and approach rows (all but the distance rows) as an expression of x."""
        return ca.vertcat(*[part.rows(self.x[cols]) for part, cols in self.row_parts()])

    def block(self, name: str) -> Block:
        return next(b for b in self.blocks if b.name == name)


#: distances beyond the largest margin plus this [m] are reported as that, without narrow phase
DISTANCE_CAP = 0.2
#: bodies allowed to touch (margin ≤ 0) keep this much between keyframes [m], so that the motion
#: between check points cannot cut into them; at keyframes they may touch (down to
#: lgp.refinement.pairs.CONTACT), and an object may slide on its support
CONTACT_CLEARANCE = 0.002
#: distance rows enter the program when within this of their margin at the warm start [m];
#: after solving, rows left out are checked and the program re-solved with them if needed
ACTIVE_WINDOW = 0.1


class _Builder:
    """Collects the keyframe rows as MX expressions of x (the gripper's kinematics is one
    call per path point it is needed at) and places bodies at check points for the distance
    rows (`placement`, `Offsets`)."""

    def __init__(self, world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None]):
        self.world, self.layout, self.modes, self.switches = world, layout, modes, switches
        self.nq = world.nq
        self.x = ca.MX.sym("x", self.nq * layout.points)
        self.q = ca.reshape(self.x, self.nq, layout.points)
        self.rows: list[tuple[str, Any, np.ndarray, np.ndarray]] = []
        self.checks = layout.check_points()
        self._grip_fn = {r: (gripper_function(robot), world.q_slices[r]) for r, robot in world.robots.items()}
        self._grip: dict[tuple[str, int], Any] = {}
        self.tracks = ObjectTrack(world, layout, modes, switches, self.gripper_column)
        self.offsets: list[Any] = []  # 12 × 1 pose columns (DM or MX of x)
        self.moving: list[bool] = []
        self._offset_of: dict[Any, int] = {}
        self._placed: dict[Any, tuple[str | None, int, int]] = {}

    def gripper_column(self, robot: str, i: int) -> Any:
        """Pose column of robot's gripper at path point i, from its own kinematics call (so the
        keyframe rows do not depend on the kinematics of every check point)."""
        if (robot, i) not in self._grip:
            fn, sl = self._grip_fn[robot]
            self._grip[(robot, i)] = fn(self.q[sl, i])
        return self._grip[(robot, i)]

    def _offset(self, key: Any, column: Callable[[], Any]) -> int:
        """Index of the offset `key`, its column made on first use."""
        if key not in self._offset_of:
            self._offset_of[key] = len(self.offsets)
            column = column()
            self.offsets.append(column)
            self.moving.append(isinstance(column, ca.MX) and ca.depends_on(column, self.x))
        return self._offset_of[key]

    def placement(self, ref: tuple, c: int) -> Placement:
        """Where body `ref` is at check point c: on a robot joint, or in the world."""
        key = (ref, self.checks[c].segments[-1]) if ref[0] == "object" else ref
        if key not in self._placed:
            self._placed[key] = self._place(ref, self.checks[c].segments[-1])
        robot, joint, offset = self._placed[key]
        return Placement(robot, joint, c, offset)

    def _place(self, ref: tuple, segment: int) -> tuple[str | None, int, int]:
        """(robot or None, joint, offset) of body `ref` in segment `segment`."""
        if ref[0] == "link":
            robot = self.world.robots[ref[1]]
            g = robot.geometry.geometryObjects[ref[2]]
            k = self._offset(ref, lambda: _se3_column(g.placement))
            return (ref[1] if g.parentJoint else None, int(g.parentJoint), k)
        if ref[0] == "object":
            st = self.tracks.state[segment][ref[1]]
            if st[0] == "rest":
                return (None, 0, self._offset(id(st), lambda: st[1]))
            robot = self.world.robots[st[1]]
            frame = robot.model.frames[robot.gripper_frame]
            return (st[1], int(frame.parentJoint), self._offset(id(st), lambda: pose_column(
                compose(pose_from_column(_se3_column(frame.placement)), pose_from_column(st[2])))))
        pose = self.world.scene.body(ref[1]).pose
        return (None, 0, self._offset(ref, lambda: ca.DM(pose_column((pose[:3, :3], pose[:3, 3])))))

    def moves(self, p: Placement) -> bool:
        return p.robot is not None or self.moving[p.offset]

    def object_frames(self) -> list[Any]:
        """Per object, its 12 × (N+1) pose columns at the path points."""
        checks = [self.checks[i] for i in range(self.layout.points)]

        def grippers(robot: str, ks: list[int]) -> Any:
            return ca.horzcat(*[self.gripper_column(robot, checks[k].index) for k in ks])

        return [self.tracks.pose_matrix(o, checks, grippers) for o in self.tracks.objects]

    def cost(self) -> Any:
        dq = self.q[:, 1:] - self.q[:, :-1]
        return ca.sumsqr(dq)


def _se3_column(m: Any) -> ca.DM:
    return ca.DM(pose_column((np.array(m.rotation), np.array(m.translation))))


@dataclass
class Candidates:
    """Every (pair, check point) distance row the program could hold, in a fixed order
    (`keys[m] = (body_a, body_b, check)`), with the bodies' placements; `distances(x)` [m]
    evaluates them all, so rows left out of the program can be checked after solving."""

    world: World
    layout: Layout
    placements: tuple[list[Placement], list[Placement]]
    geoms: tuple[list[Any], list[Any]]
    margins: np.ndarray
    keys: list[tuple]
    offsets: Offsets
    window: float = ACTIVE_WINDOW  # the widest `near` asked for [m]
    all_rows: DistanceRows | None = None
    _subsets: dict[bytes, tuple[np.ndarray, DistanceRows]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        if self.margins.size:  # farther pairs only need to be known far: coal skips them
            self.all_rows = self.rows(np.arange(self.margins.size), self._cap())

    def _cap(self) -> float:
        return float(self.margins.max()) + self.window + 0.005

    def rows(self, idx: np.ndarray, cap: float) -> DistanceRows:
        """The distance rows of candidates idx."""
        sides = tuple([side[i] for i in idx] for side in self.placements)
        geoms = tuple([side[i] for i in idx] for side in self.geoms)
        facing = [self._facing(self.keys[i]) for i in idx]
        return DistanceRows(self.world, self.layout, sides, geoms, self.offsets, cap,  # type: ignore[arg-type]
                            facing)

    def _facing(self, key: tuple) -> bool:
        """An object or a robot's link against an obstacle that is no support (a wall, a lip):
        where two boxes' faces face each other there, the distance is smoothed
        (lgp.geometry.distance.facing_faces; measured: elsewhere, against supports and between
        objects, it only slowed the solves, panda_side_grasp 0.50 -> 1.39 s)."""
        a, b = key[0], key[1]
        if "obstacle" not in (a[0], b[0]) or a[0] == b[0]:
            return False
        obstacle = a if a[0] == "obstacle" else b
        return obstacle not in self.world.support_bodies

    def distances(self, x: np.ndarray, among: np.ndarray | None = None) -> np.ndarray:
        """Every candidate's distance [m] at x (capped beyond the largest margin + window + 5 mm);
        `among` (a mask): only those rows are evaluated, the others are +inf (a segment's rows:
        measured on panda_tower3's six segments, evaluating every row of the path after each
        segment's solve took 0.2 s of its 1.2 s path)."""
        if self.all_rows is None:
            return np.zeros(0)
        x = np.asarray(x, dtype=float).ravel()
        if among is None or among.all():
            return self.all_rows.distances(x)
        key = among.tobytes()
        if key not in self._subsets:
            idx = np.flatnonzero(among)
            self._subsets[key] = (idx, self.rows(idx, self._cap()))
        idx, rows = self._subsets[key]
        out = np.full(self.margins.size, np.inf)
        if idx.size:
            out[idx] = rows.distances(x)
        return out

    def near(self, x: np.ndarray, window: float, among: np.ndarray | None = None) -> np.ndarray:
        """Rows within `window` [m] (at most `self.window`) of their margin at x (`among`: of those)."""
        return self.distances(x, among) < self.margins + min(window, self.window)


def candidates(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
               window: float = ACTIVE_WINDOW) -> Candidates:
    """All distance rows of a skeleton's program, evaluated exactly up to `window` [m] beyond
    their margins."""
    return _collisions(_Builder(world, layout, modes, switches), window)


def skeleton_rows(world: World, modes: list[Mode], switches: list[Switch | None]) -> NamedRows:
    """The named rows of a skeleton on its keyframe values (any layout's programs share them)."""
    b = _Builder(world, Layout(len(switches), 1, 0), modes, switches)
    b.rows += b.tracks.keyframe_rows()
    b.rows += _circle_rows(b, range(1, b.layout.points))
    return named_rows(b.x, *_stack_rows(b))


def _circle_rows(b: _Builder, points: range | list[int]) -> list[tuple[str, Any, np.ndarray, np.ndarray]]:
    """cos² + sin² = 1 for every continuous joint's pair of q at `points`: the optimiser would
    let a pair leave the unit circle (and the certificate refuse the frames it gives)."""
    rows, pairs = [], b.world.circle_pairs()
    for i in points:
        for c, s in pairs:
            rows.append((f"p{i}.unit_circle", b.q[c, i] ** 2 + b.q[s, i] ** 2 - 1, np.zeros(1), np.zeros(1)))
    return rows


def path_rows(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
              distance: dict[str, float] | None = None,
              axis: dict[str, str] | None = None, points: range | None = None) -> NamedRows | None:
    """The approach rows of a path program (lgp.refinement.approach) on x itself (None: none);
    `distance[grasp kind]` [m], the declaration's defaults if not given; `points`: only the rows
    of those path points. They shape the path, they are not part of R(s): rows no joint can
    change are dropped, and those that then fail (a planar arm cannot set an object down
    vertically) are left out rather than refuting."""
    keys = set(layout.keyframes())  # (the skeleton's rows hold there)
    points = points if points is not None else range(1, layout.points)
    distance = dict(APPROACH) if distance is None else distance
    specs = [a for a in approaches(layout, modes, switches, distance, axis) if a.point in points]
    circles = [i for i in points if i not in keys] if world.circle_pairs() else []
    if not specs and not circles:
        return None
    b = _Builder(world, layout, modes, switches)
    for a in specs:
        checkpoint("the approach rows")
        b.rows += approach_rows(a, b.gripper_column, lambda r, i: b.q[world.q_slices[r], i])
    b.rows += _circle_rows(b, circles)
    return named_rows(b.x, *_stack_rows(b), direct=True)


def build_program(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                  x0: np.ndarray | None = None, active: np.ndarray | None = None,
                  cands: Candidates | None = None, named: NamedRows | None = None,
                  approach: NamedRows | None = None) -> Program:
    """Assemble the NLP of one skeleton; nothing is solved here. Distance rows: the candidates
    in `active` (a mask), else those near at x0 (all without x0); `named`: the skeleton's
    named rows if already built; `approach`: its path's approach rows (`path_rows`)."""
    cands = cands if cands is not None else candidates(world, layout, modes, switches)
    named = named if named is not None else skeleton_rows(world, modes, switches)
    if active is None:
        active = cands.near(x0, ACTIVE_WINDOW) if x0 is not None else np.ones(cands.margins.size, dtype=bool)
    idx = np.flatnonzero(active)
    b = _Builder(world, layout, modes, switches)
    cols = named.x_cols(layout.steps, world.nq)
    g = named.rows(b.x[cols.tolist()])
    lbg, ubg, blocks = named.lbg, named.ubg, list(named.blocks)
    if approach is not None:
        g = ca.vertcat(g, approach.rows(b.x[approach.cols.tolist()]))
        blocks += [Block(blk.name, blk.start + int(lbg.size), blk.size) for blk in approach.blocks]
        lbg, ubg = np.concatenate([lbg, approach.lbg]), np.concatenate([ubg, approach.ubg])
    margins, rows, fn = cands.margins[idx], None, None
    if idx.size:
        rows = cands.rows(idx, float(margins.max()) + DISTANCE_CAP)
        fn = VectorFunction("distances", rows.nx, rows.size, rows.distances, rows.jacobian,
                            lambda: rows.jacobian_sparsity)
        g = ca.vertcat(g, fn(b.x) - ca.DM(margins))
        blocks.append(Block("collisions", int(lbg.size), int(margins.size)))
        lbg = np.concatenate([lbg, np.zeros(margins.size)])
        ubg = np.concatenate([ubg, np.full(margins.size, np.inf)])
    lbx, ubx = _bounds(world, layout, modes, switches)
    clashes = pin_configurations(world, modes, layout.keyframes(), lbx.reshape(layout.points, b.nq),
                                 ubx.reshape(layout.points, b.nq))  # at(r, c) ∈ s_k: the bounds fix q_r,k = c
    frames = ca.Function("frames", [b.x], b.object_frames())
    start = np.tile(world.q_start(), layout.points) if x0 is None else x0
    return Program(layout, b.nq, b.x, b.cost(), g, lbg, ubg, lbx, ubx, start, blocks, modes, switches,
                   frames, b.tracks.objects, list(named.infeasible) + clashes,
                   [fn], named, cols, approach, rows, cands, active, margins if idx.size else None)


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


def _segment_pairs(b: _Builder, c: CheckPoint, j: int, cache: dict[tuple, list[Pair]]) -> list[Pair]:
    """The pairs of segment j at check point c: on its last step, its first, or elsewhere."""
    at = c.index + c.alpha
    key = (j, at >= b.layout.keyframe(j + 1) - 1, at <= b.layout.keyframe(j) + 1)
    if key not in cache:
        cache[key] = segment_pairs(b.world, b.switches, b.modes, j, b.world.scene.options.margin, *key[1:])
    return cache[key]


def _active_pairs(b: _Builder, c: CheckPoint, cache: dict[tuple, list[Pair]]) -> dict[tuple, float]:
    """Pairs constrained at check point c with their margin: moving pairs active in every
    segment c belongs to; static pairs only at the keyframe that starts their mode."""
    per_segment = [{(p.a, p.b): p for p in _segment_pairs(b, c, j, cache)} for j in c.segments]
    common = set.intersection(*[set(d) for d in per_segment])
    at_keyframe = c.is_point and c.index % b.layout.steps == 0
    active = {k: max(CONTACT if at_keyframe or per_segment[0][k].slides else CONTACT_CLEARANCE,
                     min(d[k].margin for d in per_segment), _ramped(b, c, per_segment[0][k]))
              for k in common if per_segment[0][k].moving}
    last = c.segments[-1]
    if c.is_point and c.index == b.layout.keyframe(last) and last > 0:
        active.update({(p.a, p.b): p.margin for p in _segment_pairs(b, c, last, cache) if not p.moving})
    return active


def _ramped(b: _Builder, c: CheckPoint, p: Pair) -> float:
    """A lifted pair's bound at check point c (lgp.refinement.pairs): `p.ramp` times how far
    along the lift step c lies (0 at the grasp keyframe, 1 at the next path point)."""
    if not p.ramp or c.is_point and c.index % b.layout.steps == 0:
        return -np.inf
    return p.ramp * min(1.0, c.index + c.alpha - b.layout.keyframe(c.segments[0]))


def _collisions(b: _Builder, window: float) -> Candidates:
    """Placements of both bodies of every pair at every check point where it must keep apart,
    with their margins. Pairs no decision variable can move are left out (the start check
    covers them)."""
    cache: dict[tuple, list[Pair]] = {}
    where: dict[tuple, list[tuple[int, float]]] = {}
    for ci, c in enumerate(b.checks):
        checkpoint("the distance rows")
        if c.is_point and c.index == 0:
            continue  # q_0 is given; its validity is checked before solving
        for key, margin in _active_pairs(b, c, cache).items():
            where.setdefault(key, []).append((ci, margin))
    side_a, side_b, geoms_a, geoms_b, margins, keys = [], [], [], [], [], []
    for (ra, rb), hits in sorted(where.items(), key=repr):
        checkpoint("the distance rows")
        for point, m in hits:
            pa, pb = b.placement(ra, point), b.placement(rb, point)
            if not (b.moves(pa) or b.moves(pb)):
                continue
            side_a.append(pa)
            side_b.append(pb)
            geoms_a.append(b.world.shapes[ra])
            geoms_b.append(b.world.shapes[rb])
            margins.append(m)
            keys.append((ra, rb, point))
    return Candidates(b.world, b.layout, (side_a, side_b), (geoms_a, geoms_b), np.array(margins, dtype=float),
                      keys, Offsets(b.x, b.offsets), window)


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


def _check_constant(
    name: str, values: np.ndarray, lo: np.ndarray, hi: np.ndarray, fixed: np.ndarray
) -> list[str]:
    """Messages for constant rows outside their bounds (tolerance 1e-6)."""
    bad = fixed & ((values < lo - 1e-6) | (values > hi + 1e-6))
    return [f"{name}: row {int(i)} is {values[i]:.4g}, must be in [{lo[i]:.4g}, {hi[i]:.4g}] "
            "and nothing can change it" for i in np.flatnonzero(bad)]
