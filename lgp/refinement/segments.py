"""The path program of a long skeleton, solved segment by segment.

With its keyframes held at the keyframe program's solution, the path program falls apart: the
points inside segment j (keyframe j to keyframe j+1, in mode m_j) appear in no row together
with the points of another segment. Its rows are the distance rows of the check points
inside the segment and the approach rows of its points (pre-grasp, post-release, set-down:
each ties one of its points to a keyframe, which is held). So the path program restricted to
fixed keyframes is the sum of one small program per segment, solved here one after the other
(`solve_segments`), each with its own active set of distance rows (lgp.refinement.stage).

Why: the joint path program of a 10-action skeleton has ~1,400 variables and 1,000–2,500
active distance rows; IPOPT took 100–300 iterations at 30–140 ms each on panda_tower4_blocked
and wandered off its keyframes (a grasp row violated by 0.27 after 300 iterations), while a
segment's program has (steps − 1) points. The joint program stays the choice for short
skeletons (fewer than SEGMENTED_ACTIONS actions), where it converges in tens of iterations and
may still move the keyframes to shorten the path.
"""

from __future__ import annotations

import time

import numpy as np

from lgp.geometry.world import World
from lgp.modes.modes import Mode, Switch
from lgp.refinement.layout import Layout
from lgp.refinement.named_rows import NamedRows, no_rows
from lgp.refinement.nlp import NlpResult
from lgp.refinement.options import RefineOptions
from lgp.refinement.program import Candidates, Program, candidates, path_rows
from lgp.refinement.stage import Part, solve_stage

#: skeletons of at least this many actions have their path solved segment by segment. Measured
#: (`lgp solve P --seed S`, seeds 0-3, median time to the first certified solution):
#: panda_tower5 (10 actions) 3.9 s segmented, 54 s as one program; panda_tower3 (6 actions)
#: 2.5 s segmented, 1.1 s as one. Lowered from 8 to 6 when panda_clutter came (`lgp.solve`, budget
#: 60 s, seeds 0-9): its 6-action paths, one program, went through the boxes 1.5 cm around and
#: ground through the rounds (6/10 certified); segmented, 10/10, median 21 s. Over seeds 0-4 of
#: every other bundled problem, medians moved within ±15 % (panda_tower3 1.19 -> 1.29 s)
SEGMENTED_ACTIONS = 6


def segmented(actions: int, steps: int) -> bool:
    """Whether a skeleton's path is solved segment by segment (a segment needs inner points)."""
    return actions >= SEGMENTED_ACTIONS and steps >= 2


def segment_parts(layout: Layout, cands: Candidates) -> list[Part]:
    """Per segment, its inner path points and the candidate rows of its check points
    (strictly between its keyframes: rows at keyframes hold already)."""
    checks = layout.check_points()
    at = np.array([checks[key[2]].index + checks[key[2]].alpha for key in cands.keys], dtype=float)
    parts = []
    for j in range(layout.actions):
        lo, hi = layout.keyframe(j), layout.keyframe(j + 1)
        free = np.zeros(layout.points, dtype=bool)
        free[lo + 1:hi] = True
        parts.append(Part(free, (at > lo) & (at < hi)))
    return parts


def segment_approaches(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                       distance: dict[str, float], axis: dict[str, str]) -> list[NamedRows | None]:
    """Per segment, the approach rows of its inner points (None: none)."""
    return [path_rows(world, layout, modes, switches, distance, axis,
                      range(layout.keyframe(j) + 1, layout.keyframe(j + 1))) for j in range(layout.actions)]


def solve_segments(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                   x0: np.ndarray, options: RefineOptions, hessian: str, deadline: float | None,
                   approach: list[NamedRows | None], window: float,
                   which: list[int] | None = None,
                   fresh: bool = False) -> tuple[Program, NlpResult, int | None]:
    """Solve segments `which` (all by default) in order from x0, each from where the others left
    x (`fresh`: x0 is a warm start, lgp.refinement.stage.solve_stage): the last program, the
    result over the whole path (iterations and times summed, the worst violation) and the
    segment that failed (None if none did; the segments after it are not solved)."""
    t0 = time.perf_counter()
    initial = candidates(world, layout, modes, switches, window)
    parts = segment_parts(layout, initial)
    x, iterations, worst = np.asarray(x0, dtype=float).copy(), 0, (0.0, "")
    history: dict[str, list[float]] = {}
    prog: Program | None = None
    res: NlpResult | None = None
    for j in which if which is not None else range(layout.actions):
        if not parts[j].free.any():
            continue
        prog, res = solve_stage(world, layout, modes, switches, x, options, hessian, deadline, no_rows(),
                                window, approach[j], initial, parts[j], recover=True, fresh=fresh)
        iterations += res.iterations
        worst = max(worst, (res.violation, res.worst))
        x = res.x
        for key, values in res.history.items():
            history.setdefault(key, []).extend(values)
        if not res.success:
            return prog, _total(res, iterations, worst, x, t0, history), j
    if prog is None or res is None:  # nothing to solve: every segment is a single step
        raise ValueError("solve_segments: no segment has an inner point")
    return prog, _total(res, iterations, worst, x, t0, history), None


def _total(last: NlpResult, iterations: int, worst: tuple[float, str], x: np.ndarray, t0: float,
           history: dict[str, list[float]]) -> NlpResult:
    """The path's result from its segments': the last one's status and cost (the cost of the
    whole x: the held points are part of the objective); the segments' IPOPT histories, one
    after the other."""
    return NlpResult(last.success, last.status, iterations, last.cost, worst[0], worst[1] if not last.success
                     else "", time.perf_counter() - t0, x, history)
