"""The STRIPS model: atoms, states, actions, goals, tasks and plan validation.

A state s is a finite set of ground atoms (closed world: every atom not in s is false).
A ground action a = <pre, add, del> (plus negative preconditions pre⁻) is applicable in s
iff pre ⊆ s and pre⁻ ∩ s = ∅, and its successor is γ(s, a) = (s − del) ∪ add.
A plan a_1..a_T is valid iff every a_t is applicable in s_{t-1} = γ(s_{t-2}, a_{t-1})
and the goal holds in s_T.

Disjunctive preconditions and goals (compiled from or / imply / exists / forall by
lgp.logic.conditions) are kept in disjunctive normal form φ = ⋁_i (P_i ∧ ¬N_i), factored as
the part C common to every disjunct and the alternatives D_i = disjunct_i − C: φ holds in s
iff C holds and some D_i does. An action keeps one identity (its signature) whatever disjunct
of its precondition holds: its effects do not depend on it, so copies per disjunct would only
make the names of a skeleton ambiguous.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

from lgp.logic.type_hierarchy import TypeHierarchy

_ATOM_RE = re.compile(r"^\s*([^\s(),]+)\s*(?:\(([^()]*)\))?\s*$")


@dataclass(frozen=True, order=True)
class Atom:
    """A ground (or, inside schemas, lifted) atom p(c_1, ..., c_k)."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.predicate}({','.join(self.args)})"

    @classmethod
    def parse(cls, text: str) -> Atom:
        """Read `on(box,table)`; `p()` and `p` both denote the 0-ary atom p."""
        match = _ATOM_RE.match(text)
        if match is None:
            raise ValueError(f"not an atom: {text!r} (expected e.g. 'on(box,table)')")
        inner = (match.group(2) or "").strip()
        args = tuple(arg.strip() for arg in inner.split(",")) if inner else ()
        if any(not arg or " " in arg for arg in args):
            raise ValueError(f"not an atom: {text!r} (empty or blank argument)")
        return cls(match.group(1), args)


State = frozenset[Atom]
"""A state s: the set of atoms that are true (closed-world assumption)."""


def _atoms(atoms: Iterable[Atom]) -> str:
    return ", ".join(str(atom) for atom in sorted(atoms))


def _literals(pos: frozenset[Atom], neg: frozenset[Atom], s: State) -> list[str]:
    """The missing pos − s and the present neg ∩ s, as message parts."""
    missing, present = pos - s, neg & s
    parts = [f"missing {_atoms(missing)}"] if missing else []
    return parts + ([f"must be false: {_atoms(present)}"] if present else [])


def _none_of(alternatives: tuple[Condition, ...]) -> str:
    return f"none of {len(alternatives)} alternatives holds: " + " | ".join(f"({a})" for a in alternatives)


@dataclass(frozen=True)
class Condition:
    """A conjunction of literals: pos ⊆ s and neg ∩ s = ∅ (one disjunct of a DNF)."""

    pos: frozenset[Atom] = frozenset()
    neg: frozenset[Atom] = frozenset()

    def satisfied(self, s: State) -> bool:
        return self.pos <= s and self.neg.isdisjoint(s)

    def __or__(self, other: Condition) -> Condition:
        """The conjunction of both (the union of their literals)."""
        return Condition(self.pos | other.pos, self.neg | other.neg)

    def __str__(self) -> str:
        return " & ".join(_texts(self.pos, self.neg)) or "true"

    def pddl(self) -> str:
        """As PDDL: '(on b red)', '(and (on b red) (not (holding g b)))', '(and)' for true."""
        literals = [_pddl_atom(p) for p in sorted(self.pos)]
        literals += [f"(not {_pddl_atom(n)})" for n in sorted(self.neg)]
        return literals[0] if len(literals) == 1 else f"(and{''.join(' ' + x for x in literals)})"


def _texts(pos: frozenset[Atom], neg: frozenset[Atom]) -> list[str]:
    return [str(p) for p in sorted(pos)] + [f"not {n}" for n in sorted(neg)]


def _pddl_atom(atom: Atom) -> str:
    return f"({' '.join((atom.predicate, *atom.args))})"


def factored(disjuncts: Sequence[Condition]) -> tuple[Condition, tuple[Condition, ...]]:
    """A DNF ⋁_i disjunct_i as (C, D): C the literals common to all disjuncts, D_i = disjunct_i − C
    (duplicates dropped, order kept); D = () when one D_i is empty (then the DNF is just C).
    ValueError on an empty DNF (false: there is no C)."""
    if not disjuncts:
        raise ValueError("an empty disjunction is false: it has no factored form")
    pos = frozenset.intersection(*(d.pos for d in disjuncts))
    neg = frozenset.intersection(*(d.neg for d in disjuncts))
    rest = tuple(dict.fromkeys(Condition(d.pos - pos, d.neg - neg) for d in disjuncts))
    return Condition(pos, neg), (() if Condition() in rest else rest)


