"""lgp: Logic-Geometric Programming, optimisation-based task-and-motion planning.

    problem = lgp.load("models/seed_lab")
    result = lgp.solve(problem)             # or lgp.solve("models/seed_lab")
    result.best.trajectory.q                # (T, nq) joint values

Imports are lazy: `import lgp` loads no solver.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

from lgp.errors import InputError, LgpError, OptionError

#: public name -> the module that defines it
_EXPORTS = {
    "load": "lgp.problem",
    "Problem": "lgp.problem",
    "solve": "lgp.solver",
    "Result": "lgp.solver",
    "Solution": "lgp.solver",
    "SolveOptions": "lgp.solver",
    "STATUSES": "lgp.solver",
    "refine": "lgp.refinement.driver",  # one skeleton: needs no search
    "RefineOptions": "lgp.refinement.options",
    "Skeleton": "lgp.logic.skeletons",
    "read_skeleton": "lgp.problem.skeleton_file",
    "read_result": "lgp.io.result_read",
    "Event": "lgp.search.events",
}

#: the names of _EXPORTS and the errors, written out so that linters and type checkers see them
#: (tests/test_public_names.py keeps the two lists equal)
__all__ = ["STATUSES", "Event", "InputError", "LgpError", "OptionError", "Problem", "RefineOptions", "Result",
           "Skeleton", "Solution", "SolveOptions", "load", "read_result", "read_skeleton", "refine", "solve"]

if TYPE_CHECKING:  # for type checkers and IDEs; at run time the names load on first use
    from lgp.io.result_read import read_result
    from lgp.logic.skeletons import Skeleton
    from lgp.problem import Problem, load
    from lgp.problem.skeleton_file import read_skeleton
    from lgp.refinement.driver import refine
    from lgp.refinement.options import RefineOptions
    from lgp.search.events import Event
    from lgp.solver import STATUSES, Result, Solution, SolveOptions, solve


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'lgp' has no attribute {name!r}")


def __dir__() -> list[str]:
    return list(__all__)
