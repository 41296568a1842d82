"""Independent checks of a trajectory's motion: limits, modes and a dense collision sweep.

Kinematics here is Pinocchio's own (not the CasADi expressions the program used), distances
are coal's, and the sweep samples between path points finely enough that no step of any
joint exceeds `resolution` [rad or m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgp.geometry.distance import PairDistance
from lgp.geometry.world import BodyRef, World
from lgp.modes.modes import Mode, Switch
from lgp.modes.tolerances import Tolerances
from lgp.modes.trajectory import Trajectory
from lgp.verify.bodies import Pair, segment_pairs
from lgp.verify.motion_bound import MotionBound
from lgp.verify.poser import Poser


@dataclass(frozen=True)
class SweepResult:
    """Smallest signed distance minus margin-free contact tolerance along the whole path."""

    ok: bool
    worst: float
    where: str
    samples: int
    clearance: float  # smallest robot–obstacle distance [m]
    open_steps: int = 0  # steps between samples the bisection could not settle (then not ok)
    kinds: dict[str, float] | None = None  # smallest distance [m] per kind of pair ("robot–obstacle", ...)
    at: tuple[float, ...] = ()  # where [path points, fractional] a pair penetrates by more than the tolerance


def limits_ok(world: World, q: np.ndarray, tol: float = Tolerances().joint) -> tuple[bool, str]:
    lo, hi = world.limits()
    bad = np.argwhere((q < lo - tol) | (q > hi + tol))
    if bad.size == 0:
        return True, "all joints within limits"
    i, j = bad[0]
    return False, (f"joint {world.joint_names()[j]} = {q[i, j]:.4f} at point {i} "
                   f"outside [{lo[j]:.4f}, {hi[j]:.4f}]")


def modes_ok(world: World, traj: Trajectory, tol: float = 1e-6) -> tuple[bool, str]:
    """Resting objects keep their world pose, held ones their pose relative to the gripper,
    and a holder's fingers keep their opening while it holds."""
    poser = Poser(world)
    for j in range(len(traj.keyframes) - 1):
        rel0: dict[str, np.ndarray] = {}
        for i in range(traj.keyframes[j], traj.keyframes[j + 1] + 1):
            poser.update(traj.q[i])
            for b, f in traj.frames_at(i).items():
                r = traj.modes[j].holder(b)
                rel = np.linalg.inv(poser.gripper(r)) @ f if r else f
                drift = float(np.abs(rel - rel0.setdefault(b, rel)).max())
                if drift > tol:
                    what = f"moves relative to {r}'s gripper" if r else "moves while resting"
                    return False, f"{b} {what} at point {i} (segment {j}) by {drift * 1e3:.2f} mm"
        bad = _fingers_moved(world, traj, j, tol)
        if bad:
            return False, bad
    return True, "objects rest or move rigidly with the gripper that holds them, its fingers kept closed"


def _fingers_moved(world: World, traj: Trajectory, j: int, tol: float) -> str:
    """Why a holder's fingers do not keep their opening over segment j ('' if they do)."""
    first, last = traj.keyframes[j], traj.keyframes[j + 1]
    for b, r in traj.modes[j].held:
        start = world.q_slices[r].start
        idx = [start + f for f in world.robots[r].finger_idx]
        change = np.abs(traj.q[first:last + 1, idx] - traj.q[first, idx]).max() if idx else 0.0
        if change > tol:
            return f"{r}'s fingers move by {change * 1e3:.2f} mm while it holds {b} (segment {j})"
    return ""


def _pairs(world: World, traj: Trajectory, switches: list[Switch | None], j: int) -> list[Pair]:
    return segment_pairs(world, switches, traj.modes, j)


#: distance evaluations the bisection of steps may add to one sweep
BISECTION_LIMIT = 100_000


