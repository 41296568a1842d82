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
from lgp.refine.layout import CheckPoint, Layout
from lgp.refine.modes import Mode, Switch, hand_exclusions
from lgp.refine.pairs import Pair, mode_pairs
from lgp.refine.program_parts import ObjectTrack, robot_fk_functions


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

    def q_of(self, x: np.ndarray) -> np.ndarray:
        """Joint array (N+1, nq) of a decision vector."""
        return np.asarray(x, dtype=float).reshape(self.layout.points, self.nq)

    def block(self, name: str) -> Block:
        return next(b for b in self.blocks if b.name == name)


class _Builder:
    """Collects constraint rows; one short method per part of the program."""

    def __init__(self, world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None]):
        self.world, self.layout, self.modes, self.switches = world, layout, modes, switches
        self.nq = world.nq
        self.x = ca.MX.sym("x", self.nq * layout.points)
        self.q = ca.reshape(self.x, self.nq, layout.points)
        self.rows: list[tuple[str, Any, np.ndarray, np.ndarray]] = []
        self.checks = layout.check_points()
        self.qc = ca.horzcat(*[self._q_at(c) for c in self.checks])
        self.fk = {r: fn.map(len(self.checks))(self.qc[sl, :]) for r, (fn, sl) in robot_fk_functions(world).items()}
        self.tracks = ObjectTrack(world, layout, modes, switches, self.gripper_column)

    def _q_at(self, c: CheckPoint) -> Any:
        if c.alpha == 0.0:
            return self.q[:, c.index]
        return (1 - c.alpha) * self.q[:, c.index] + c.alpha * self.q[:, c.index + 1]

    def gripper_column(self, robot: str, c: int) -> Any:
        """Pose column of robot's gripper at check point c."""
        return self.fk[robot][:, c * (1 + self._ngeoms(robot))]

    def _ngeoms(self, robot: str) -> int:
        return len(self.world.robots[robot].geometry.geometryObjects)

    def body_column(self, ref: tuple, c: int) -> Any:
        """Pose column of a body at check point c."""
        if ref[0] == "link":
            return self.fk[ref[1]][:, c * (1 + self._ngeoms(ref[1])) + 1 + ref[2]]
        if ref[0] == "object":
            return self.tracks.column(ref[1], c, self.checks[c])
        return ca.DM(pose_column((self.world.scene.body(ref[1]).pose[:3, :3], self.world.scene.body(ref[1]).pose[:3, 3])))

    def cost(self) -> Any:
        dq = self.q[:, 1:] - self.q[:, :-1]
        return ca.sumsqr(dq)


def build_program(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                  x0: np.ndarray | None = None) -> Program:
    """Assemble the NLP of one skeleton; nothing is solved here."""
    b = _Builder(world, layout, modes, switches)
    b.rows += b.tracks.keyframe_rows()
    keep = _add_collisions(b)
    g, lbg, ubg, blocks, infeasible = _stack_rows(b)
    lbx, ubx = _bounds(world, layout)
    frames = ca.Function("frames", [b.x], b.tracks.point_frames(layout.points))
    start = np.tile(world.q_start(), layout.points) if x0 is None else x0
    return Program(layout, b.nq, b.x, b.cost(), g, lbg, ubg, lbx, ubx, start, blocks, modes, switches,
                   frames, b.tracks.objects, infeasible, keep)


def _bounds(world: World, layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = world.limits()
    lbx, ubx = np.tile(lo, layout.points), np.tile(hi, layout.points)
    q0 = world.q_start()
    lbx[: world.nq], ubx[: world.nq] = q0, q0
    return lbx, ubx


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
    active = {k: min(d[k].margin for d in per_segment) for k in common if per_segment[0][k].moving}
    last = c.segments[-1]
    if c.is_point and c.index == b.layout.keyframe(last) and last > 0:
        active.update({(p.a, p.b): p.margin for p in cache[last] if not p.moving})
    return active


def _add_collisions(b: _Builder) -> list[Any]:
    """One batched signed-distance call for all pairs at all check points: d − margin ≥ 0."""
    from lgp.geometry.distance import PairDistances

    cache: dict[int, list[Pair]] = {}
    cols_a, cols_b, geoms_a, geoms_b, margins = [], [], [], [], []
    for ci, c in enumerate(b.checks):
        if c.is_point and c.index == 0:
            continue  # q_0 is given; its validity is checked before solving
        for (ra, rb), margin in sorted(_active_pairs(b, c, cache).items(), key=repr):
            cols_a.append(b.body_column(ra, ci))
            cols_b.append(b.body_column(rb, ci))
            geoms_a.append(b.world.shapes[ra])
            geoms_b.append(b.world.shapes[rb])
            margins.append(margin)
    if not margins:
        return []
    dist = PairDistances(geoms_a, geoms_b, name="collisions")
    d = dist(ca.horzcat(*cols_a), ca.horzcat(*cols_b)).T
    m = np.array(margins)
    b.rows.append(("collisions", d - ca.DM(m), np.zeros(len(m)), np.full(len(m), np.inf)))
    return [dist]


def _stack_rows(b: _Builder) -> tuple[Any, np.ndarray, np.ndarray, list[Block], list[str]]:
    """Concatenate rows; rows no decision variable can change are checked now and dropped."""
    exprs, lbs, ubs, blocks, infeasible = [], [], [], [], []
    start = 0
    for name, expr, lb, ub in b.rows:
        expr = ca.reshape(expr, -1, 1)
        free = np.array([ca.depends_on(expr[i], b.x) for i in range(expr.shape[0])], dtype=bool)
        if not free.all():
            infeasible += _check_constant(b.x, name, expr, lb, ub, ~free)
        if free.any():
            idx = np.flatnonzero(free)
            exprs.append(expr[idx.tolist()])
            lbs.append(np.asarray(lb, float)[idx])
            ubs.append(np.asarray(ub, float)[idx])
            blocks.append(Block(name, start, int(idx.size)))
            start += int(idx.size)
    g = ca.vertcat(*exprs) if exprs else ca.MX(0, 1)
    cat = (lambda v: np.concatenate(v) if v else np.zeros(0))
    return g, cat(lbs), cat(ubs), blocks, infeasible


def _check_constant(x: Any, name: str, expr: Any, lb: np.ndarray, ub: np.ndarray, fixed: np.ndarray) -> list[str]:
    """Messages for constant rows outside their bounds (tolerance 1e-6)."""
    idx = np.flatnonzero(fixed)
    fn = ca.Function("constant_rows", [x], [ca.vertcat(*[expr[int(i)] for i in idx])])
    values = np.array(fn(np.zeros(x.shape[0]))).ravel()
    lo, hi = np.asarray(lb, float)[idx], np.asarray(ub, float)[idx]
    bad = (values < lo - 1e-6) | (values > hi + 1e-6)
    return [f"{name}: row {int(i)} is {v:.4g}, must be in [{a:.4g}, {c:.4g}] and nothing can change it"
            for i, v, a, c, flag in zip(idx, values, lo, hi, bad) if flag]

