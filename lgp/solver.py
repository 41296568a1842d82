"""Refine skeletons into certified trajectories, and solve problems by trying skeletons.

`refine(problem, skeleton)`: the keyframe program first (all keyframes jointly, a lower
bound on the path), then the full path warm-started from it, then the certificate.
`solve(problem)`: skeletons in order of length, each refined, the certified ones ranked by
cost, within a time budget.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field, replace

import numpy as np

from lgp.errors import InputError
from lgp.geometry.world import World
from lgp.logic.skeletons import Skeleton, skeletons
from lgp.problem import Problem
from lgp.refinement.layout import Layout
from lgp.refinement.modes import Mode, Switch
from lgp.refinement.nlp import NlpOptions, NlpResult, solve_program
from lgp.refinement.program import ACTIVE_WINDOW, Program, build_program, candidates
from lgp.refinement.trajectory import Trajectory
from lgp.verify.certificate import Certificate, certify


@dataclass(frozen=True)
class SolveOptions:
    """Search and refinement settings: `budget_s` [s] of wall time, `seed` for warm-start noise."""

    budget_s: float = 60.0
    top_k: int = 3
    max_length: int | None = None
    max_skeletons: int = 50
    seed: int = 0
    nlp: NlpOptions = field(default_factory=NlpOptions)
    path_hessian: str = "linear-distances"  # building the exact one costs seconds on long paths


@dataclass
class Solution:
    """One refined skeleton. `status`: solved (certified), infeasible (no trajectory found),
    uncertified (IPOPT converged but the certificate fails), budget (time ran out)."""

    skeleton: Skeleton
    status: str
    cost: float = float("nan")
    reason: str = ""
    trajectory: Trajectory | None = None
    certificate: Certificate | None = None
    stages: dict[str, NlpResult] = field(default_factory=dict)
    times: dict[str, float] = field(default_factory=dict)


def check_start(problem: Problem) -> None:
    """Refuse a start that is not what s_0 says (seed Problem 2): InputError naming the scene."""
    from lgp.verify.certificate import check_start as start_problems

    switches, modes = problem.modes(Skeleton((), (problem.task.init,)))
    world = problem.world
    frames = {b.name: b.pose[None] for b in world.scene.objects}
    traj = Trajectory(np.zeros(1), world.q_start()[None], frames, [0], modes)
    problems = start_problems(world, problem.refinement, traj, problem.task.init, switches)
    if problems:
        raise InputError(problem.scene.path, "; ".join(problems))


def refine(problem: Problem, skeleton: Skeleton, options: SolveOptions = SolveOptions()) -> Solution:
    """Keyframes, then path, then certificate, for one skeleton."""
    check_start(problem)
    return _refine(problem, skeleton, options)


def _refine(problem: Problem, skeleton: Skeleton, options: SolveOptions) -> Solution:
    t0 = time.perf_counter()
    switches, modes = problem.modes(skeleton)
    world = problem.world
    rng = np.random.default_rng(options.seed)
    opts = world.scene.options
    key_layout = Layout(len(skeleton), 1, 0)
    x0 = _perturbed(world, np.tile(world.q_start(), key_layout.points), rng)
    key_prog, key = _solve_stage(world, key_layout, modes, switches, x0, options, "exact")
    sol = Solution(skeleton, "infeasible", stages={"keyframes": key})
    sol.times["keyframes_s"] = time.perf_counter() - t0
    if not key.success:
        sol.reason = f"keyframes infeasible ({key.status}); worst: {key.worst} by {key.violation:.3g}"
        return sol
    t1 = time.perf_counter()
    layout = Layout(len(skeleton), opts.steps, opts.substeps)
    x0 = _perturbed(world, _interpolate(key_prog.q_of(key.x), opts.steps), rng)
    path_prog, path = _solve_stage(world, layout, modes, switches, x0, options, options.path_hessian)
    sol.stages["path"] = path
    sol.times["path_s"] = time.perf_counter() - t1
    if not path.success:
        sol.reason = f"path infeasible ({path.status}); worst: {path.worst} by {path.violation:.3g}"
        return sol
    return _certified(problem, sol, path_prog, path, modes, switches, time.perf_counter())


def _solve_stage(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                 x0: np.ndarray, options: SolveOptions, hessian: str) -> tuple[Program, NlpResult]:
    """Solve with the distance rows near the warm start; if a row left out ends up violated,
    add the rows near the solution and solve again from it (at most three rounds)."""
    active = None
    cands = candidates(world, layout, modes, switches)
    for _ in range(3):
        prog = build_program(world, layout, modes, switches, x0=x0, active=active, cands=cands)
        res = _stage(prog, options, hessian)
        cands = prog.candidates
        if not res.success or cands is None or prog.active is None or prog.active.all():
            break
        d = cands.distances(res.x)
        if not (~prog.active & (d < cands.margins - 1e-6)).any():
            break
        active, x0 = prog.active | (d < cands.margins + ACTIVE_WINDOW), res.x
    return prog, res


def _stage(program: Program, options: SolveOptions, hessian: str | None = None) -> NlpResult:
    nlp = options.nlp if hessian is None else replace(options.nlp, hessian=hessian)
    return solve_program(program, nlp)


def _certified(problem: Problem, sol: Solution, prog: Program, res: NlpResult, modes: list[Mode],
               switches: list[Switch | None], t0: float) -> Solution:
    sol.trajectory = decode(prog, res.x, modes)
    sol.certificate = certify(problem.world, problem.refinement, sol.trajectory, list(sol.skeleton.states), switches)
    sol.cost = res.cost
    sol.status = "solved" if sol.certificate.ok else "uncertified"
    sol.reason = "" if sol.certificate.ok else "certificate " + sol.certificate.summary()
    sol.times["certificate_s"] = time.perf_counter() - t0
    return sol


def decode(program: Program, x: np.ndarray, modes: list[Mode]) -> Trajectory:
    """Joint values and object frames at every path point of a solved program."""
    q = program.q_of(x)
    outs = program.frames(x)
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


def _perturbed(world: World, x: np.ndarray, rng: np.random.Generator, scale: float = 0.01) -> np.ndarray:
    """Seeded noise on the free points (breaks the symmetry of straight lines through
    obstacle centres), clipped to the joint limits."""
    noise = rng.normal(scale=scale, size=x.shape)
    noise[: world.nq] = 0.0
    lo, hi = world.limits()
    points = x.size // world.nq
    return np.clip(x + noise, np.tile(lo, points), np.tile(hi, points))


@dataclass
class Result:
    """The outcome of `solve`: `status` is solved | infeasible | unreachable | budget | error."""

    problem: str
    status: str
    reason: str
    best: Solution | None
    candidates: list[Solution]
    times: dict[str, float]


def solve(problem: Problem, options: SolveOptions = SolveOptions(), skeleton: Skeleton | None = None) -> Result:
    """Refine skeletons shortest first (or the one given) until one is certified or the
    budget is spent; the certified ones are ranked by cost."""
    t0 = time.perf_counter()
    check_start(problem)
    if skeleton is None and not problem.goal_reachable():
        return Result(problem.name, "unreachable", "the goal is symbolically unreachable from the initial state",
                      None, [], {"total_s": time.perf_counter() - t0})
    tried: list[Solution] = []
    source = [skeleton] if skeleton is not None else skeletons(problem.task, options.max_length)
    status = "infeasible"
    for i, sk in enumerate(source):
        if time.perf_counter() - t0 > options.budget_s or i >= options.max_skeletons:
            status = "budget"
            break
        tried.append(_refine(problem, sk, options))
        if tried[-1].status == "solved":
            break
    return _result(problem, tried, status, time.perf_counter() - t0, options.top_k)


def _result(problem: Problem, tried: list[Solution], status: str, total: float, top_k: int) -> Result:
    ranked = sorted(tried, key=lambda s: (s.status != "solved", s.cost if s.status == "solved" else np.inf))
    best = ranked[0] if ranked and ranked[0].status == "solved" else None
    if best is not None:
        return Result(problem.name, "solved", "", best, ranked[:top_k], {"total_s": total})
    if not tried:
        reason = ("budget spent before any skeleton was refined" if status == "budget"
                  else "no skeleton reaches the goal within the length limit")
    else:
        reason = f"every skeleton tried ({len(tried)}) failed; first: {tried[0].skeleton}: {tried[0].reason}"
        if status == "budget":
            reason = f"budget spent after {len(tried)} skeletons; " + reason
    return Result(problem.name, status, reason, None, ranked[:top_k], {"total_s": total})