def sweep(world: World, traj: Trajectory, switches: list[Switch | None],
          resolution: float = 0.005, contact_tol: float = Tolerances().contact) -> SweepResult:
    """Signed distances of every pair the modes forbid to touch, along the whole path.

    Samples are `resolution` [rad or m] apart in every joint. Between two samples a pair's
    distance cannot drop below (d₀ + d₁ − m)/2, m the bound on how much closer its bodies can
    come over the step (MotionBound); where that could be below −contact_tol the step is
    bisected until it cannot, so the check is continuous, not only at samples. A pair is
    recomputed at a sample only when the motion since its last distance could have brought it
    below the smallest distance found so far: the minimum reported is exact over the samples."""
    poser, bound = Poser(world), MotionBound(world)
    state = _SweepState(contact_tol)
    for j in range(len(traj.keyframes) - 1):
        _sweep_segment(world, traj, switches, j, poser, bound, state, resolution)
    ok = state.worst >= -contact_tol and not state.open_steps
    kinds = {KINDS[k]: float(v) for k, v in enumerate(state.kinds) if np.isfinite(v)}
    return SweepResult(bool(ok), float(state.worst), state.where, state.n, float(state.kinds[0]),
                       state.open_steps, kinds, tuple(sorted(state.at)))


class _SweepState:
    """Running minimum, where it is, robot–obstacle clearance, distances computed, steps the
    bisection could not settle within BISECTION_LIMIT."""

    def __init__(self, tol: float) -> None:
        self.worst, self.where, self.n, self.tol = np.inf, "", 0, tol
        self.kinds = np.full(len(KINDS), np.inf)
        self.bisected, self.open_steps = 0, 0
        self.at: set[float] = set()

    def record(self, world: World, p: Pair, d: float, where: str, at: float) -> None:
        self.n += 1
        if d < -self.tol:
            self.at.add(round(at, 6))
        k = kind_of(p)
        self.kinds[k] = min(self.kinds[k], d)
        if d < self.worst:
            self.worst, self.where = d, f"{_name(world, p.a)}–{_name(world, p.b)} at point {where}"


#: kinds of pairs whose smallest distance the certificate reports (robot–obstacle first: the clearance)
KINDS = ("robot–obstacle", "robot–object", "robot–robot", "object–obstacle", "object–object")


def kind_of(p: Pair) -> int:
    """Index in KINDS of a pair's kind (a robot's two links count as robot–robot)."""
    a, b = p.a[0], p.b[0]
    if a == "link":
        return {"obstacle": 0, "object": 1, "link": 2}[b]
    return 3 if b == "obstacle" else 4


@dataclass
class _Segment:
    """What the samples of one segment share: its mode's pairs, holders and relative poses."""

    world: World
    poser: Poser
    pairs: list[Pair]
    holder: dict[str, str]
    rel: dict[str, np.ndarray]

    def distance(self, p: Pair) -> float:
        return _distance(self.world, self.poser, self.holder, self.rel, p)

    def offset(self, obj: str) -> float:
        """How far the held object reaches beyond its gripper frame [m]."""
        from lgp.verify.motion_bound import shape_reach

        return float(np.linalg.norm(self.rel[obj][:3, 3])) + shape_reach(self.world.shapes[("object", obj)])


def _sweep_segment(world: World, traj: Trajectory, switches: list[Switch | None], j: int, poser: Poser,
                   bound: MotionBound, state: _SweepState, resolution: float) -> None:
    """Samples of segment j, keyframe j to keyframe j+1 both included."""
    mode = traj.modes[j]
    first, last = traj.keyframes[j], traj.keyframes[j + 1]
    seg = _Segment(world, poser, _pairs(world, traj, switches, j), dict(mode.held),
                   _relative_poses(poser, traj, first, mode))
    if not seg.pairs:
        return
    bodies = sorted({r for p in seg.pairs for r in (p.a, p.b)}, key=repr)
    at = {r: k for k, r in enumerate(bodies)}
    ia, ib = np.array([at[p.a] for p in seg.pairs]), np.array([at[p.b] for p in seg.pairs])
    motion = bound.body_rows(bodies, seg.holder, {b: seg.offset(b) for b in seg.holder})
    kind = np.array([kind_of(p) for p in seg.pairs])
    lower = np.full(len(seg.pairs), -np.inf)  # a lower bound on each pair's distance at the last sample
    prev, t_prev = traj.q[first], float(first)
    for i in range(first, last):
        steps = max(1, int(np.ceil(np.abs(traj.q[i + 1] - traj.q[i]).max() / resolution)))
        for s in range(steps + 1 if i == last - 1 else steps):
            q = traj.q[i] + (traj.q[i + 1] - traj.q[i]) * (s / steps)
            moved = motion(q - prev)
            m = moved[ia] + moved[ib]
            before, lower = lower, lower - m
            # a pair whose lower bound stays above what is reported (the minimum of its kind, at
            # most the overall minimum) cannot change it: only the others are computed
            floor = np.minimum(state.kinds[kind], state.worst)
            due = np.flatnonzero(~(lower > floor))
            if due.size:
                poser.update(q)
            open_steps = []
            for k in due.tolist():
                p = seg.pairs[k]
                lower[k] = d = seg.distance(p)
                state.record(world, p, d, f"{i}+{s}/{steps}", i + s / steps)
                if np.isfinite(before[k]) and (before[k] + d - m[k]) / 2 < -state.tol:
                    open_steps.append((p, before[k], d, m[k]))
            for p, d0, d1, mk in open_steps:
                _bisect(seg, state, p, (prev, q, d0, d1, mk, t_prev, i + s / steps), f"{i}+{s}/{steps}")
            prev, t_prev = q, i + s / steps


