"""The abstraction Φ(q): the fluents that hold geometrically at a keyframe (seed §5).

Computed with numpy, Pinocchio and coal from the keyframe's configuration q and object frames
(4x4, world, [m]) and the claimed mode (which object is held by which robot, and how); the
claim itself is checked against the motion by lgp.verify.motion. `at(r, c)` holds when robot
r's joints equal the scene's configuration c within the configuration tolerance (max-norm).
The geometry is the certificate's own (lgp.verify.supports, lgp.verify.grips).
"""

from __future__ import annotations

import numpy as np

from lgp.geometry.world import World
from lgp.logic.strips import Atom, Condition, State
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
    if decl.meaning == "at":
        return configuration_problem(world, robot, role["configuration"], q, tol)
    if decl.meaning == "handempty":
        held = [b for b, r in mode.held if r == robot]
        return f"{robot} holds {held[0]}" if held else None
    b = role["object"]
    if decl.meaning == "holding":
        if mode.holder(b) != robot:
            return f"{b} is not held by {robot} in this mode"
        return grip_problem(world, poser, robot, b, frames[b], mode.grasp(b), q, tol, refinement.grasps)
    if mode.is_held(b):
        return f"{b} is held"
    return rests_on(world.scene, frames | _static(world), b, role["support"], tol)


def configuration_problem(world: World, robot: str, conf: str, q: np.ndarray,
                          tol: Tolerances) -> str | None:
    """Why robot `robot` is not at the scene's configuration `conf` at q (None: it is): the
    max-norm of its joints' differences exceeds the configuration tolerance."""
    known = world.scene.configurations.get(robot, {})
    if conf not in known:
        return f"{robot} has no configuration {conf} in the scene"
    off = np.abs(np.asarray(q, dtype=float)[world.q_slices[robot]] - np.asarray(known[conf], dtype=float))
    j = int(np.argmax(off))
    if off[j] <= tol.configuration:
        return None
    joint = world.robots[robot].joint_names()[j]
    return (f"{joint} is {q[world.q_slices[robot]][j]:.6g}, {conf} has {known[conf][j]:.6g}: "
            f"{off[j]:.3g} off, more than the configuration tolerance {tol.configuration:g}")


def _static(world: World) -> dict[str, np.ndarray]:
    return {o.name: o.pose for o in world.scene.obstacles}


def abstraction(world: World, refinement: Refinement, mode: Mode, poser: Poser, q: np.ndarray,
                frames: dict[str, np.ndarray], candidates: set[Atom], tol: Tolerances) -> set[Atom]:
    """Φ(q) restricted to `candidates`: those of them that hold geometrically."""
    return {a for a in candidates
            if fluent_problem(world, refinement, mode, poser, q, frames, a, tol) is None}


def goal_problem(world: World, refinement: Refinement, mode: Mode, poser: Poser, q: np.ndarray,
                 frames: dict[str, np.ndarray], goal: Condition, s_T: State, tol: Tolerances) -> str | None:
    """Why the goal disjunct a skeleton claims does not hold at its last keyframe (None: it
    holds): not symbolically in s_T, a positive atom with a geometric meaning not in Φ(q_T), or
    a negative one in it (the certificate checks the disjunct claimed, not whichever holds);
    `poser` is at q = q_T."""
    if not goal.satisfied(s_T):
        return f"the claimed goal {goal.pddl()} does not hold in s_T"
    for atom in sorted(goal.pos):
        why = fluent_problem(world, refinement, mode, poser, q, frames, atom, tol)
        if why is not None:
            return f"{atom} not true geometrically: {why}"
    for atom in sorted(goal.neg):
        if atom.predicate in refinement.fluents and \
                fluent_problem(world, refinement, mode, poser, q, frames, atom, tol) is None:
            return f"{atom} must be false but holds geometrically"
    return None
