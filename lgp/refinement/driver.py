"""The refinement of one skeleton (`refine`), each stage an IPOPT solve: the keyframe program
(all keyframes jointly, a lower bound on the path) and the full path warm-started from it,
then the certificate (lgp.verify, which judges and imports nothing from here). Every stage is
a result that can be inspected, never an exception. The tree search (lgp.search) calls the
stages one by one; `refine` needs no search."""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field, replace

import numpy as np

from lgp.errors import InputError
from lgp.logic.skeletons import Skeleton
from lgp.modes.modes import Mode, Switch, fluent_roles
from lgp.modes.trajectory import Trajectory
from lgp.problem import Problem
from lgp.refinement.blame import action_violations
from lgp.refinement.keyframe_stage import KeyframeBound, keyframe_bound
from lgp.refinement.layout import Layout
from lgp.refinement.named_rows import NamedRows
from lgp.refinement.nlp import NlpResult
from lgp.refinement.options import RefineOptions, path_hessian
from lgp.refinement.program import (
    Program,
    path_rows,
)
from lgp.refinement.runs import decode, failure_status, perturbed, skeleton_rng, stopped
from lgp.refinement.segments import segment_approaches, segmented, solve_segments
from lgp.refinement.stage import limits_of, solve_stage
from lgp.resources import LimitHit, active, checkpoint
from lgp.verify.certificate import Certificate, certify

#: check points per step of the repair solve, relative to the scene's
REPAIR_SUBSTEPS = 3
#: densifications of a path that fails only between its check points (lgp.refinement.layout)
REPAIR_ROUNDS = 4
#: a segmented path (lgp.refinement.segments) of fewer actions that ends infeasible is solved
#: again as one program, its keyframes free. Measured on panda_clutter's skeleton (6 actions,
#: seeds 0-5): segmented alone 1/6 certified, its set-downs 1 mm short of their margin
JOINT_AGAIN = 8
#: cuts a densification round adds check points around
MAX_CUTS = 24
#: the most a segment's motion planner may take [s]
HOMOTOPY_TIME = 1.0


def check_start(problem: Problem) -> None:
    """Refuse a start that is not what s_0 says (seed Problem 2): InputError naming the scene."""
    from lgp.verify.certificate import check_start as start_problems

    switches, modes = problem.modes(Skeleton((), (problem.task.init,)))
    world = problem.world
    frames = {b.name: b.pose[None] for b in world.scene.objects}
    traj = Trajectory(np.zeros(1), world.q_start()[None], frames, [0], modes)
    problems = start_problems(world, problem.refinement, traj, problem.task.init, switches,
                              problem.tolerances)
    if problems:
        raise InputError(problem.scene.path, "; ".join(problems), problem.line_of(problems[0]))


def floating_goal(problem: Problem) -> str:
    """Why the goal cannot hold geometrically because a support it names floats ('' if none does):
    a region with no body's top face under it, or a height its body's top face does not have.
    A goal with alternatives floats only when every alternative needs a floating support."""
    whys = [_floating(problem, d.pos) for d in problem.task.goal.disjuncts]
    return "" if any(not why for why in whys) else whys[0]


def _floating(problem: Problem, atoms: frozenset) -> str:
    from lgp.verify.supports import declared, floating

    for atom in sorted(atoms, key=str):
        role = fluent_roles(problem.refinement, atom)
        decl = declared(problem.scene, role.get("support", "")) if role.get("meaning") == "on" else None
        why = floating(problem.scene, decl, problem.tolerances) if decl is not None else None
        if why:
            return f"the goal {atom} can never hold: {why}"
    return ""


def refine(problem: Problem, skeleton: Skeleton, options: RefineOptions | None = None,
           budget_s: float | None = None) -> Solution:
    """Keyframes, then path, then certificate, for one skeleton, within `budget_s` [s] (the
    options' `budget_s` if they have one, as lgp.SolveOptions do; else 60 s)."""
    options = options or RefineOptions()
    budget = budget_s if budget_s is not None else float(getattr(options, "budget_s", 60.0))
    check_start(problem)
    return refine_within(problem, skeleton, options, time.perf_counter() + budget)