@dataclass(frozen=True)
class Action:
    """A ground action a = <pre, add, del> with negative preconditions pre⁻, and `alternatives`
    D_1..D_n when its precondition is disjunctive: then it is applicable iff pre and pre⁻ hold
    and some D_i does (the module docstring says why one action, not one copy per D_i).
    `cost`: what the action adds to (total-cost) (:action-costs; 0 without)."""

    name: str
    args: tuple[str, ...]
    pre: frozenset[Atom] = frozenset()
    pre_neg: frozenset[Atom] = frozenset()
    add: frozenset[Atom] = frozenset()
    delete: frozenset[Atom] = frozenset()
    alternatives: tuple[Condition, ...] = ()
    cost: float = 0.0

    @property
    def signature(self) -> tuple[str, ...]:
        """(name, *args): the identity of a ground action within a task."""
        return (self.name, *self.args)

    def applicable(self, s: State) -> bool:
        """a is applicable in s iff pre ⊆ s, pre⁻ ∩ s = ∅ and (no alternatives or one holds)."""
        return self.pre <= s and self.pre_neg.isdisjoint(s) and \
            (not self.alternatives or any(d.satisfied(s) for d in self.alternatives))

    def violations(self, s: State) -> str:
        """Why a is not applicable in s: the missing pre − s, the present pre⁻ ∩ s and, if no
        alternative holds, the alternatives ('' if applicable)."""
        parts = _literals(self.pre, self.pre_neg, s)
        if self.alternatives and not any(d.satisfied(s) for d in self.alternatives):
            parts.append(_none_of(self.alternatives))
        return "; ".join(parts)

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"


def successor(s: State, a: Action) -> State:
    """γ(s, a) = (s − del) ∪ add; an atom both deleted and added stays true. ValueError if not applicable."""
    if not a.applicable(s):
        raise ValueError(f"{a} is not applicable: {a.violations(s)}")
    return (s - a.delete) | a.add


def states_along(init: State, actions: Iterable[Action]) -> tuple[State, ...]:
    """The trajectory s_0 = init, s_t = γ(s_{t-1}, a_t); ValueError at the first inapplicable action."""
    states = [init]
    for a in actions:
        states.append(successor(states[-1], a))
    return tuple(states)


@dataclass(frozen=True)
class Goal:
    """A goal: pos ⊆ s and neg ∩ s = ∅ (what every disjunct shares) and, for a disjunctive goal,
    one of the `alternatives` D_1..D_n in the order written (the first that holds is the one
    met, `met`). `pos` alone is what must hold in any case."""

    pos: frozenset[Atom] = frozenset()
    neg: frozenset[Atom] = frozenset()
    alternatives: tuple[Condition, ...] = ()

    @classmethod
    def of(cls, disjuncts: Sequence[Condition]) -> Goal:
        """The goal ⋁_i disjunct_i (factored); ValueError if there is no disjunct (false)."""
        common, alternatives = factored(disjuncts)
        return cls(common.pos, common.neg, alternatives)

    @property
    def disjuncts(self) -> tuple[Condition, ...]:
        """The whole conjunctions, pos/neg with each alternative (just pos/neg without any)."""
        common = Condition(self.pos, self.neg)
        return tuple(common | d for d in self.alternatives) or (common,)

    def satisfied(self, s: State) -> bool:
        """True iff pos ⊆ s, neg ∩ s = ∅ and (no alternatives or one holds)."""
        return self.pos <= s and self.neg.isdisjoint(s) and \
            (not self.alternatives or any(d.satisfied(s) for d in self.alternatives))

    def met(self, s: State) -> Condition | None:
        """The disjunct met in s: the first whole conjunction of `disjuncts` that holds (None: none)."""
        return next((d for d in self.disjuncts if d.satisfied(s)), None)

    def atoms(self) -> frozenset[Atom]:
        """Every atom the goal mentions, in any literal of any disjunct."""
        return frozenset().union(self.pos, self.neg, *(d.pos | d.neg for d in self.alternatives))

    def violations(self, s: State) -> str:
        """The missing pos − s, the present neg ∩ s and, if no alternative holds, the
        alternatives ('' if satisfied)."""
        parts = _literals(self.pos, self.neg, s)
        if self.alternatives and not any(d.satisfied(s) for d in self.alternatives):
            parts.append(_none_of(self.alternatives))
        return "; ".join(parts)

    def __str__(self) -> str:
        """'on(a,b) & not on(b,c)'; a disjunctive goal: its disjuncts, 'on(b,red) | on(b,green)'."""
        if not self.alternatives:
            return " & ".join(_texts(self.pos, self.neg))
        return " | ".join(f"({d})" if len(d.pos) + len(d.neg) > 1 else str(d) for d in self.disjuncts)


