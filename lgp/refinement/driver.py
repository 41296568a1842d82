"""The refinement of one skeleton (`refine`), each stage an IPOPT solve: the keyframe program
(all keyframes jointly, a lower bound on the path) and the full path warm-started from it,
then the certificate (lgp.verify, which judges and imports nothing from here). Every stage is
a result that can be inspected, never an exception. The tree search (lgp.search) calls the
stages one by one; `refine` needs no search."""

from __future__ import annotations

import itertools
import time
import zlib
from dataclasses import dataclass, field, replace

import numpy as np

from lgp.errors import InputError
from lgp.geometry.world import World
from lgp.logic.skeletons import Skeleton
from lgp.modes.modes import Mode, Switch, fluent_roles
from lgp.modes.trajectory import Trajectory
from lgp.problem import Problem
from lgp.refinement.arm_branches import branch_starts, joint_box
from lgp.refinement.blame import (
    CONFLICT_VIOLATION,
    action_violations,
    collision_context,
    grasp_violated,
    violated_bodies,
)
from lgp.refinement.grasp_sides import Hold, around_grasp, hold_at, side_starts
from lgp.refinement.layout import Layout
from lgp.refinement.named_rows import NamedRows
from lgp.refinement.nlp import MEMORY_CAP, NlpResult
from lgp.refinement.options import RefineOptions, path_hessian
from lgp.refinement.placements import placement_starts, release_starts
from lgp.refinement.program import (
    ACTIVE_WINDOW,
    Program,
    path_rows,
    skeleton_rows,
)
from lgp.refinement.segments import segment_approaches, segmented, solve_segments
from lgp.refinement.stage import FALLBACK_HESSIAN, limits_of, solve_stage
from lgp.resources import LimitHit, active, check, checkpoint
from lgp.verify.certificate import Certificate, certify

#: IPOPT statuses that mean the time ran out, not that the program is infeasible
OUT_OF_TIME = ("Maximum_WallTime_Exceeded", "Maximum_CpuTime_Exceeded")
#: statuses of a run a limit stopped (time or memory): its infeasibility says nothing
STOPPED = OUT_OF_TIME + (MEMORY_CAP,)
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
#: noise [rad or m] on warm starts, and on a failed keyframe program's retries (measured on
#: tower-5's keyframes: from 0.01 again, 2 of 3 retries stay in the infeasible basin; from 0.1, none)
WARM_NOISE, RETRY_NOISE = 0.01, 0.1
#: the attempt number (skeleton_rng) whose noise draws the IK starts of other arm branches
BRANCH_ATTEMPT = 1000
#: IPOPT iterations of a keyframe run from another side of a grasp or another arm branch: a start
#: in the right basin converges fast (measured: panda_clutter's pick of t from its free side in
#: 12, planar2r_elbow's elbow-left pick in 5); on panda_ceiling, whose refutations all got
#: them, 8 failed runs of up to 150 iterations cost 4.2 s of 12.9
OTHER_START_ITER = 40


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


def failure_status(result: NlpResult) -> str:
    """What a failed stage makes of its skeleton: budget if the time ran out, capped if the
    memory did, else infeasible."""
    if result.status in OUT_OF_TIME:
        return "budget"
    return "capped" if result.status == MEMORY_CAP else "infeasible"


def stopped(hit: LimitHit, x: np.ndarray) -> NlpResult:
    """The result of a stage that a limit stopped before IPOPT ran."""
    status = MEMORY_CAP if hit.kind == "memory" else OUT_OF_TIME[0]
    return NlpResult(False, status, 0, float("nan"), float("inf"), "", 0.0, x)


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


@dataclass
class KeyframeBound:
    """The keyframe program of a skeleton (or prefix): feasible or not, its keyframe joint
    values q (T+1, nq), and which action it blames when infeasible."""

    skeleton: Skeleton
    result: NlpResult
    q: np.ndarray
    time_s: float
    blame: int | None = None
    named: NamedRows | None = field(default=None, repr=False)  # the skeleton's, for its path
    #: the objects at the keyframes (T+1, 4, 4)
    frames: dict[str, np.ndarray] = field(default_factory=dict, repr=False)
    #: infeasible: the bodies its last action collides with, if only that
    context: frozenset[str] | None = None

    @property
    def feasible(self) -> bool:
        return self.result.success

    @property
    def out_of_time(self) -> bool:
        return self.result.status in OUT_OF_TIME

    @property
    def stopped(self) -> bool:
        """A limit stopped it (time or memory): its infeasibility says nothing."""
        return self.result.status in STOPPED

    def reason(self) -> str:
        r = self.result
        if self.out_of_time:
            return "budget spent in the keyframe program"
        if r.status == MEMORY_CAP:
            return "memory cap reached in the keyframe program"
        at = "" if self.blame is None else \
            f" at action {self.blame + 1} ({self.skeleton.actions[self.blame]})"
        return f"keyframes infeasible{at} ({r.status}); worst: {r.worst} by {r.violation:.3g}"


