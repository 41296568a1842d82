"""`lgp bench`: solve times of problems, median over repeats, for comparing against the
numbers to beat (DESIGN.md). Not a test: these machines are shared and noisy."""

from __future__ import annotations

import statistics
import time


def bench_problem(path: str, repeat: int, seed: int) -> dict[str, float | str | int]:
    """Median keyframe and path solve times [s] (build + IPOPT; no load, no certificate)."""
    import lgp

    problem = lgp.load(path)
    lgp.solve(problem, lgp.SolveOptions(seed=seed))  # warm caches: robot loading, imports
    rows = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = lgp.solve(problem, lgp.SolveOptions(seed=seed))
        total = time.perf_counter() - t0
        best = result.best
        if best is None:
            return {"problem": problem.name, "status": result.status}
        key, path_ = best.stages["keyframes"], best.stages["path"]
        rows.append((best.times["keyframes_s"], best.times["path_s"], best.times.get("certificate_s", 0.0),
                     total, key.iterations, path_.iterations, best.cost, len(result.candidates)))
    med = [statistics.median(col) for col in zip(*rows)]
    return {"problem": problem.name, "status": "solved", "keyframes_s": med[0], "path_s": med[1],
            "certificate_s": med[2], "total_s": med[3], "key_iter": int(med[4]), "path_iter": int(med[5]),
            "cost": med[6], "skeletons": int(med[7])}


def run_bench(problems: list[str], repeat: int, seed: int) -> int:
    head = f"{'problem':<18} {'keyframes':>10} {'path':>9} {'key+path':>9} {'iters':>8} {'cost':>8} {'certify':>8} {'total':>8}"
    print(head + f"   (median of {repeat}, ms)")
    for path in problems:
        r = bench_problem(path, repeat, seed)
        if r["status"] != "solved":
            print(f"{r['problem']:<18} {r['status']}")
            continue
        k, p = float(r["keyframes_s"]) * 1e3, float(r["path_s"]) * 1e3
        print(f"{r['problem']:<18} {k:>10.0f} {p:>9.0f} {k + p:>9.0f} {r['key_iter']:>3}/{r['path_iter']:<4} "
              f"{float(r['cost']):>8.4f} {float(r['certificate_s']) * 1e3:>8.0f} {float(r['total_s']) * 1e3:>8.0f}")
    return 0
