"""Human-readable report of a result, as `lgp solve` prints it."""

from __future__ import annotations

from lgp.problem import Problem
from lgp.solver import Result


def print_result(problem: Problem, result: Result) -> None:
    print(f"problem   {problem.name} ({problem.path})")
    print(f"status    {result.status}" + (f": {result.reason}" if result.reason else ""))
    best = result.best
    shown = best if best is not None else (result.candidates[0] if result.candidates else None)
    if shown is not None:
        print(f"skeleton  {shown.skeleton}" + ("" if best is not None else f" (first tried: {shown.status})"))
        print(f"cost      {shown.cost:.6g}")
        for name, st in shown.stages.items():
            print(f"  {name:<10} {st.status}, {st.iterations} iterations, cost {st.cost:.4g}, "
                  f"violation {st.violation:.1e}, {st.time_s * 1e3:.0f} ms")
    if best is not None and best.certificate is not None:
        print(f"certificate {best.certificate.summary()}")
        for c in best.certificate.checks:
            print(f"  {'ok  ' if c.ok else 'FAIL'} {c.name}: {c.detail}")
    times = result.times | (shown.times if shown else {})
    print("times     " + ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in times.items()))
    if result.search:
        print("search    " + _search_line(result.search))
    for i, c in enumerate(result.candidates[:6]):
        print(f"  candidate {i}: {c.status} cost {c.cost:.4g} {c.skeleton}" + (f" — {c.reason}" if c.reason else ""))


def _search_line(s: dict) -> str:  # type: ignore[type-arg]
    first = "-" if s["first_s"] is None else f"{s['first_s']:.2f} s"
    best = "-" if s["best_s"] is None else f"{s['best_s']:.2f} s"
    cap = f", open-node cap hit: {s['dropped']} dropped" if s["dropped"] else ""
    return (f"{s['skeletons']} skeletons tried ({s['keyframe_programs']} keyframe programs, {s['paths']} paths), "
            f"{s['pruned']} infeasible prefixes pruned ({s['skipped']} open nodes skipped), {s['expanded']} nodes "
            f"expanded, open peak {s['open_peak']}{cap}, lengths ≤ {s['max_length']}; first solution {first}, "
            f"best {best}" + (", tree exhausted" if s["exhausted"] else ""))