def refine_within(problem: Problem, skeleton: Skeleton, options: RefineOptions, deadline: float) -> Solution:
    """`refine` until time.perf_counter() passes `deadline`, the start not checked again."""
    with active(limits_of(options, deadline)):
        bound = keyframe_bound(problem, skeleton, options, deadline=deadline)
        if not bound.feasible:
            return failed_keyframes(bound)
        return refined_path(problem, bound, options, deadline)


@dataclass
class Solution:
    """One refined skeleton. `status`: solved (certified), infeasible (no trajectory found;
    `failed_action` = index of the action whose constraints are violated most), uncertified
    (IPOPT converged but the certificate fails), budget (time ran out)."""

    skeleton: Skeleton
    status: str
    cost: float = float("nan")
    reason: str = ""
    trajectory: Trajectory | None = None
    certificate: Certificate | None = None
    stages: dict[str, NlpResult] = field(default_factory=dict)
    times: dict[str, float] = field(default_factory=dict)
    failed_action: int | None = None

    @property
    def action_cost(self) -> float:
        """Σ of the skeleton's action costs (:action-costs; 0 without); `cost` is the path's alone."""
        return self.skeleton.action_cost

    def __repr__(self) -> str:
        cost = "" if self.status != "solved" else f", cost={self.cost:.4g}"
        return f"Solution({str(self.skeleton)!r}, status={self.status!r}{cost})"


def refined_path(problem: Problem, bound: KeyframeBound, options: RefineOptions,
                 deadline: float | None = None) -> Solution:
    """The path of feasible keyframes; if it fails, the paths of other keyframe solutions,
    from random restarts (`options.restarts` of them), until one is certified or time runs out."""
    sol = path_solution(problem, bound, options, deadline)
    tried = options.keyframe_attempts
    for _ in range(options.restarts):
        out_of_time = deadline is not None and time.perf_counter() >= deadline
        if sol.status in ("solved", "budget", "capped") or out_of_time:
            break
        other = keyframe_bound(problem, bound.skeleton, options, deadline=deadline,
                               attempts=range(tried, tried + 1))
        tried += 1
        if other.feasible and np.abs(other.q - bound.q).max() > 1e-3:
            alt = path_solution(problem, other, options, deadline)
            sol = alt if alt.status == "solved" else sol
    return sol


def path_solution(problem: Problem, bound: KeyframeBound, options: RefineOptions,
                  deadline: float | None = None) -> Solution:
    """`_path_solution`, or a Solution saying which limit stopped it."""
    try:
        return _path_solution(problem, bound, options, deadline)
    except LimitHit as hit:
        status = "budget" if hit.kind == "budget" else "capped"
        why = "budget spent" if hit.kind == "budget" else "memory cap reached"
        return Solution(bound.skeleton, status, reason=f"{why} in {hit.where} of the path",
                        stages={"keyframes": bound.result}, times={"keyframes_s": bound.time_s})