@dataclass(frozen=True)
class _ActionIndex:
    """Successor generator: actions in signature order, indexed by their smallest precondition atom."""

    ordered: tuple[Action, ...]
    by_atom: Mapping[Atom, tuple[int, ...]]
    unconditional: tuple[int, ...]

    @classmethod
    def build(cls, actions: Iterable[Action]) -> _ActionIndex:
        ordered = tuple(sorted(actions, key=lambda a: a.signature))
        by_atom: dict[Atom, list[int]] = {}
        for i, a in enumerate(ordered):
            if a.pre:
                by_atom.setdefault(min(a.pre), []).append(i)
        unconditional = tuple(i for i, a in enumerate(ordered) if not a.pre)
        return cls(ordered, {k: tuple(v) for k, v in by_atom.items()}, unconditional)

    def applicable(self, s: State) -> tuple[Action, ...]:
        candidates = list(self.unconditional)
        for atom in s:
            candidates.extend(self.by_atom.get(atom, ()))
        return tuple(self.ordered[i] for i in sorted(candidates) if self.ordered[i].applicable(s))


@dataclass(frozen=True)
class Task:
    """A ground STRIPS task Π = <objects, actions A, initial state s_0, goal G>."""

    name: str
    domain_name: str
    objects: tuple[tuple[str, str], ...]
    """(object, type) pairs, sorted by object name; domain constants included."""
    actions: tuple[Action, ...]
    init: State
    goal: Goal
    types: TypeHierarchy = field(default_factory=TypeHierarchy)

    def __post_init__(self) -> None:
        """One object per atom across s_0, G and the actions: set operations on states then
        compare atoms by identity, not field by field (the symbolic search runs 4x faster)."""
        pool: dict[Atom, Atom] = {}

        def one(atoms: frozenset[Atom]) -> frozenset[Atom]:
            return frozenset(pool.setdefault(atom, atom) for atom in atoms)

        def both(c: Condition) -> Condition:
            return Condition(one(c.pos), one(c.neg))

        object.__setattr__(self, "init", one(self.init))
        goal = self.goal
        alternatives = tuple(map(both, goal.alternatives))
        object.__setattr__(self, "goal", Goal(one(goal.pos), one(goal.neg), alternatives))
        for a in self.actions:  # equal sets swapped in: the actions' values (and identities) stay
            for name in ("pre", "pre_neg", "add", "delete"):
                object.__setattr__(a, name, one(getattr(a, name)))
            if a.alternatives:
                object.__setattr__(a, "alternatives", tuple(map(both, a.alternatives)))

    @cached_property
    def _index(self) -> _ActionIndex:
        return _ActionIndex.build(self.actions)

    @cached_property
    def _by_signature(self) -> dict[tuple[str, ...], Action]:
        return {a.signature: a for a in self.actions}

    @property
    def object_types(self) -> Mapping[str, str]:
        """object name -> its declared type."""
        return MappingProxyType(dict(self.objects))

    def objects_of(self, type_name: str) -> tuple[str, ...]:
        """All objects whose type is type_name or a subtype of it, sorted."""
        return tuple(o for o, t in self.objects if self.types.is_subtype(t, type_name))

    def applicable_actions(self, s: State) -> tuple[Action, ...]:
        """{a ∈ A : pre ⊆ s, pre⁻ ∩ s = ∅}, sorted by signature."""
        return self._index.applicable(s)

    def action(self, signature: Sequence[str] | str) -> Action:
        """The ground action with this (name, *args) signature (or its text 'pick(r,box,table)')."""
        key = _signature_of(signature)
        found = self._by_signature.get(key)
        if found is None:
            text = f"{key[0]}({','.join(key[1:])})"
            close = difflib.get_close_matches(text, [str(a) for a in self.actions], n=5, cutoff=0.5)
            hint = f"; close matches: {', '.join(close)}" if close else ""
            raise KeyError(f"no action {text} in task {self.name}{hint}")
        return found

    def has_action(self, a: Action) -> bool:
        """True iff a is one of the task's ground actions."""
        return self._by_signature.get(a.signature) == a


def _signature_of(signature: Sequence[str] | str) -> tuple[str, ...]:
    if isinstance(signature, str):
        atom = Atom.parse(signature)
        return (atom.predicate, *atom.args)
    if not signature:
        raise KeyError("empty action signature")
    return tuple(signature)


@dataclass(frozen=True)
class PlanCheck:
    """Outcome of validating a plan; step is the index t of the failing check (None if valid).

    step = t < T: action a_{t+1} (0-based index t) is not applicable in s_t;
    step = T: all actions applied but the goal does not hold in s_T.
    """

    valid: bool
    step: int | None
    reason: str


def validate_plan(task: Task, actions: Sequence[Action]) -> PlanCheck:
    """Replay s_t = γ(s_{t-1}, a_t) from s_0 and check the goal in s_T; report the first failure."""
    s = task.init
    for t, a in enumerate(actions):
        if not task.has_action(a):
            return PlanCheck(False, t, f"step {t}: {a} is not an action of task {task.name}")
        if not a.applicable(s):
            return PlanCheck(False, t, f"step {t}: {a} is not applicable: {a.violations(s)}")
        s = successor(s, a)
    if not task.goal.satisfied(s):
        return PlanCheck(False, len(actions), f"goal not reached: {task.goal.violations(s)}")
    return PlanCheck(True, None, "plan is valid")
