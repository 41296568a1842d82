"""The abstraction Φ(q): the fluents that hold geometrically at a keyframe (seed §5).

Computed with numpy from the keyframe's gripper poses and object frames (4x4, world, [m])
and the claimed mode (which object is held by which robot); the claim itself is checked
against the motion by `lgp.verify.motion`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgp.geometry.scene import Scene
from lgp.geometry.world import World
from lgp.logic.strips import Atom
from lgp.refinement.declaration import Refinement
from lgp.refinement.keyframes import Hand, grasp_residuals, surface
from lgp.refinement.modes import Mode


@dataclass(frozen=True)
class Tolerances:
    """How far geometry may miss a fluent's definition [m, rad]."""

    position: float = 1e-3
    tilt: float = np.deg2rad(1.0)


def rests_on(scene: Scene, frames: dict[str, np.ndarray], obj: str, support: str,
             stack_tol: float, tol: Tolerances = Tolerances()) -> bool:
    """Bottom face on the surface, upright, footprint inside its region (centred on a box)."""
    surf = surface(scene, support)
    frame = np.eye(4) if surf.body is None else frames.get(surf.body, _static(scene, surf.body))
    local = np.linalg.inv(frame) @ frames[obj]
    body = scene.body(obj)
    if abs(local[2, 3] - body.half_height() - surf.height) > tol.position:
        return False
    if local[2, 2] < np.cos(tol.tilt):
        return False
    if surf.body is not None and surf.body in frames:  # stacked: centred on the box below
        return bool(np.linalg.norm(local[:2, 3]) <= stack_tol + 1e-4)
    corners = body.footprint() @ local[:2, :2].T + local[:2, 3]
    lo, hi = np.array(surf.region[:2]) - tol.position, np.array(surf.region[2:]) + tol.position
    return bool((corners >= lo).all() and (corners <= hi).all())


def _static(scene: Scene, name: str) -> np.ndarray:
    return scene.body(name).pose


def grasped(scene: Scene, kind: str, hand: Hand, gripper: np.ndarray, frame: np.ndarray, obj: str,
            tol: Tolerances = Tolerances()) -> bool:
    """The grasp relation of `kind` holds between gripper and object, within tolerance."""
    r_rel = frame[:3, :3].T @ gripper[:3, :3]
    p_rel = frame[:3, :3].T @ (gripper[:3, 3] - frame[:3, 3])
    for _, value, lo, hi in grasp_residuals(kind, r_rel, p_rel, scene.body(obj), hand):
        v = np.asarray(value, dtype=float).ravel()
        if (v < np.asarray(lo) - tol.position).any() or (v > np.asarray(hi) + tol.position).any():
            return False
    return True


def abstraction(world: World, refinement: Refinement, mode: Mode, grippers: dict[str, np.ndarray],
                frames: dict[str, np.ndarray], candidates: set[Atom]) -> set[Atom]:
    """Φ(q) restricted to `candidates`: those of them that hold geometrically."""
    return {a for a in candidates if holds(world, refinement, mode, grippers, frames, a)}


def holds(world: World, refinement: Refinement, mode: Mode, grippers: dict[str, np.ndarray],
          frames: dict[str, np.ndarray], atom: Atom) -> bool:
    """Whether one fluent with a geometric meaning holds (True for fluents without one)."""
    decl = refinement.fluents.get(atom.predicate)
    if decl is None:
        return True
    role = dict(zip(decl.roles, atom.args))
    robot = role.get("robot", next(iter(grippers)))
    if decl.meaning == "handempty":
        return all(r != robot for _, r in mode.held)
    if decl.meaning == "holding":
        b = role["object"]
        if mode.holder(b) != robot:
            return False
        r = world.robots[robot]
        return grasped(world.scene, mode.grasp(b), Hand(r.spec.grasp_depth, r.max_open), grippers[robot], frames[b], b)
    b, s = role["object"], role["support"]
    return not mode.is_held(b) and rests_on(world.scene, frames, b, s, refinement.stack_tolerance)