def _path_solution(problem: Problem, bound: KeyframeBound, options: RefineOptions,
                   deadline: float | None = None) -> Solution:
    """The full path warm-started from feasible keyframes, then its certificate. A path whose
    only fault is a collision between its check points (a corner cut) is densified until it
    is certified, the rounds or the time run out, a round cuts as deep (within 10 %) at no new
    place as the one before, or a round fails to solve: first with `REPAIR_SUBSTEPS` times the
    check points per step, each round with check points added where the certificate found the
    cut (and around it), each round warm-started from the last (the
    first, if it fails from the path that cut through, from the path's own warm start).
    A joint program (a short skeleton: its keyframes free) that ends infeasible, or whose first
    densification does, is solved again segment by segment with its keyframes held at the
    keyframe program's solution: measured on a Panda putting a box behind a shelf's lip, the
    joint program slid the placed box off the board (`inside` violated by 4 cm) and stopped
    there, on seeds 1 and 3 of 0-5; held, 4 of seeds 0-5 were certified, against 2."""
    checkpoint("the path's warm start")
    skeleton = bound.skeleton
    sol = Solution(skeleton, "infeasible", stages={"keyframes": bound.result},
                   times={"keyframes_s": bound.time_s})
    t1 = time.perf_counter()
    world, opts = problem.world, problem.scene.options
    start = _interpolate(bound.q, opts.steps)
    if options.homotopy == "auto":
        start = homotopy_start(problem, bound, start, options.seed, deadline)
    layout = Layout(len(skeleton), opts.steps, opts.substeps, approach_checks(len(skeleton), opts.steps))
    x0 = perturbed(world, start, skeleton_rng(skeleton, options.seed + 1))
    if segmented(layout.actions, layout.steps):  # the keyframes are held: exactly the keyframe program's
        rows, x0 = _keyframes_held(problem, bound, layout, x0)
    else:
        rows = _path_rows(problem, bound, layout, held=False)
    sol = _path(problem, sol, layout, x0, options, deadline, t1, "path", rows)
    stage = "path"
    if sol.status == "infeasible" and rows.segments is None and "path" in sol.stages:
        # the joint program left the keyframes' basin: segment by segment with them held
        rows, x0 = _keyframes_held(problem, bound, layout, x0)
        sol, stage = _path(problem, replace(sol, stages=dict(sol.stages)), layout, x0, options, deadline, t1,
                           "path_held", rows), "path_held"
    elif sol.status == "infeasible" and len(skeleton) < JOINT_AGAIN and "path" in sol.stages:
        # held keyframes the path cannot leave (a set-down 1 mm short of its margin): one
        # program from where the segments got to, its keyframes free
        rows, x0 = _path_rows(problem, bound, layout, held=False), sol.stages["path"].x
        sol, stage = _path(problem, replace(sol, stages=dict(sol.stages)), layout, x0, options, deadline, t1,
                           "path_joint", rows), "path_joint"
    before: tuple[float, tuple[float, ...]] = (np.inf, ())
    joint = rows.segments is None
    for r in range(REPAIR_ROUNDS):
        cuts = _corner_cuts(sol)
        depth = sol.certificate.failures()[0].depth if cuts else 0.0  # type: ignore[union-attr]
        if not cuts or (depth > 0.9 * before[0] and set(cuts) <= set(before[1])) or \
                (deadline is not None and time.perf_counter() >= deadline):
            break  # certified, failing otherwise, no deeper insight than the round before, or out of time
        before = (depth, cuts)
        if r == 0:  # measured: the cuts' own points too take gantry_tight from 2 rounds to 1 (708 -> 496 ms)
            layout = replace(layout, substeps=(opts.substeps + 1) * REPAIR_SUBSTEPS - 1)
            if joint:  # the cut segments alone, the keyframes held where the joint program put them
                rows = _path_rows(problem, bound, layout, held=True)
        layout = replace(layout, extra=tuple(sorted(set(layout.extra) | _around(cuts, layout))))
        x, stage = sol.stages[stage].x, "path_dense" if r == 0 else f"path_dense_{r + 1}"
        which = sorted({min(int(t // opts.steps), len(skeleton) - 1) for t in cuts})  # the segments cut
        repaired = _path(problem, replace(sol, stages=dict(sol.stages)), layout, x, options, deadline, t1,
                         stage, rows, which)
        if repaired.status == "infeasible" and r == 0:
            # stuck where it cut through: from the warm start instead, with the keyframes held
            stage = "path_dense_from_start"
            if joint:
                rows, x0 = _keyframes_held(problem, bound, layout, x0)
                which = list(range(len(skeleton)))
            x_from = _restarted(x, x0, which, opts.steps, world.nq)
            repaired = _path(problem, replace(sol, stages=dict(sol.stages)), layout, x_from, options,
                             deadline, t1, stage, rows, which)
        if repaired.status not in ("solved", "uncertified"):
            break
        sol = repaired
    return sol


def _restarted(x: np.ndarray, x0: np.ndarray, which: list[int], steps: int, nq: int) -> np.ndarray:
    """x with segments `which` back at the warm start x0 (the other segments keep their solution)."""
    out: np.ndarray = x.copy()
    for j in which:
        span = slice(j * steps * nq, ((j + 1) * steps + 1) * nq)
        out[span] = x0[span]
    return out


def homotopy_start(problem: Problem, bound: KeyframeBound, start: np.ndarray, seed: int,
                   deadline: float | None) -> np.ndarray:
    """The straight warm start with every segment whose straight line collides replaced by a
    collision-free path from OMPL (lgp.refinement.homotopy), where one is found in time."""
    from lgp.refinement.contacts import hand_near
    from lgp.refinement.homotopy import plan_segment, segment_collides

    world, steps, margin = problem.world, problem.scene.options.steps, problem.scene.options.margin
    switches, modes = problem.modes(bound.skeleton)
    out: np.ndarray = start.reshape(-1, world.nq).copy()
    for j in range(len(bound.skeleton)):
        checkpoint("the path's warm start")
        frames = {b: f[j] for b, f in bound.frames.items()}
        skip = hand_near(switches, modes, j, True, True)
        q_a, q_b = bound.q[j], bound.q[j + 1]
        if not segment_collides(world, modes[j], frames, q_a, q_b, steps, margin, skip):
            continue
        left = HOMOTOPY_TIME if deadline is None else min(HOMOTOPY_TIME, deadline - time.perf_counter())
        path = plan_segment(world, modes[j], frames, q_a, q_b, steps, margin=margin, seed=seed + j,
                            time_s=left, skip=skip) if left > 0 else None
        if path is not None:
            out[j * steps:(j + 1) * steps + 1] = path
    return out.ravel()


#: the path stages solved from a warm start (the others start from a solution)
FROM_WARM_START = ("path", "path_held", "path_joint", "path_dense_from_start")
#: where [fraction of a step] more check points sit on the step into a pre-grasp point and the
#: step out of a post-release point: the hand comes closest to the object there, often from far
#: (measured: under panda_ceiling's low slab the hand swooped from 33 cm to 1.5 cm above b1 in
#: one step and cut its corner between the check points)
APPROACH_CHECKS = (0.625, 0.75, 0.875)


def approach_checks(actions: int, steps: int) -> tuple[float, ...]:
    """Extra check points on the second-to-last step before every keyframe and the second step
    after it (the steps next to the approach and retreat steps)."""
    if steps < 3:
        return ()
    out = []
    for k in range(actions + 1):
        key = k * steps
        out += [key - 2 + f for f in APPROACH_CHECKS if k > 0]
        out += [key + 2 - f for f in APPROACH_CHECKS if k < actions]
    return tuple(sorted(out))


def _corner_cuts(sol: Solution) -> tuple[float, ...]:
    """Where [path points] an uncertified path fails only by collisions between its check points."""
    cert = sol.certificate
    if sol.status != "uncertified" or cert is None or [c.name for c in cert.failures()] != ["collisions"]:
        return ()
    return cert.failures()[0].at


def _around(cuts: tuple[float, ...], layout: Layout) -> set[float]:
    """Check points at the cuts (at most MAX_CUTS of them, spread along the path: one per
    quarter of the check spacing) and half the check spacing either side of each."""
    h = 0.5 / (layout.substeps + 1)
    cells = sorted({round(t / (h / 2)) * (h / 2) for t in cuts})
    if len(cells) > MAX_CUTS:
        cells = [cells[int(i)] for i in np.linspace(0, len(cells) - 1, MAX_CUTS)]
    return {round(t + d, 4) for t in cells for d in (-h, 0.0, h)}


@dataclass(frozen=True)
class PathRows:
    """The rows of a path program besides its distance rows: the skeleton's named rows and the
    approach rows of the whole path (one joint program), or, for a path solved segment by
    segment with its keyframes held (lgp.refinement.segments), each segment's approach rows.
    The approach rows take path points only: the same for every densified layout."""

    named: NamedRows | None
    approach: NamedRows | None
    segments: list[NamedRows | None] | None = None


def _path_rows(problem: Problem, bound: KeyframeBound, layout: Layout, held: bool) -> PathRows:
    """The path program's rows: segment by segment with the keyframes held (`held`), else one
    joint program."""
    checkpoint("the approach rows")
    switches, modes = problem.modes(bound.skeleton)
    args = (problem.world, layout, modes, switches, dict(problem.refinement.approach),
            dict(problem.refinement.approach_axis))
    if held:
        return PathRows(bound.named, None, segment_approaches(*args))
    return PathRows(bound.named, path_rows(*args))


def _keyframes_held(problem: Problem, bound: KeyframeBound, layout: Layout,
                    x0: np.ndarray) -> tuple[PathRows, np.ndarray]:
    """The rows of the path solved segment by segment, and x0 with its keyframes set to exactly
    the keyframe program's solution (which they are held at)."""
    x = np.array(x0, dtype=float)
    x.reshape(layout.points, problem.world.nq)[layout.keyframes()] = bound.q
    return _path_rows(problem, bound, layout, held=True), x


def _path(problem: Problem, sol: Solution, layout: Layout, x0: np.ndarray, options: RefineOptions,
          deadline: float | None, t1: float, stage: str, rows: PathRows,
          which: list[int] | None = None) -> Solution:
    """Solve the path program from x0 into `sol` (its stage `stage`), then certify it; a path
    solved segment by segment solves only segments `which` (all by default)."""
    switches, modes, nq = *problem.modes(sol.skeleton), problem.world.nq
    failed: int | None = None
    fresh = stage in FROM_WARM_START  # x0 is a warm start, not a solution (lgp.refinement.stage)
    try:
        if rows.segments is None:
            hessian = path_hessian(options.path_hessian, layout.points * nq)
            prog, path = solve_stage(problem.world, layout, modes, switches, x0, options, hessian, deadline,
                                     rows.named, options.path_window, rows.approach, recover=True,
                                     fresh=fresh)
        else:
            hessian = path_hessian(options.path_hessian, (layout.steps - 1) * nq)
            prog, path, failed = solve_segments(problem.world, layout, modes, switches, x0, options, hessian,
                                                deadline, rows.segments, options.path_window, which, fresh)
    except LimitHit as hit:
        sol.stages[stage] = stopped(hit, x0)
        sol.status = failure_status(sol.stages[stage])
        spent = "budget spent" if hit.kind == "budget" else "memory cap reached"
        sol.reason = f"{spent} before the {stage} program"
        return sol
    sol.stages[stage] = path
    sol.times["path_s"] = time.perf_counter() - t1
    if not path.success:
        sol.status = failure_status(path)
        sol.reason = f"{stage} infeasible ({path.status}); worst: {path.worst} by {path.violation:.3g}"
        if sol.status != "infeasible":
            spent = "budget spent" if sol.status == "budget" else "memory cap reached"
            sol.reason = f"{spent} in the {stage} program"
            return sol
        sol.failed_action = failed if rows.segments is not None else \
            int(np.argmax(action_violations(prog, path.x))) if len(sol.skeleton) else None
        return sol
    return _certified(problem, sol, prog, path, modes, switches, time.perf_counter())


def failed_keyframes(bound: KeyframeBound, reason: str | None = None) -> Solution:
    """The Solution of a skeleton whose keyframe program failed."""
    return Solution(bound.skeleton, failure_status(bound.result), reason=reason or bound.reason(),
                    stages={"keyframes": bound.result}, times={"keyframes_s": bound.time_s},
                    failed_action=bound.blame)


def _certified(problem: Problem, sol: Solution, prog: Program, res: NlpResult, modes: list[Mode],
               switches: list[Switch | None], t0: float) -> Solution:
    sol.trajectory = decode(prog, res.x, modes)
    goal = problem.task.goal  # a disjunctive goal: the certificate checks the disjunct the skeleton claims
    claimed = sol.skeleton.goal_met(goal) if goal.alternatives else None
    sol.certificate = certify(problem.world, problem.refinement, sol.trajectory, list(sol.skeleton.states),
                              switches, problem.tolerances, goal=claimed)
    sol.cost = res.cost
    sol.status = "solved" if sol.certificate.ok else "uncertified"
    sol.reason = "" if sol.certificate.ok else "certificate " + sol.certificate.summary()
    sol.times["certificate_s"] = time.perf_counter() - t0
    return sol


def _interpolate(keys: np.ndarray, steps: int) -> np.ndarray:
    """Straight lines in joint space between consecutive keyframes, `steps` per segment."""
    pts = [keys[0]]
    for a, b in itertools.pairwise(keys):
        pts += [a + (b - a) * s / steps for s in range(1, steps + 1)]
    return np.concatenate(pts)