def skeleton_rng(skeleton: Skeleton, seed: int, attempt: int = 0) -> np.random.Generator:
    """Noise that depends on the seed and the skeleton only, not on the search order."""
    key = [seed, zlib.crc32(str(skeleton).encode())]
    return np.random.default_rng(key + [attempt] if attempt else key)


def keyframe_bound(problem: Problem, skeleton: Skeleton, options: RefineOptions,
                   q0: np.ndarray | None = None, deadline: float | None = None,
                   attempts: range | None = None) -> KeyframeBound:
    """Solve the keyframe program, warm-started from q0 (T+1, nq) or the start pose. IPOPT's
    "infeasible" is a local verdict: a program that fails is solved again from larger noise
    (RETRY_NOISE) with the limited-memory Hessian (lgp.refinement.stage.FALLBACK_HESSIAN;
    `options.keyframe_attempts` in all) before it counts as infeasible, and, where the action
    it blames fails at its hand (a grasp row, a distance of a hand link), from the other sides
    of that grasp (lgp.refinement.grasp_sides), where another link of the arm collides, from
    other branches of the arm (lgp.refinement.arm_branches). Attempts numbered from
    `options.keyframe_attempts` on (`attempts`) start from random configurations in the joint
    box instead (`_restart`): other basins, for when a path fails."""
    t0 = time.perf_counter()
    world = problem.world
    switches, modes = problem.modes(skeleton)
    layout = Layout(len(skeleton), 1, 0)
    q0 = np.tile(world.q_start(), (layout.points, 1)) if q0 is None else q0
    try:
        check(limits_of(options, deadline), "the keyframe program")
        named = skeleton_rows(world, modes, switches)
    except LimitHit as hit:
        return KeyframeBound(skeleton, stopped(hit, q0.ravel()), q0, time.perf_counter() - t0)
    run = _KeyframeRuns(problem, skeleton, options, deadline, named)
    for attempt in attempts or range(max(1, options.keyframe_attempts)):
        rng = skeleton_rng(skeleton, options.seed, attempt)
        x0 = _restart(world, q0.ravel(), rng) if attempt >= options.keyframe_attempts else \
            _perturbed(world, q0.ravel(), rng, RETRY_NOISE if attempt else WARM_NOISE)
        retry = 0 < attempt < options.keyframe_attempts
        if run.attempt(x0, FALLBACK_HESSIAN if retry else options.keyframe_hessian):
            break
    blamed = run.failed_alone() if attempts is None else None
    for x0 in run.other_starts(blamed) if blamed is not None else []:
        if run.attempt(x0, options.keyframe_hessian, other=True):
            break
    return run.bound(q0, t0)


