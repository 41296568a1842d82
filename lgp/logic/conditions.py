"""Compiling ADL conditions (or, imply, exists, forall) to STRIPS: the standard transformations.

A condition is read (lgp.logic.pddl_formulas) into negation normal form: ¬ only on atoms and
equalities, a → b already written ¬a ∨ b. Grounding one condition under a substitution σ of
the action parameters (`compile_condition`) then
  1. expands each quantifier over the objects of its variables' types (sorted by name; several
     variables: every combination, variables in name order): ∀x:T φ = ⋀_{o ⊑ T} φ[x/o] and
     ∃x:T φ = ⋁_{o ⊑ T} φ[x/o] (over no object, ∀ is true and ∃ false);
  2. decides what the grounding already knows: (= o o') and, with `static` given, the atoms of
     predicates no action changes (their truth in s_0 is their truth in every state);
  3. multiplies out to disjunctive normal form ⋁_i (P_i ∧ ¬N_i), in the order written, dropping
     repeated and contradictory (p ∧ ¬p) disjuncts.
Every step is bounded (MAX_EXPANDED literals, MAX_DISJUNCTS disjuncts): past a bound it raises
TooLarge, which the reader turns into an error naming the action or the goal.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass

from lgp.logic.strips import Atom, Condition

#: the most disjuncts a condition's DNF may have
MAX_DISJUNCTS = 10_000
#: the most literals a condition may have once its quantifiers are expanded
MAX_EXPANDED = 100_000


@dataclass(frozen=True)
class Literal:
    """p(t..) (positive) or ¬p(t..); terms are objects, constants or '?variables'."""

    atom: Atom
    positive: bool = True


@dataclass(frozen=True)
class Equality:
    """(= t t') (positive) or ¬(= t t')."""

    left: str
    right: str
    positive: bool = True


@dataclass(frozen=True)
class AllOf:
    """φ_1 ∧ ... ∧ φ_n (true if n = 0)."""

    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class AnyOf:
    """φ_1 ∨ ... ∨ φ_n (false if n = 0)."""

    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Quantified:
    """∀ (universal) or ∃ variables (('?x', type), ...): body."""

    universal: bool
    variables: tuple[tuple[str, str], ...]
    body: Formula


Formula = Literal | Equality | AllOf | AnyOf | Quantified


class TooLarge(ValueError):
    """A compilation past MAX_EXPANDED literals or MAX_DISJUNCTS disjuncts (the message says which)."""


def free_variables(f: Formula) -> frozenset[str]:
    """The '?variables' of f not bound by one of its quantifiers."""
    if isinstance(f, Literal):
        return frozenset(t for t in f.atom.args if t.startswith("?"))
    if isinstance(f, Equality):
        return frozenset(t for t in (f.left, f.right) if t.startswith("?"))
    if isinstance(f, Quantified):
        return free_variables(f.body) - {v for v, _ in f.variables}
    return frozenset().union(*map(free_variables, f.parts))


def conjuncts(f: Formula) -> tuple[Formula, ...]:
    """φ_1..φ_n of f = φ_1 ∧ ... ∧ φ_n, nested conjunctions flattened (f itself if not one)."""
    if not isinstance(f, AllOf):
        return (f,)
    return tuple(c for part in f.parts for c in conjuncts(part))


Ground = Formula | bool
"""A ground formula after simplification: True, False, or one with no constant left inside."""


@dataclass
class _Grounding:
    """Step 1 and 2 of the module docstring, for one condition; counts the literals it makes."""

    members: Callable[[str], Sequence[str]]
    static: Callable[[Atom], bool | None]
    what: str
    made: int = 0

    def run(self, f: Formula, sigma: Mapping[str, str]) -> Ground:
        if isinstance(f, Literal):
            return self._literal(f, sigma)
        if isinstance(f, Equality):
            same = sigma.get(f.left, f.left) == sigma.get(f.right, f.right)
            return same == f.positive
        if isinstance(f, Quantified):
            return self._quantified(f, sigma)
        parts = (self.run(p, sigma) for p in f.parts)
        return _all(parts) if isinstance(f, AllOf) else _any(parts)

    def _literal(self, f: Literal, sigma: Mapping[str, str]) -> Ground:
        self.made += 1
        if self.made > MAX_EXPANDED:
            raise TooLarge(f"{self.what} has more than {MAX_EXPANDED} literals once its quantifiers are "
                           "expanded over the objects")
        atom = Atom(f.atom.predicate, tuple(sigma.get(t, t) for t in f.atom.args))
        known = self.static(atom)
        return Literal(atom, f.positive) if known is None else known == f.positive

    def _quantified(self, f: Quantified, sigma: Mapping[str, str]) -> Ground:
        variables = sorted(f.variables)
        domains = [self.members(t) for _, t in variables]
        parts = (self.run(f.body, {**sigma, **{v: o for (v, _), o in zip(variables, objects)}})
                 for objects in itertools.product(*domains))
        return _all(parts) if f.universal else _any(parts)


def _all(parts: Iterator[Ground]) -> Ground:
    """⋀ with constants folded (stops at the first False)."""
    return _folded(parts, False, AllOf)


def _any(parts: Iterator[Ground]) -> Ground:
    """⋁ with constants folded (stops at the first True)."""
    return _folded(parts, True, AnyOf)


def _folded(parts: Iterator[Ground], absorbing: bool,
            join: Callable[[tuple[Formula, ...]], Formula]) -> Ground:
    """The parts joined by `join` (AllOf, AnyOf), `absorbing` as soon as one part is it (False
    for ⋀, True for ⋁), the neutral constant dropped (the other one)."""
    kept: list[Formula] = []
    for p in parts:
        if p is absorbing:
            return absorbing
        if not isinstance(p, bool):  # the neutral constant is dropped
            kept.append(p)
    return (not absorbing) if not kept else kept[0] if len(kept) == 1 else join(tuple(kept))


Term = frozenset[tuple[Atom, bool]]
"""One disjunct of a DNF: its literals (atom, positive)."""


def _dnf(f: Formula, what: str) -> list[Term]:
    """Step 3: the disjuncts of a ground formula with no constant inside, in the order written."""
    if isinstance(f, Literal):
        return [frozenset({(f.atom, f.positive)})]
    if isinstance(f, AnyOf):
        out = list(dict.fromkeys(t for p in f.parts for t in _dnf(p, what)))
        _check_disjuncts(len(out), what)
        return out
    if not isinstance(f, AllOf):
        raise TypeError(f"not a ground formula: {f!r}")
    acc: list[Term] = [frozenset()]
    for part in f.parts:
        terms = _dnf(part, what)
        _check_disjuncts(len(acc) * len(terms), what)
        acc = list(dict.fromkeys(a | t for a in acc for t in terms if _consistent(a, t)))
    return acc


def _check_disjuncts(count: int, what: str) -> None:
    if count > MAX_DISJUNCTS:
        raise TooLarge(f"{what} has more than {MAX_DISJUNCTS} disjuncts in disjunctive normal form")


def _consistent(a: Term, b: Term) -> bool:
    """No atom is both positive and negative in a ∧ b."""
    return not any((atom, not positive) in a for atom, positive in b)


def _condition(term: Term) -> Condition:
    return Condition(frozenset(a for a, p in term if p), frozenset(a for a, p in term if not p))


def compile_condition(f: Formula, sigma: Mapping[str, str], members: Callable[[str], Sequence[str]],
                      what: str, static: Callable[[Atom], bool | None] = lambda _: None) -> list[Condition]:
    """The DNF of σ(f), its quantifiers expanded over `members(type)` (the objects of a type,
    sorted) and its equalities decided, and the atoms `static` knows (True/False; None: a fluent)
    too: [] if false, [Condition()] if true. `what` names f in a TooLarge message."""
    ground = _Grounding(members, static, what).run(f, sigma)
    if isinstance(ground, bool):
        return [Condition()] if ground else []
    return [_condition(t) for t in _dnf(ground, what)]
