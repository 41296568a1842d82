"""Which action of a skeleton a failed program blames: the one whose rows are violated most.

Row blocks are named `k{k}.{action}.{row}` after keyframe k (action k − 1, zero-based);
distance rows belong to the action whose segment holds their check point (a keyframe's to
the action ending there). Rows the active set left out count too.
"""

from __future__ import annotations

import math
import re

import casadi as ca
import numpy as np

from lgp.refinement.program import Program

_KEYFRAME = re.compile(r"^k(\d+)\.")


def action_violations(program: Program, x: np.ndarray) -> np.ndarray:
    """Largest bound violation [m or rad] among the rows of each action at x (≥ 0)."""
    actions = program.layout.actions
    out = np.zeros(actions)
    over = _over(program, x)
    for b in program.blocks:
        m = _KEYFRAME.match(b.name)
        if m and b.size and 1 <= int(m.group(1)) <= actions:
            k = int(m.group(1)) - 1
            out[k] = max(out[k], float(over[b.start:b.start + b.size].max()))
    cands = program.candidates
    if cands is not None and cands.margins.size:
        short = cands.margins - cands.distances(x)
        checks = program.layout.check_points()
        for (_, _, c), v in zip(cands.keys, short):
            k = _action_of(program, checks[c].index + checks[c].alpha)
            out[k] = max(out[k], float(v))
    return np.maximum(out, 0.0)


def _over(program: Program, x: np.ndarray) -> np.ndarray:
    """How far [m or rad] each row of the program lies outside its bounds at x (≤ 0 inside)."""
    g = np.array(ca.Function("g", [program.x], [program.g])(x)).ravel()
    over: np.ndarray = np.maximum(program.lbg - g, g - program.ubg)
    return over


def _action_of(program: Program, point: float) -> int:
    """The action whose segment holds path point `point` (fractional between points)."""
    return min(max(math.ceil(point / program.layout.steps) - 1, 0), program.layout.actions - 1)


#: a row violated by more than this [m or rad] counts as part of a refutation
CONFLICT_VIOLATION = 1e-3


#: rows of a placement: violated, the object could not be put where it must rest
PLACEMENT_ROWS = ("on_surface", "upright", "inside", "centred")


#: the grasp rows of a keyframe (lgp.refinement.keyframes.grasp_residuals)
GRASP_ROWS = ("grasp_point", "grasp_down", "grasp_at", "grasp_faces", "grasp_level", "grasp_face")


def collision_context(program: Program, x: np.ndarray) -> frozenset[str] | None:
    """The bodies a failed keyframe program's last action collides with, when its object's
    placement or its hand's way onto the object is all it fails on: every row violated at the
    last keyframe is a placement row or a distance row between objects, obstacles and the hand
    that releases or grasps there (no other robot link: then the robot's configuration, which
    other prefixes change, is part of the cause), or, for a grasp, a grasp row (the hand could
    not get onto its object: the caller names everything around it as the context, not what
    was hit, lgp.refinement.grasp_sides.around_grasp). None otherwise; the empty set if nothing
    collides (the object hovers over what is in the way, or the hand over its object)."""
    last, sw = program.layout.actions, program.switches[-1]
    over = _over(program, x)
    allowed = PLACEMENT_ROWS + (GRASP_ROWS if sw is not None and sw.kind == "grasp" else ())
    for b in program.blocks:
        m = _KEYFRAME.match(b.name)
        if not (m and int(m.group(1)) == last and b.size) or b.name.rsplit(".", 1)[-1] in allowed:
            continue
        if over[b.start:b.start + b.size].max() > CONFLICT_VIOLATION:
            return None
    cands, out = program.candidates, set()
    if cands is None or not cands.margins.size:
        return frozenset()
    hand = set().union(*(cands.world.hand(r) for r in (sw.leaver, sw.taker) if r is not None)) \
        if sw is not None else set()
    short = cands.margins - cands.distances(x)
    checks = program.layout.check_points()
    for (a, b, c), v in zip(cands.keys, short):
        if v <= CONFLICT_VIOLATION or checks[c].index != program.layout.keyframe(last):
            continue
        if (a[0] == "link" and a not in hand) or b[0] == "link":  # the releasing hand is where its object is
            return None
        out |= {r[1] for r in (a, b) if r[0] != "link"}
    return frozenset(out)


def grasp_violated(program: Program, x: np.ndarray, keyframe: int) -> bool:
    """Whether a grasp row of `keyframe` is violated at x (by more than CONFLICT_VIOLATION)."""
    over = _over(program, x)
    for b in program.blocks:
        m = _KEYFRAME.match(b.name)
        if m and int(m.group(1)) == keyframe and b.size and b.name.rsplit(".", 1)[-1] in GRASP_ROWS and \
                over[b.start:b.start + b.size].max() > CONFLICT_VIOLATION:
            return True
    return False


def violated_bodies(program: Program, x: np.ndarray, keyframe: int) -> set:
    """The bodies (("link", robot, i), ("object", name), ("obstacle", name)) of the distance
    rows violated at `keyframe` (by more than CONFLICT_VIOLATION) at x."""
    cands = program.candidates
    if cands is None or not cands.margins.size:
        return set()
    short = cands.margins - cands.distances(x)
    checks, point = program.layout.check_points(), program.layout.keyframe(keyframe)
    return {r for (a, b, c), v in zip(cands.keys, short)
            if v > CONFLICT_VIOLATION and checks[c].index == point for r in (a, b)}