class _KeyframeRuns:
    """The IPOPT runs of one keyframe program and the best of them: the first feasible one, or
    of infeasible ones the nearest to feasible (it tells what to blame)."""

    def __init__(self, problem: Problem, skeleton: Skeleton, options: RefineOptions,
                 deadline: float | None, named: NamedRows) -> None:
        self.problem, self.skeleton, self.options, self.deadline, self.named = \
            problem, skeleton, options, deadline, named
        self.switches, self.modes = problem.modes(skeleton)
        self.layout = Layout(len(skeleton), 1, 0)
        self.best: tuple[Program, NlpResult] | None = None
        self.hit: LimitHit | None = None
        self.stopped_at = np.zeros(0)  # the start of the run a limit stopped
        self._blamed: tuple[NlpResult, int] | None = None  # `_blame` of that run

    def attempt(self, x0: np.ndarray, hessian: str, other: bool = False) -> bool:
        """Solve from x0; True if the runs are settled (feasible, stopped by a limit, a
        structural refusal, or out of time). `other`: x0 is another side or branch
        (`other_starts`): the run stops at OTHER_START_ITER iterations and replaces the best
        only if it succeeds, so that a failure blames what the program's own starts found."""
        nlp = self.options.nlp
        options = replace(self.options, nlp=replace(nlp, max_iter=min(OTHER_START_ITER, nlp.max_iter))) \
            if other else self.options
        try:
            prog, res = solve_stage(self.problem.world, self.layout, self.modes, self.switches, x0,
                                    options, hessian, self.deadline, self.named, ACTIVE_WINDOW)
        except LimitHit as hit:
            self.hit = hit
            self.stopped_at = x0
            if self.best is not None:
                self.best = (self.best[0], stopped(hit, self.best[1].x))
            return True
        if self.best is None or res.success or res.status in STOPPED or \
                (not other and res.violation < self.best[1].violation):
            self.best = (prog, res)
        settled = res.success or res.status in STOPPED or res.status.startswith("structurally")
        return settled or (self.deadline is not None and time.perf_counter() >= self.deadline)

    def failed_alone(self) -> int | None:
        """The keyframe the runs blame if they failed on their own (no limit, no structural
        refusal), else None."""
        if self.best is None or self.hit is not None or not len(self.skeleton):
            return None
        res = self.best[1]
        if res.success or res.status in STOPPED or res.status.startswith("structurally"):
            return None
        return self._blame() + 1

    def _blame(self) -> int:
        """The action the best (failed) run violates most, evaluated once per best run."""
        assert self.best is not None
        prog, res = self.best
        if self._blamed is None or self._blamed[0] is not res:
            self._blamed = (res, int(np.argmax(action_violations(prog, res.x))))
        return self._blamed[1]

    def other_starts(self, k: int) -> list[np.ndarray]:
        """Starts from the best run, blamed at keyframe k: its grasp turned to its other sides
        where it fails at the hand (lgp.refinement.grasp_sides), objects the skeleton put down
        in the way put down further off (lgp.refinement.placements), the arm in other branches
        where another link of the robot collides (lgp.refinement.arm_branches)."""
        assert self.best is not None
        prog, res = self.best
        world, q = self.problem.world, prog.q_of(res.x)
        hold = hold_at(self.switches, self.modes, k)
        bodies = violated_bodies(prog, res.x, k)
        links = {b for b in bodies if b[0] == "link"}
        out = []
        if hold is not None and (grasp_violated(prog, res.x, k) or links & world.hand(hold.robot)):
            out += side_starts(world, hold, q, decode(prog, res.x, self.modes).frames)
        for start in [q] + out:  # from the failed run and from each other side: what is in the way there
            out += self._put_further(prog, start, k, hold)
        arms = sorted({link[1] for link in links if link not in world.hand(link[1])})
        rng = skeleton_rng(self.skeleton, self.options.seed, BRANCH_ATTEMPT)
        for robot in arms:
            out += branch_starts(world, robot, q, k, rng)
        if not out:
            return []
        bar = max(_depth_at(prog, res.x, k), CONFLICT_VIOLATION)  # the failed run's depth there
        return [start.ravel() for start in out if _depth_at(prog, start.ravel(), k) < bar]

    def _put_further(self, prog: Program, q: np.ndarray, k: int, hold: Hold | None) -> list[np.ndarray]:
        """Starts from keyframes q with the objects the skeleton put down that collide at
        keyframe k (but the one held there) put down further off, and, if k is a release that
        collides with objects or obstacles, its own object put down further from them
        (lgp.refinement.placements)."""
        x, world, sw = q.ravel(), self.problem.world, self.switches[k - 1]
        bodies = violated_bodies(prog, x, k)
        in_way = sorted({b[1] for b in bodies if b[0] == "object"} - {hold.object if hold else ""})
        if not in_way and not (sw is not None and sw.kind == "release" and bodies):
            return []
        frames = decode(prog, x, self.modes).frames
        out = placement_starts(world, self.switches, q, frames, k, in_way)
        hit = [frames[b[1]][k] if b[0] == "object" else world.scene.body(b[1]).pose
               for b in bodies if b[0] != "link" and b[1] != getattr(sw, "object", None)]
        if sw is not None and sw.kind == "release" and hit:  # its own object, put down further off
            centre = np.mean([np.asarray(pose, dtype=float)[:2, 3] for pose in hit], axis=0)
            out += release_starts(world, self.switches, q, k, centre, frames[sw.object][k][:2, 3])
        return out

    def bound(self, q0: np.ndarray, t0: float) -> KeyframeBound:
        """The keyframe bound of the best run; an infeasible one blames an action and, if it
        collides only at the last action, names what with (`_context`)."""
        if self.best is None:  # a limit stopped the first run
            assert self.hit is not None
            return KeyframeBound(self.skeleton, stopped(self.hit, self.stopped_at), q0,
                                 time.perf_counter() - t0, named=self.named)
        prog, res = self.best
        frames = decode(prog, res.x, self.modes).frames if res.success else {}
        bound = KeyframeBound(self.skeleton, res, prog.q_of(res.x), 0.0, named=self.named, frames=frames)
        if not res.success and len(self.skeleton) and res.status not in STOPPED:  # a limit blames nothing
            bound.blame = self._blame()
            if bound.blame == len(self.skeleton) - 1:  # else the last action is not the (only) culprit
                bound.context = self._context(prog, res)
        bound.time_s = time.perf_counter() - t0
        return bound

    def _context(self, prog: Program, res: NlpResult) -> frozenset[str] | None:
        """What the failed last action collides with (lgp.refinement.blame.collision_context);
        for a grasp, every body its hand could touch on any side of the object (the sides
        tried may each have hit others: lgp.refinement.grasp_sides.around_grasp)."""
        context = collision_context(prog, res.x)
        sw, k = self.switches[-1], len(self.skeleton)
        if context is None or sw is None or sw.kind != "grasp":
            return context
        hold = hold_at(self.switches, self.modes, k)
        assert hold is not None
        frames = {b: f[k] for b, f in decode(prog, res.x, self.modes).frames.items()}
        q = prog.q_of(res.x)[k, self.problem.world.q_slices[hold.robot]]
        return around_grasp(self.problem.world, hold, q, frames, self.problem.scene.options.margin)


