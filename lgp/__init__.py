"""lgp: Logic-Geometric Programming, optimisation-based task-and-motion planning.

    problem = lgp.load("models/seed_lab")
    result = lgp.solve(problem)
    result.best.trajectory.q        # (T, nq) joint values

Imports are lazy: `import lgp` loads no solver.
"""

from __future__ import annotations

from typing import Any

__all__ = ["InputError", "LgpError", "SolveOptions", "load", "read_skeleton", "refine", "solve"]

from lgp.errors import InputError, LgpError


def __getattr__(name: str) -> Any:
    if name == "load":
        from lgp.problem import load

        return load
    if name == "refine":  # one skeleton: needs no search
        from lgp.refinement.driver import refine

        return refine
    if name in ("solve", "SolveOptions"):
        from lgp import solver

        return getattr(solver, name)
    if name == "read_skeleton":
        from lgp.problem.skeleton_file import read_skeleton

        return read_skeleton
    raise AttributeError(f"module 'lgp' has no attribute {name!r}")