def _bisect(seg: _Segment, state: _SweepState, p: Pair, step: tuple, where: str) -> None:
    """Halve the step (q0, q1, d0, d1, m, t0, t1) until each part's lower bound is at least −tol
    (t: where along the path [points])."""
    stack = [step]
    while stack:
        q0, q1, d0, d1, m, t0, t1 = stack.pop()
        if (d0 + d1 - m) / 2 >= -state.tol or m <= state.tol or not np.isfinite(m):
            continue
        if state.bisected >= BISECTION_LIMIT:
            state.open_steps += 1
            return
        qm = (q0 + q1) / 2
        seg.poser.update(qm)
        dm = seg.distance(p)
        state.bisected += 1
        tm = (t0 + t1) / 2
        state.record(seg.world, p, dm, f"{where} (between samples)", tm)
        stack += [(q0, qm, d0, dm, m / 2, t0, tm), (qm, q1, dm, d1, m / 2, tm, t1)]


def _relative_poses(poser: Poser, traj: Trajectory, i: int, mode: Mode) -> dict[str, np.ndarray]:
    """Held objects' poses relative to their gripper at point i; resting ones' world poses."""
    poser.update(traj.q[i])
    out = {}
    for b, f in traj.frames_at(i).items():
        r = mode.holder(b)
        out[b] = np.linalg.inv(poser.gripper(r)) @ f if r else f
    return out


def _pose(world: World, poser: Poser, mode_holder: dict[str, str], rel: dict[str, np.ndarray],
          ref: BodyRef) -> np.ndarray:
    if ref[0] == "link":
        return poser.link(ref[1], ref[2])
    if ref[0] == "object":
        r = mode_holder.get(ref[1])
        return poser.gripper(r) @ rel[ref[1]] if r else rel[ref[1]]
    return world.scene.body(ref[1]).pose


def _distance(
    world: World, poser: Poser, holder: dict[str, str], rel: dict[str, np.ndarray], p: Pair
) -> float:
    ha, hb = _pose(world, poser, holder, rel, p.a), _pose(world, poser, holder, rel, p.b)
    key = (p.a, p.b)
    if key not in poser.pair_distances:
        poser.pair_distances[key] = PairDistance(world.shapes[p.a], world.shapes[p.b])
    return poser.pair_distances[key].distance((ha[:3, :3], ha[:3, 3]), (hb[:3, :3], hb[:3, 3]))


def _name(world: World, ref: BodyRef) -> str:
    if ref[0] == "link":
        return f"{ref[1]}/{world.robots[ref[1]].geometry.geometryObjects[ref[2]].name}"
    return str(ref[1])


def start_distances(world: World, traj: Trajectory, switches: list[Switch | None],
                    tol: float = Tolerances().contact) -> list[str]:
    """Pairs in collision at the start configuration (moving and static ones)."""
    poser = Poser(world)
    rel = _relative_poses(poser, traj, 0, traj.modes[0])
    out = []
    for p in _pairs(world, traj, switches, 0):
        d = _distance(world, poser, dict(traj.modes[0].held), rel, p)
        if d < -tol:
            out.append(f"start in collision: {_name(world, p.a)} and {_name(world, p.b)} "
                       f"penetrate by {-d:.4f} m")
    return out
