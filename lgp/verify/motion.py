"""Independent checks of a trajectory's motion: limits, modes and a dense collision sweep.

Kinematics here is Pinocchio's own (not the CasADi expressions the program used), distances
are coal's, and the sweep samples between path points finely enough that no step of any
joint exceeds `resolution` [rad or m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgp.geometry.distance import signed_distance
from lgp.geometry.world import BodyRef, World
from lgp.refinement.modes import Mode, Switch, hand_exclusions
from lgp.refinement.pairs import Pair, mode_pairs
from lgp.refinement.trajectory import Trajectory
from lgp.verify.motion_bound import MotionBound


@dataclass(frozen=True)
class SweepResult:
    """Smallest signed distance minus margin-free contact tolerance along the whole path."""

    ok: bool
    worst: float
    where: str
    samples: int
    clearance: float  # smallest robot–obstacle distance [m]


class Poser:
    """World poses of robot geometries and gripper frames with Pinocchio."""

    def __init__(self, world: World) -> None:
        import pinocchio as pin

        self.pin, self.world = pin, world
        self.data = {n: (r.model.createData(), r.geometry.createData()) for n, r in world.robots.items()}

    def update(self, q: np.ndarray) -> None:
        for name, robot in self.world.robots.items():
            data, gdata = self.data[name]
            qr = q[self.world.q_slices[name]]
            self.pin.framesForwardKinematics(robot.model, data, qr)
            self.pin.updateGeometryPlacements(robot.model, data, robot.geometry, gdata)

    def gripper(self, robot: str) -> np.ndarray:
        data = self.data[robot][0]
        return np.array(data.oMf[self.world.robots[robot].gripper_frame].homogeneous)

    def link(self, robot: str, index: int) -> np.ndarray:
        return np.array(self.data[robot][1].oMg[index].homogeneous)


def limits_ok(world: World, q: np.ndarray, tol: float = 1e-6) -> tuple[bool, str]:
    lo, hi = world.limits()
    bad = np.argwhere((q < lo - tol) | (q > hi + tol))
    if bad.size == 0:
        return True, "all joints within limits"
    i, j = bad[0]
    return False, f"joint {world.joint_names()[j]} = {q[i, j]:.4f} at point {i} outside [{lo[j]:.4f}, {hi[j]:.4f}]"


def modes_ok(world: World, traj: Trajectory, tol: float = 1e-6) -> tuple[bool, str]:
    """Resting objects keep their world pose, held ones their pose relative to the gripper."""
    poser = Poser(world)
    for j in range(len(traj.keyframes) - 1):
        rel0: dict[str, np.ndarray] = {}
        for i in range(traj.keyframes[j], traj.keyframes[j + 1] + 1):
            poser.update(traj.q[i])
            for b, f in traj.frames_at(i).items():
                r = traj.modes[j].holder(b)
                rel = np.linalg.inv(poser.gripper(r)) @ f if r else f
                if np.abs(rel - rel0.setdefault(b, rel)).max() > tol:
                    what = f"moves relative to {r}'s gripper" if r else "moves while resting"
                    return False, f"{b} {what} at point {i} (segment {j})"
    return True, "objects rest or move rigidly with the gripper that holds them"


def _pairs(world: World, traj: Trajectory, switches: list[Switch | None], j: int) -> list[Pair]:
    excl = hand_exclusions(switches, traj.modes, j)
    return mode_pairs(world, traj.modes[j], excl, world.scene.options.margin)


def sweep(world: World, traj: Trajectory, switches: list[Switch | None],
          resolution: float = 0.005, contact_tol: float = 1e-4) -> SweepResult:
    """Signed distances of every pair the modes forbid to touch, densely along the path.

    A pair is recomputed only when the motion since its last distance (MotionBound) could
    have brought it below the smallest distance found so far, so the minimum reported is the
    exact minimum over all samples, at a fraction of the distance calls."""
    poser, bound = Poser(world), MotionBound(world)
    state = _SweepState()
    for j in range(len(traj.keyframes) - 1):
        _sweep_segment(world, traj, switches, j, poser, bound, state, resolution)
    return SweepResult(bool(state.worst >= -contact_tol), float(state.worst), state.where, state.n,
                       float(state.clearance))


class _SweepState:
    """Running minimum, where it is, robot–obstacle clearance, distances computed."""

    def __init__(self) -> None:
        self.worst, self.where, self.clearance, self.n = np.inf, "", np.inf, 0

    def floor(self, p: Pair) -> float:
        """A pair whose lower bound stays above this cannot change what is reported."""
        return min(self.worst, self.clearance) if _is_clearance(p) else self.worst


def _is_clearance(p: Pair) -> bool:
    return p.a[0] == "link" and p.b[0] == "obstacle"


def _sweep_segment(world: World, traj: Trajectory, switches: list[Switch | None], j: int, poser: Poser,
                   bound: MotionBound, state: _SweepState, resolution: float) -> None:
    """Samples of segment j (keyframe j to j+1, the last one included at the path's end)."""
    mode, pairs = traj.modes[j], _pairs(world, traj, switches, j)
    first, last = traj.keyframes[j], traj.keyframes[j + 1]
    rel = _relative_poses(poser, traj, first, mode)
    holder = dict(mode.held)
    reach = _reaches(world, bound, holder, rel)
    slack = {p: -np.inf for p in pairs}
    prev = traj.q[first]
    for i in range(first, last):
        steps = max(1, int(np.ceil(np.abs(traj.q[i + 1] - traj.q[i]).max() / resolution)))
        end = steps + (1 if i == len(traj.q) - 2 else 0)
        for s in range(end):
            if i == 0 and s == 0:
                continue  # the start is checked on its own
            q = traj.q[i] + (traj.q[i + 1] - traj.q[i]) * (s / steps)
            moved = {r: bound.step(r, q - prev, reach[r]) for r in world.robots}
            prev = q
            poser.update(q)
            for p in pairs:
                slack[p] -= _motion(p, moved, holder)
                if slack[p] > state.floor(p):
                    continue
                slack[p] = d = _distance(world, poser, holder, rel, p)
                state.n += 1
                if _is_clearance(p):
                    state.clearance = min(state.clearance, d)
                if d < state.worst:
                    state.worst, state.where = d, f"{_name(world, p.a)}–{_name(world, p.b)} at point {i}+{s}/{steps}"


def _reaches(world: World, bound: MotionBound, holder: dict[str, str], rel: dict[str, np.ndarray]) -> dict[str, float]:
    """Per robot, the reach of its bodies and of what it holds in this mode."""
    from lgp.verify.motion_bound import shape_reach

    out = {}
    for r in world.robots:
        held = [float(np.linalg.norm(rel[b][:3, 3])) + shape_reach(world.shapes[("object", b)])
                for b, h in holder.items() if h == r]
        out[r] = bound.holding(r, max(held)) if held else bound.reach[r]
    return out


def _motion(p: Pair, moved: dict[str, float], holder: dict[str, str]) -> float:
    """Bound on how much closer the two bodies of p can have come over the last sample step."""
    total = 0.0
    for ref in (p.a, p.b):
        robot = ref[1] if ref[0] == "link" else holder.get(ref[1]) if ref[0] == "object" else None
        total += moved[robot] if robot is not None else 0.0
    return total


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


def _distance(world: World, poser: Poser, holder: dict[str, str], rel: dict[str, np.ndarray], p: Pair) -> float:
    ha, hb = _pose(world, poser, holder, rel, p.a), _pose(world, poser, holder, rel, p.b)
    sample = signed_distance(world.shapes[p.a], (ha[:3, :3], ha[:3, 3]), world.shapes[p.b], (hb[:3, :3], hb[:3, 3]))
    return float(sample.d)


def _name(world: World, ref: BodyRef) -> str:
    if ref[0] == "link":
        return f"{ref[1]}/{world.robots[ref[1]].geometry.geometryObjects[ref[2]].name}"
    return str(ref[1])


def start_distances(world: World, traj: Trajectory, switches: list[Switch | None], tol: float = 1e-4) -> list[str]:
    """Pairs in collision at the start configuration (moving and static ones)."""
    poser = Poser(world)
    rel = _relative_poses(poser, traj, 0, traj.modes[0])
    out = []
    for p in _pairs(world, traj, switches, 0):
        d = _distance(world, poser, dict(traj.modes[0].held), rel, p)
        if d < -tol:
            out.append(f"start in collision: {_name(world, p.a)} and {_name(world, p.b)} penetrate by {-d:.4f} m")
    return out
