"""A trajectory the certificate can judge at all: the right shapes, finite values, proper
rotations, keyframes in order, and a first point that is the scene's start."""

from __future__ import annotations

import itertools

import numpy as np

from lgp.geometry.world import World
from lgp.logic.strips import State
from lgp.modes.trajectory import Trajectory

#: how far the first point may be from the scene's start [rad or m; m for object frames]
START_TOL = 1e-6


def well_formed(world: World, traj: Trajectory, states: list[State]) -> str:
    """Why the trajectory cannot be certified as it stands ('' if it can be judged)."""
    q, n = np.asarray(traj.q, dtype=float), len(traj.t)
    if q.ndim != 2 or q.shape != (n, world.nq):
        return f"q has shape {q.shape}, expected ({n}, {world.nq})"
    keys = list(traj.keyframes)
    if len(keys) != len(states) or len(traj.modes) != len(keys) or keys[0] != 0 or keys[-1] != n - 1 \
            or any(b <= a for a, b in itertools.pairwise(keys)):
        return f"keyframes {keys} do not run from 0 to {n - 1} in order, one per state ({len(states)})"
    bad = _not_finite(world, traj)
    if bad:
        return bad
    return _start(world, traj)


def _not_finite(world: World, traj: Trajectory) -> str:
    if not np.isfinite(traj.t).all():
        return "a time is not finite"
    rows = np.argwhere(~np.isfinite(traj.q))
    if rows.size:
        i, j = rows[0]
        return f"joint {world.joint_names()[j]} is {traj.q[i, j]} at point {i}"
    for b, f in traj.frames.items():
        if f.shape != (len(traj.t), 4, 4):
            return f"{b}'s frames have shape {f.shape}, expected ({len(traj.t)}, 4, 4)"
        bad = np.flatnonzero(~np.isfinite(f).all(axis=(1, 2)))
        if bad.size:
            return f"{b}'s frame is not finite at point {bad[0]}"
        err = np.abs(np.einsum("tji,tjk->tik", f[:, :3, :3], f[:, :3, :3]) - np.eye(3)).max(axis=(1, 2))
        if (err > 1e-6).any():
            return f"{b}'s frame is no rotation at point {int(np.argmax(err > 1e-6))}"
    return ""


def _start(world: World, traj: Trajectory) -> str:
    off = np.abs(traj.q[0] - world.q_start())
    if (off > START_TOL).any():
        j = int(np.argmax(off))
        return f"the first point is not the scene's start: {world.joint_names()[j]} is {traj.q[0, j]:.6f}, " \
               f"the start {world.q_start()[j]:.6f}"
    for b in world.scene.objects:
        f = traj.frames.get(b.name)
        if f is None:
            return f"no frames for object {b.name}"
        if np.abs(f[0] - b.pose).max() > START_TOL:
            return f"{b.name}'s first frame is not its scene pose"
    return ""
