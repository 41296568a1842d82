"""Human-readable report of a result, as `lgp solve` prints it."""

from __future__ import annotations

from lgp.problem import Problem
from lgp.solver import Result


def print_result(problem: Problem, result: Result) -> None:
    print(f"problem   {problem.name} ({problem.path})")
    print(f"status    {result.status}" + (f": {result.reason}" if result.reason else ""))
    best = result.best
    if best is not None:
        print(f"skeleton  {best.skeleton}")
        print(f"cost      {best.cost:.6g}")
        for name, st in best.stages.items():
            print(f"  {name:<10} {st.status}, {st.iterations} iterations, cost {st.cost:.4g}, "
                  f"violation {st.violation:.1e}, {st.time_s * 1e3:.0f} ms")
        if best.certificate is not None:
            print(f"certificate {best.certificate.summary()}")
            for c in best.certificate.checks:
                print(f"  {'ok  ' if c.ok else 'FAIL'} {c.name}: {c.detail}")
    times = result.times | (best.times if best else {})
    print("times     " + ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in times.items()))
    for i, c in enumerate(result.candidates[:5]):
        print(f"  candidate {i}: {c.status} cost {c.cost:.4g} {c.skeleton}" + (f" — {c.reason}" if c.reason else ""))
