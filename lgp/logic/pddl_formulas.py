"""Reading pddl-library formulas as STRIPS conjunctions of literals.

lgp accepts φ = l_1 ∧ ... ∧ l_n where each l_i is p(t..), ¬p(t..), (= t t') or ¬(= t t').
Every other construct (or, imply, quantifiers, when, numeric expressions, ...) is rejected by
name, whether or not its requirement was declared. Dispatch is by class name, so importing this
module does not import the pddl library.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from lgp.errors import InputError
from lgp.logic.pddl_errors import SUPPORTED_TEXT, Source

_UNSUPPORTED = {
    "Or": ("or", "disjunctive-preconditions"),
    "Imply": ("imply", "disjunctive-preconditions"),
    "ForallCondition": ("forall", "universal-preconditions"),
    "ExistsCondition": ("exists", "existential-preconditions"),
    "When": ("when", "conditional-effects"),
    "Forall": ("forall", "conditional-effects"),
    "OneOf": ("oneof", "non-deterministic"),
    "DerivedPredicate": (":derived", "derived-predicates"),
}
_NUMERIC = {
    "Increase": "increase", "Decrease": "decrease", "Assign": "assign", "ScaleUp": "scale-up",
    "ScaleDown": "scale-down", "GreaterThan": ">", "GreaterEqualThan": ">=", "LesserThan": "<",
    "LesserEqualThan": "<=", "EqualTo": "=",
}


@dataclass(frozen=True)
class Literals:
    """The literals of a conjunction, as pddl objects: atoms, negated atoms, (= t t'), ¬(= t t')."""

    pos: tuple[Any, ...] = ()
    neg: tuple[Any, ...] = ()
    equal: tuple[Any, ...] = ()
    unequal: tuple[Any, ...] = ()

    def __add__(self, other: Literals) -> Literals:
        return Literals(self.pos + other.pos, self.neg + other.neg,
                        self.equal + other.equal, self.unequal + other.unequal)


@dataclass(frozen=True)
class Place:
    """Where a formula sits, for messages ('the goal') and for finding its line (a section regex)."""

    source: Source
    where: str
    section: str | None = None

    def error(self, message: str, keyword: str | None = None) -> InputError:
        """InputError at the first '(keyword ...' inside the section (else at the section's start)."""
        line = self.source.find_form(keyword, self.section) if keyword else None
        if line is None and self.section is not None:
            line = self.source.find(self.section)
        return self.source.error(message, line)


def kind(formula: Any) -> str:
    """The formula's class name; numeric formulas are prefixed 'numeric.' (pddl has two EqualTo)."""
    name = type(formula).__name__
    return f"numeric.{name}" if type(formula).__module__.endswith(".functions") else name


def conjunction(formula: Any, place: Place) -> Literals:
    """The literals of φ = l_1 ∧ ... ∧ l_n (nested 'and' flattened; None and '()' are empty)."""
    if formula is None:
        return Literals()
    name = kind(formula)
    if name == "And":
        parts = [conjunction(f, place) for f in formula.operands]
        return sum(parts, Literals())
    if name == "Or" and not formula.operands:  # the library's reading of an empty '()'
        return Literals()
    if name == "Predicate":
        return Literals(pos=(formula,))
    if name == "EqualTo":
        return Literals(equal=(formula,))
    if name == "Not":
        return _negation(formula.argument, place)
    raise unsupported(formula, place)


def _negation(argument: Any, place: Place) -> Literals:
    name = kind(argument)
    if name == "Predicate":
        return Literals(neg=(argument,))
    if name == "EqualTo":
        return Literals(unequal=(argument,))
    if name in _UNSUPPORTED or name.startswith("numeric."):
        raise unsupported(argument, place)
    message = f"'(not ...)' of a compound formula in {place.where} is not supported (only of an atom or '=')"
    raise place.error(message, "not")


def unsupported(formula: Any, place: Place) -> InputError:
    """Name the construct and the requirement it would need."""
    name = kind(formula)
    keyword: str | None
    requirement: str | None
    if name.startswith("numeric."):
        keyword = _NUMERIC.get(name.removeprefix("numeric."), None)
        requirement = "numeric-fluents"
    else:
        keyword, requirement = _UNSUPPORTED.get(name, (None, None))
    construct = f"'({keyword} ...)'" if keyword else f"a {name} formula"
    needs = f"needs :{requirement}, " if requirement else ""
    return place.error(f"{construct} in {place.where} is not supported ({needs}{SUPPORTED_TEXT})", keyword)