def _depth_at(prog: Program, x: np.ndarray, k: int) -> float:
    """How far [m] x's worst distance row at keyframe k is short of its margin (−inf: none
    there). A start is solved only if it collides there less deeply than the failed run did
    (`_KeyframeRuns.other_starts`): else it starts where the failed run gave up, or worse
    (measured: panda_ceiling's other arm branches all hit the ceiling)."""
    cands = prog.candidates
    if cands is None or not cands.margins.size:
        return -np.inf
    checks, point = prog.layout.check_points(), prog.layout.keyframe(k)
    at_k = np.array([checks[c].index == point for _, _, c in cands.keys])
    return float((cands.margins - cands.distances(x))[at_k].max()) if at_k.any() else -np.inf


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
    x0 = _perturbed(world, start, skeleton_rng(skeleton, options.seed + 1))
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


def decode(program: Program, x: np.ndarray, modes: list[Mode]) -> Trajectory:
    """Joint values and object frames at every path point of a solved program."""
    q = program.q_of(x)
    outs = program.frames(x) if program.objects else []
    outs = [outs] if len(program.objects) == 1 else outs
    frames = {}
    for name, cols in zip(program.objects, outs):
        cols = np.array(cols)
        h = np.tile(np.eye(4), (cols.shape[1], 1, 1))
        h[:, :3, :3] = cols[:9].T.reshape(-1, 3, 3).transpose(0, 2, 1)
        h[:, :3, 3] = cols[9:].T
        frames[name] = h
    t = np.arange(program.layout.points) / program.layout.steps
    return Trajectory(t, q, frames, program.layout.keyframes(), modes)


def _interpolate(keys: np.ndarray, steps: int) -> np.ndarray:
    """Straight lines in joint space between consecutive keyframes, `steps` per segment."""
    pts = [keys[0]]
    for a, b in itertools.pairwise(keys):
        pts += [a + (b - a) * s / steps for s in range(1, steps + 1)]
    return np.concatenate(pts)


def _restart(world: World, x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """q_0 kept, every later point uniform in the joint box shrunk from its limits
    (lgp.refinement.arm_branches.joint_box; infinite limits: the start ± π)."""
    mid, half = joint_box(*world.limits(), world.q_start())
    points = x.size // world.nq
    out = rng.uniform(mid - half, mid + half, size=(points, world.nq))
    out[0] = x[: world.nq]
    return out.ravel()


def _perturbed(world: World, x: np.ndarray, rng: np.random.Generator,
               scale: float = WARM_NOISE) -> np.ndarray:
    """Seeded noise on the free points (breaks the symmetry of straight lines through
    obstacle centres), clipped to the joint limits."""
    noise = rng.normal(scale=scale, size=x.shape)
    noise[: world.nq] = 0.0
    lo, hi = world.limits()
    points = x.size // world.nq
    return np.clip(x + noise, np.tile(lo, points), np.tile(hi, points))
