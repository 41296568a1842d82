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
    g = np.array(ca.Function("g", [program.x], [program.g])(x)).ravel()
    over = np.maximum(program.lbg - g, g - program.ubg)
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


def _action_of(program: Program, point: float) -> int:
    """The action whose segment holds path point `point` (fractional between points)."""
    return min(max(math.ceil(point / program.layout.steps) - 1, 0), program.layout.actions - 1)
