"""The keyframe stage of a skeleton's refinement: all keyframes in one program (a lower bound on
the path), solved from the start pose, from larger noise, and, where the keyframe it blames fails
at the robot, from IK-sampled starts (another side of the grasp, another placement of what is in
the way, another branch of the arm). Its bound says what an infeasible one blames and with what
its last action collides (lgp.search learns conflicts from that)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from lgp.geometry.world import World
from lgp.logic.skeletons import Skeleton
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
from lgp.refinement.options import RefineOptions
from lgp.refinement.placements import placement_starts, release_starts
from lgp.refinement.program import ACTIVE_WINDOW, Program, skeleton_rows
from lgp.refinement.runs import (
    OUT_OF_TIME,
    RETRY_NOISE,
    STOPPED,
    WARM_NOISE,
    decode,
    perturbed,
    skeleton_rng,
    stopped,
)
from lgp.refinement.stage import FALLBACK_HESSIAN, limits_of, solve_stage
from lgp.resources import LimitHit, check

#: the attempt number (skeleton_rng) whose noise draws the IK starts of other arm branches
BRANCH_ATTEMPT = 1000
#: IPOPT iterations of a keyframe run from another side of a grasp or another arm branch: a start
#: in the right basin converges fast (measured: panda_clutter's pick of t from its free side in
#: 12, planar2r_elbow's elbow-left pick in 5); on panda_ceiling, whose refutations all got
#: them, 8 failed runs of up to 150 iterations cost 4.2 s of 12.9
OTHER_START_ITER = 40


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
    box instead (`restart`): other basins, for when a path fails."""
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
        x0 = restart(world, q0.ravel(), rng) if attempt >= options.keyframe_attempts else \
            perturbed(world, q0.ravel(), rng, RETRY_NOISE if attempt else WARM_NOISE)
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
        sides = []
        if hold is not None and (grasp_violated(prog, res.x, k) or links & world.hand(hold.robot)):
            sides = side_starts(world, hold, q, decode(prog, res.x, self.modes).frames)
        out = sides + self._put_further(prog, q, k, hold, bodies)  # what is in the way, from the failed run
        for side in sides:  # and from each other side of the grasp
            out += self._put_further(prog, side, k, hold, violated_bodies(prog, side.ravel(), k))
        arms = sorted({link[1] for link in links if link not in world.hand(link[1])})
        rng = skeleton_rng(self.skeleton, self.options.seed, BRANCH_ATTEMPT)
        for robot in arms:
            out += branch_starts(world, robot, q, k, rng)
        if not out:
            return []
        bar = max(_depth_at(prog, res.x, k), CONFLICT_VIOLATION)  # the failed run's depth there
        return [start.ravel() for start in out if _depth_at(prog, start.ravel(), k) < bar]

    def _put_further(self, prog: Program, q: np.ndarray, k: int, hold: Hold | None,
                     bodies: set) -> list[np.ndarray]:
        """Starts from keyframes q (`bodies`: those violated at keyframe k there) with the
        objects the skeleton put down that collide at k (but the one held there) put down
        further off, and, if k is a release that collides with objects or obstacles, its own
        object put down further from them (lgp.refinement.placements)."""
        world, sw = self.problem.world, self.switches[k - 1]
        in_way = sorted({b[1] for b in bodies if b[0] == "object"} - {hold.object if hold else ""})
        if not in_way and not (sw is not None and sw.kind == "release" and bodies):
            return []
        frames = decode(prog, q.ravel(), self.modes).frames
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


def restart(world: World, x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """q_0 kept, every later point uniform in the joint box shrunk from its limits
    (lgp.refinement.arm_branches.joint_box; infinite limits: the start ± π)."""
    mid, half = joint_box(*world.limits(), world.q_start())
    points = x.size // world.nq
    out = rng.uniform(mid - half, mid + half, size=(points, world.nq))
    out[0] = x[: world.nq]
    return out.ravel()
