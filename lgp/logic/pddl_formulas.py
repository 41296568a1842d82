"""Reading pddl-library formulas: effects as conjunctions of literals, conditions (preconditions
and goals) in negation normal form.

An effect is e = l_1 ∧ ... ∧ l_n where each l_i is p(t..) or ¬p(t..), plus, with :action-costs,
(increase (total-cost) N). A condition may also use or, imply, exists and forall (and not of
any of them): `condition` pushes negation inward (¬(a ∧ b) = ¬a ∨ ¬b, ¬∃ = ∀¬, ...) and writes
a → b as ¬a ∨ b, giving an lgp.logic.conditions formula and the constructs it used (so the
reader can check their requirements). Every other construct (when, oneof, numeric comparisons,
...) is rejected by name. Dispatch is by class name, so importing this module does not import
the pddl library.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

from lgp.errors import InputError
from lgp.logic.conditions import AllOf, AnyOf, Equality, Formula, Literal, Quantified
from lgp.logic.pddl_errors import SUPPORTED_TEXT, Source
from lgp.logic.strips import Atom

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


def effect(formula: Any, place: Place) -> tuple[Literals, tuple[Any, ...]]:
    """The literals of an effect and its (increase ...) terms (pddl objects, for the reader to check)."""
    if formula is not None and kind(formula) == "And":
        literals, increases = Literals(), ()
        for part in formula.operands:
            more, inc = effect(part, place)
            literals, increases = literals + more, increases + inc
        return literals, increases
    if formula is not None and kind(formula) == "numeric.Increase":
        return Literals(), (formula,)
    return conjunction(formula, place), ()


class Leaves(Protocol):
    """What a reader does with the leaves of a condition: scope is the quantified variables
    ('?x') around the leaf."""

    def atom(self, predicate: Any, scope: frozenset[str]) -> Atom: ...

    def term(self, term: Any, scope: frozenset[str]) -> str: ...

    def variable(self, variable: Any) -> tuple[str, str]:
        """('?x', its declared type) of a quantified variable."""
        ...


#: the constructs `condition` reports: keywords, "not" (of an atom), "not-compound" (of a formula)
CONSTRUCTS = ("or", "imply", "not-compound", "exists", "forall", "not", "=")


@dataclass
class Reading:
    """A condition read: its NNF formula and the constructs (CONSTRUCTS) it used."""

    formula: Formula
    constructs: set[str] = field(default_factory=set)


def condition(formula: Any, place: Place, leaves: Leaves, precondition: bool = True) -> Reading:
    """The NNF of a precondition or goal (None is true; so is a precondition '()', which the
    library reads as an empty or: a goal '(or)' is false)."""
    if formula is None or (precondition and kind(formula) == "Or" and not formula.operands):
        return Reading(AllOf(()))
    used: set[str] = set()
    return Reading(_nnf(formula, True, frozenset(), used, place, leaves), used)


#: construct -> the requirements any one of which allows it in a condition (PDDL 3.1's BNF:
#: (not <GD>) of any GD is :disjunctive-preconditions, of an atom :negative-preconditions too)
NEEDS = {
    "or": ("disjunctive-preconditions",), "imply": ("disjunctive-preconditions",),
    "not-compound": ("disjunctive-preconditions",),
    "exists": ("existential-preconditions", "quantified-preconditions"),
    "forall": ("universal-preconditions", "quantified-preconditions"),
    "not": ("negative-preconditions", "disjunctive-preconditions"), "=": ("equality",),
}


def check_requirements(reading: Reading, declared: frozenset[str], place: Place,
                       negation: InputError) -> None:
    """Refuse the first construct of CONSTRUCTS used whose requirement is not declared (`negation`:
    the error for a negated atom, whose wording differs between actions and the goal)."""
    for construct in CONSTRUCTS:
        if construct not in reading.constructs or set(NEEDS[construct]) & declared:
            continue
        if construct == "not":
            raise negation
        keyword = "not" if construct == "not-compound" else construct
        what = "'(not ...)' of a compound formula" if construct == "not-compound" else f"'({keyword} ...)'"
        raise place.error(f"{what} in {place.where} needs requirement :{NEEDS[construct][0]} in "
                          "(:requirements ...)", keyword)


def _nnf(f: Any, positive: bool, scope: frozenset[str], used: set[str], place: Place,
         leaves: Leaves) -> Formula:
    """f (positive) or ¬f, with negation pushed down to the atoms and equalities."""
    name = kind(f)
    if name == "Predicate":
        return Literal(leaves.atom(f, scope), positive)
    if name == "EqualTo":
        used.add("=")
        return Equality(leaves.term(f.left, scope), leaves.term(f.right, scope), positive)
    if name == "Not":
        inner = kind(f.argument)
        used.add("not" if inner == "Predicate" else "=" if inner == "EqualTo" else "not-compound")
        return _nnf(f.argument, not positive, scope, used, place, leaves)
    if name in ("And", "Or"):
        if name == "Or":
            used.add("or")
        parts = tuple(_nnf(p, positive, scope, used, place, leaves) for p in f.operands)
        return AllOf(parts) if (name == "And") == positive else AnyOf(parts)
    if name == "Imply":  # a → b = ¬a ∨ b; ¬(a → b) = a ∧ ¬b
        used.add("imply")
        a, b = f.operands
        parts = (_nnf(a, not positive, scope, used, place, leaves),
                 _nnf(b, positive, scope, used, place, leaves))
        return AnyOf(parts) if positive else AllOf(parts)
    if name in ("ExistsCondition", "ForallCondition"):
        used.add("exists" if name == "ExistsCondition" else "forall")
        variables = tuple(sorted(leaves.variable(v) for v in f.variables))
        body = _nnf(f.condition, positive, scope | {v for v, _ in variables}, used, place, leaves)
        return Quantified((name == "ForallCondition") == positive, variables, body)
    raise unsupported(f, place)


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
    why = f"needs :{requirement}, which lgp does not support" if requirement else SUPPORTED_TEXT
    return place.error(f"{construct} in {place.where} is not supported ({why})", keyword)
