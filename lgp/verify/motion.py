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
    """Signed distances of every pair the modes forbid to touch, densely along the path."""
    poser = Poser(world)
    worst, where, clearance, n = np.inf, "", np.inf, 0
    for i in range(len(traj.q) - 1):
        j = min(traj.segment_of(i), len(traj.modes) - 1)
        pairs = _pairs(world, traj, switches, j)
        rel = _relative_poses(poser, traj, i, traj.modes[j])
        steps = max(1, int(np.ceil(np.abs(traj.q[i + 1] - traj.q[i]).max() / resolution)))
        last = i == len(traj.q) - 2
        for s in range(steps + (1 if last else 0)):
            q = traj.q[i] + (traj.q[i + 1] - traj.q[i]) * (s / steps)
            if i == 0 and s == 0:
                continue  # the start is checked on its own
            poser.update(q)
            for p in pairs:
                d = _distance(world, poser, traj, i, rel, p)
                n += 1
                if p.a[0] == "link" and p.b[0] == "obstacle":
                    clearance = min(clearance, d)
                if d < worst:
                    worst, where = d, f"{_name(world, p.a)}–{_name(world, p.b)} at point {i}+{s}/{steps}"
    ok = worst >= -contact_tol
    return SweepResult(bool(ok), float(worst), where, n, float(clearance))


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


def _distance(world: World, poser: Poser, traj: Trajectory, i: int, rel: dict[str, np.ndarray], p: Pair) -> float:
    holder = dict(traj.modes[min(traj.segment_of(i), len(traj.modes) - 1)].held)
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
        d = _distance(world, poser, traj, 0, rel, p)
        if d < -tol:
            out.append(f"start in collision: {_name(world, p.a)} and {_name(world, p.b)} penetrate by {-d:.4f} m")
    return out
