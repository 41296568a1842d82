"""Reading :action-costs, the IPC subset: `(:functions (total-cost) - number)` in the domain,
`(increase (total-cost) N)` effects with a constant N ≥ 0, `(= (total-cost) 0)` in :init and
`(:metric minimize (total-cost))` in the problem. Each ground action's cost is the sum of its
increases (0 without the requirement). The metric may be left out: the costs count all the
same (lgp ranks certified skeletons by path cost + SolveOptions.action_cost_weight × Σ costs).
Every other numeric construct is refused by name.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from lgp.logic.pddl_errors import Source
from lgp.logic.pddl_formulas import Place, kind

REQUIREMENT = "action-costs"
TOTAL_COST = "total-cost"
ONLY = f"lgp reads only ({TOTAL_COST}), with :{REQUIREMENT}"


def _is_total_cost(term: Any) -> bool:
    return kind(term) == "numeric.NumericFunction" and str(term.name).lower() == TOTAL_COST and not term.terms


def check_functions(functions: Iterable[Any], requirements: frozenset[str], source: Source) -> bool:
    """Does the domain declare (total-cost)? Its (:functions ...) may declare that one only, and
    only with :action-costs."""
    line = source.find_form(":functions")
    functions = list(functions)
    for function in functions:
        if not _is_total_cost(function):
            raise source.error(f"function {function} is not supported ({ONLY})", line)
        if REQUIREMENT not in requirements:
            raise source.error(f"({TOTAL_COST}) needs requirement :{REQUIREMENT} in (:requirements ...)",
                               line)
    return bool(functions)


def action_cost(increases: Iterable[Any], requirements: frozenset[str], declared: bool,
                place: Place) -> float:
    """Σ N over an effect's (increase (total-cost) N); `declared`: the domain declares (total-cost)."""
    total = 0.0
    for increase in increases:
        if REQUIREMENT not in requirements:
            raise place.error(f"'(increase ...)' in {place.where} needs requirement :{REQUIREMENT} in "
                              "(:requirements ...)", "increase")
        if not declared:
            raise place.error(f"'(increase ...)' in {place.where}: ({TOTAL_COST}) is not declared (write "
                              f"(:functions ({TOTAL_COST}) - number) in the domain)", "increase")
        function, value = increase.operands
        number = getattr(value, "value", None) if kind(value) == "numeric.NumericValue" else None
        if not _is_total_cost(function) or not isinstance(number, (int, float)) or number < 0:
            raise place.error(f"'(increase {function} {value})' in {place.where} is not supported (lgp reads "
                              f"only (increase ({TOTAL_COST}) N) with a constant N ≥ 0)", "increase")
        total += float(number)
    return total


def is_cost_init(fact: Any, requirements: frozenset[str]) -> bool:
    """Is an :init element `(= (total-cost) N)` of a domain with :action-costs? (its value is
    an offset common to every plan: not needed)."""
    return REQUIREMENT in requirements and kind(fact) == "numeric.EqualTo" and \
        _is_total_cost(fact.operands[0])


def check_metric(metric: Any, requirements: frozenset[str], source: Source) -> None:
    """The problem's (:metric ...), if any, is `minimize (total-cost)` of a domain with :action-costs."""
    if metric is None:
        return
    line = source.find_form(":metric")
    if REQUIREMENT not in requirements:
        raise source.error(f"(:metric ...) needs requirement :{REQUIREMENT} in the domain "
                           f"(lgp supports only (:metric minimize ({TOTAL_COST})))", line)
    if str(metric.optimization).lower() != "minimize" or not _is_total_cost(metric.expression):
        raise source.error(f"(:metric {metric.optimization} {metric.expression}) is not supported "
                           f"(lgp supports only (:metric minimize ({TOTAL_COST})))", line)
