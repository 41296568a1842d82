"""`lgp bench`: per problem, the tree search's time to first and to best solution, skeletons
tried, prefixes pruned and peak memory, and the best skeleton's keyframe and path solve
times: medians over repeats, for comparing against the numbers to beat (DESIGN.md). Not a
test: these machines are shared and noisy. Each problem runs in a fresh process, so its
peak memory (max RSS) is its own."""

from __future__ import annotations

import multiprocessing
import resource
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tqdm import tqdm

if TYPE_CHECKING:  # lgp itself is imported in the worker, so that its import time is measured
    from lgp.geometry.world import World
    from lgp.modes.trajectory import Trajectory
    from lgp.solver import Result

COLUMNS = ("first_s", "best_s", "total_s", "keyframes_s", "path_s", "certificate_s", "key_iter", "path_iter",
           "cost", "hand_m", "skeletons", "keyframe_programs", "pruned")


def bench_problem(
    path: str, repeat: int, seed: int, top_k: int, budget: float, seeds: int = 1
) -> dict[str, Any]:
    """Medians over the certified ones of `repeat` solves by search for each of `seeds` seeds
    from `seed` (after one warm-up solve), how many runs were certified, the first failure's
    reason, and the peak memory."""
    t0 = time.perf_counter()
    import lgp

    problem = lgp.load(path)  # a fresh process: imports, PDDL parsers and YAML included
    load_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    lgp.load(path)
    reload_s = time.perf_counter() - t0
    # warm caches: robots, imports
    lgp.solve(problem, lgp.SolveOptions(seed=seed, top_k=top_k, budget_s=budget))
    rows, failures, runs = [], [], 0
    for s in range(seed, seed + seeds):
        options = lgp.SolveOptions(seed=s, top_k=top_k, budget_s=budget)
        for _ in range(repeat):
            t0 = time.perf_counter()
            result = lgp.solve(problem, options)
            total, runs = time.perf_counter() - t0, runs + 1
            if result.best is None:
                failures.append(f"seed {s}: {result.status}: {result.reason}")
            else:
                rows.append(_row(result, total, problem.world))
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    out = {"problem": problem.name, "status": "solved" if rows else "failed", "solved": len(rows),
           "runs": runs, "peak_mb": peak_mb, "reason": failures[0] if failures else "", "load_s": load_s,
           "reload_s": reload_s}
    return out | ({k: statistics.median(r[k] for r in rows) for k in COLUMNS} if rows else {})


def _row(result: Result, total: float, world: World) -> dict[str, float]:
    best, s = result.best, result.search
    assert best is not None  # rows are made of certified runs only
    return {"first_s": s["first_s"], "best_s": s["best_s"], "total_s": total,
            "keyframes_s": best.times["keyframes_s"], "path_s": best.times["path_s"],
            "certificate_s": best.times.get("certificate_s", 0.0),
            "key_iter": best.stages["keyframes"].iterations, "path_iter": best.stages["path"].iterations,
            "cost": best.cost, "hand_m": hand_path_length(world, best.trajectory),
            "skeletons": s["skeletons"], "keyframe_programs": s["keyframe_programs"], "pruned": s["pruned"]}


def hand_path_length(world: World, traj: Trajectory | None) -> float:
    """Length [m] of the path of every robot's gripper frame along a trajectory (straight
    between its path points, as the trajectory moves), summed over the robots."""
    import numpy as np

    from lgp.verify.poser import Poser

    if traj is None:
        return float("nan")
    poser, points = Poser(world), []
    for q in traj.q:
        poser.update(q)
        points.append([poser.gripper(r)[:3, 3] for r in world.robots])
    steps = np.diff(np.array(points), axis=0)  # (points - 1, robots, 3)
    return float(np.linalg.norm(steps, axis=2).sum())


def run_bench(problems: list[str], repeat: int, seed: int, top_k: int = 1, budget: float = 60.0,
              seeds: int = 1) -> int:
    runs = f"{repeat}" if seeds == 1 else f"{repeat} x seeds {seed}..{seed + seeds - 1}"
    print(f"{'problem':<20} {'solved':>6} {'first':>7} {'best':>7} {'keyframes':>9} {'path':>7} "
          f"{'key+path':>8} {'iters':>8} {'cost':>7} {'hand m':>6} {'certify':>7} {'tried':>5} "
          f"{'kf-progs':>8} "
          f"{'pruned':>6} {'peak MB':>7} {'load':>5} {'reload':>6}   (median over the certified runs of "
          f"{runs}; times in ms; top-k {top_k}; hand m: the grippers' path length; load: lgp.load in a "
          "fresh process, imports included; reload: again)", flush=True)
    context = multiprocessing.get_context("spawn")
    quiet = not sys.stderr.isatty()
    with tqdm(total=len(problems), unit="problem", file=sys.stderr, leave=False, disable=quiet) as bar:
        for path in problems:
            bar.set_postfix_str(Path(path).name)
            with ProcessPoolExecutor(max_workers=1, mp_context=context) as pool:
                r = pool.submit(bench_problem, path, repeat, seed, top_k, budget, seeds).result()
            bar.clear()
            print(_line(r), flush=True)
            bar.update()
    return 0


def _line(r: dict[str, Any]) -> str:
    rate = f"{r['solved']}/{r['runs']}"
    failed = f"\n{'':<20} first failure: {r['reason']}" if r["reason"] else ""
    load = f" {r['load_s'] * 1e3:>5.0f} {r['reload_s'] * 1e3:>6.0f}"
    if r["status"] != "solved":
        return f"{r['problem']:<20} {rate:>6} none certified{load}{failed}"
    ms = {k: float(r[k]) * 1e3 for k in ("first_s", "best_s", "keyframes_s", "path_s", "certificate_s")}
    iters = f"{int(r['key_iter']):>3}/{int(r['path_iter']):<4}"
    key_path = ms["keyframes_s"] + ms["path_s"]
    return (f"{r['problem']:<20} {rate:>6} {ms['first_s']:>7.0f} {ms['best_s']:>7.0f} "
            f"{ms['keyframes_s']:>9.0f} {ms['path_s']:>7.0f} {key_path:>8.0f} {iters} "
            f"{float(r['cost']):>7.4f} {float(r['hand_m']):>6.2f} {ms['certificate_s']:>7.0f} "
            f"{int(r['skeletons']):>5} "
            f"{int(r['keyframe_programs']):>8} {int(r['pruned']):>6} {float(r['peak_mb']):>7.0f}"
            f"{load}{failed}")
