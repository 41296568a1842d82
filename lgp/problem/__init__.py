"""Loading problems: PDDL + scene + refinement declaration, validated together."""

from lgp.problem.problem import Problem, load

__all__ = ["Problem", "load"]
