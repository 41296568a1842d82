"""The abstraction Φ(q): the fluents that hold geometrically at a keyframe (seed §5).

Computed with numpy, Pinocchio and coal from the keyframe's configuration q and object frames
(4x4, world, [m]) and the claimed mode (which object is held by which robot, and how); the
claim itself is checked against the motion by lgp.verify.motion. The geometry is the
certificate's own (lgp.verify.supports, lgp.verify.grips).
"""

from __future__ import annotations

import numpy as np

from lgp.geometry.world import World
from lgp.logic.strips import Atom
from lgp.modes.declaration import Refinement
from lgp.modes.modes import Mode
from lgp.modes.tolerances import Tolerances
from lgp.verify.grips import grip_problem
from lgp.verify.poser import Poser
from lgp.verify.supports import rests_on


def fluent_problem(world: World, refinement: Refinement, mode: Mode, poser: Poser, q: np.ndarray,
                   frames: dict[str, np.ndarray], atom: Atom, tol: Tolerances) -> str | None:
    """Why one fluent with a geometric meaning does not hold (None: it holds, or has no
    meaning); `poser` is at q."""
    decl = refinement.fluents.get(atom.predicate)
    if decl is None:
        return None
    role = dict(zip(decl.roles, atom.args))
    robot = role.get("robot", next(iter(world.robots)))
    if decl.meaning == "handempty":
        held = [b for b, r in mode.held if r == robot]
        return f"{robot} holds {held[0]}" if held else None
    b = role["object"]
    if decl.meaning == "holding":
        if mode.holder(b) != robot:
            return f"{b} is not held by {robot} in this mode"
        return grip_problem(world, poser, robot, b, frames[b], mode.grasp(b), q, tol)
    if mode.is_held(b):
        return f"{b} is held"
    return rests_on(world.scene, frames | _static(world), b, role["support"], tol)


def _static(world: World) -> dict[str, np.ndarray]:
    return {o.name: o.pose for o in world.scene.obstacles}


def abstraction(world: World, refinement: Refinement, mode: Mode, poser: Poser, q: np.ndarray,
                frames: dict[str, np.ndarray], candidates: set[Atom], tol: Tolerances) -> set[Atom]:
    """Φ(q) restricted to `candidates`: those of them that hold geometrically."""
    return {a for a in candidates
            if fluent_problem(world, refinement, mode, poser, q, frames, a, tol) is None}
