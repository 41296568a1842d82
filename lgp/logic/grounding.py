"""Grounding: instantiate lifted action schemas over the type-compatible objects.

A schema a(x_1, ..., x_k) with parameters x_i - T_i is instantiated by every substitution
σ: x_i ↦ o_i with type(o_i) ⊑ T_i, giving σ(a) = <σ(pre), σ(pre⁻), σ(add), σ(del)>.
(= x y) and (not (= x y)) are decided while σ is built. A predicate is static if no schema
adds or deletes it, so its atoms keep their s_0 truth value in every reachable state; σ(a)
with a static atom in σ(pre) − s_0 or in σ(pre⁻) ∩ s_0 is never applicable and is pruned.

A schema whose precondition is more than a conjunction of literals keeps those literals as
above and the rest as one `condition` formula (lgp.logic.conditions), compiled for each σ into
the action's disjunctive alternatives, its static atoms decided by s_0 (when pruning): a σ(a)
whose condition is false is never applicable and is pruned too.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace

from lgp.input_files import MAX_GROUND_ACTIONS
from lgp.logic.conditions import Formula, TooLarge, compile_condition, free_variables
from lgp.logic.strips import Action, Atom, Condition, State, factored
from lgp.logic.type_hierarchy import TypeHierarchy

Binding = Mapping[str, str]
"""A partial substitution σ: variable ('?x') -> object."""


def is_variable(term: str) -> bool:
    """Variables are written with a leading '?', constants without."""
    return term.startswith("?")


@dataclass(frozen=True)
class Schema:
    """A lifted action: atoms over variables ('?x') and constants, plus (in)equality constraints."""

    name: str
    params: tuple[tuple[str, str], ...]
    """(variable, type) pairs in declaration order, e.g. (('?r', 'robot'), ('?o', 'movable'))."""
    pre: frozenset[Atom] = frozenset()
    pre_neg: frozenset[Atom] = frozenset()
    add: frozenset[Atom] = frozenset()
    delete: frozenset[Atom] = frozenset()
    equal: frozenset[tuple[str, str]] = frozenset()
    unequal: frozenset[tuple[str, str]] = frozenset()
    condition: Formula | None = None
    """The rest of the precondition (or, quantifiers, ...), in NNF; None: there is none."""
    cost: float = 0.0
    """What the action adds to (total-cost)."""

    def __post_init__(self) -> None:
        declared = {v for v, _ in self.params}
        used = {t for atom in self.atoms() for t in atom.args if is_variable(t)}
        used |= {t for pair in self.equal | self.unequal for t in pair if is_variable(t)}
        used |= free_variables(self.condition) if self.condition is not None else set()
        if used - declared or len(declared) != len(self.params):
            raise ValueError(f"schema {self.name}: undeclared or repeated variables "
                             f"{sorted(used - declared)}")

    def atoms(self) -> Iterator[Atom]:
        """Every atom mentioned in pre, pre⁻, add or del."""
        for part in (self.pre, self.pre_neg, self.add, self.delete):
            yield from part


def fluent_predicates(schemas: Sequence[Schema]) -> frozenset[str]:
    """Predicates some schema adds or deletes; all others are static."""
    return frozenset(atom.predicate for s in schemas for atom in s.add | s.delete)


def substitute(atom: Atom, sigma: Binding) -> Atom:
    """σ(p(t_1..t_k)) = p(σ(t_1)..σ(t_k)); constants map to themselves."""
    return Atom(atom.predicate, tuple(sigma.get(t, t) for t in atom.args))


Check = tuple[int, Callable[[Binding], bool]]
"""A test on σ, decided once the first `int` parameters are bound."""


def _depth(terms: Sequence[str], order: Mapping[str, int]) -> int:
    return max((order[t] + 1 for t in terms if is_variable(t)), default=0)


def _checks(schema: Schema, static: Callable[[str], bool], init: State) -> list[Check]:
    """Static-atom and (in)equality tests, each tagged with how many parameters it needs bound."""
    order = {v: i for i, (v, _) in enumerate(schema.params)}
    checks: list[Check] = []
    for atom in (a for a in schema.pre if static(a.predicate)):
        checks.append((_depth(atom.args, order), _initially(atom, init, True)))
    for atom in (a for a in schema.pre_neg if static(a.predicate)):
        checks.append((_depth(atom.args, order), _initially(atom, init, False)))
    for x, y in schema.equal:
        checks.append((_depth((x, y), order), _same(x, y, True)))
    for x, y in schema.unequal:
        checks.append((_depth((x, y), order), _same(x, y, False)))
    return checks


def _initially(atom: Atom, init: State, holds: bool) -> Callable[[Binding], bool]:
    """The test that σ(atom) is in s_0 (`holds`) or is not."""
    if holds:
        return lambda s: substitute(atom, s) in init
    return lambda s: substitute(atom, s) not in init


def _same(x: str, y: str, equal: bool) -> Callable[[Binding], bool]:
    """The test that σ(x) = σ(y) (`equal`) or σ(x) ≠ σ(y)."""
    if equal:
        return lambda s: s.get(x, x) == s.get(y, y)
    return lambda s: s.get(x, x) != s.get(y, y)


def _bindings(
    schema: Schema, domains: Sequence[Sequence[str]], checks: list[Check]
) -> Iterator[dict[str, str]]:
    """Backtracking over x_1..x_k; each check runs as soon as its variables are bound."""
    by_depth: dict[int, list[Callable[[Binding], bool]]] = {}
    for depth, test in checks:
        by_depth.setdefault(depth, []).append(test)
    variables = [v for v, _ in schema.params]

    def extend(sigma: dict[str, str], i: int) -> Iterator[dict[str, str]]:
        if not all(test(sigma) for test in by_depth.get(i, ())):
            return
        if i == len(variables):
            yield dict(sigma)
            return
        for obj in domains[i]:
            sigma[variables[i]] = obj
            yield from extend(sigma, i + 1)
        sigma.pop(variables[i], None)

    yield from extend({}, 0)


def instantiate(schema: Schema, sigma: Binding) -> Action:
    """σ(a) = <σ(pre), σ(pre⁻), σ(add), σ(del)>, named a(σ(x_1), ..., σ(x_k))."""
    def part(atoms: frozenset[Atom]) -> frozenset[Atom]:
        return frozenset(substitute(atom, sigma) for atom in atoms)

    args = tuple(sigma[v] for v, _ in schema.params)
    return Action(schema.name, args, part(schema.pre), part(schema.pre_neg), part(schema.add),
                  part(schema.delete), cost=schema.cost)


def with_condition(action: Action, disjuncts: Sequence[Condition]) -> Action | None:
    """The action with its precondition conjoined with ⋁ disjuncts: their common literals join
    pre/pre⁻, the rest become its alternatives (those contradicting pre/pre⁻ dropped); None if
    no disjunct is left (never applicable)."""
    disjuncts = [d for d in disjuncts if d.pos.isdisjoint(action.pre_neg) and d.neg.isdisjoint(action.pre)]
    if not disjuncts:
        return None
    common, alternatives = factored(disjuncts)
    return replace(action, pre=action.pre | common.pos, pre_neg=action.pre_neg | common.neg,
                   alternatives=alternatives)


def ground(
    schemas: Sequence[Schema],
    objects: Mapping[str, str],
    types: TypeHierarchy,
    init: State,
    prune_static: bool = True,
) -> tuple[Action, ...]:
    """All σ(a) over type-compatible objects (whose static preconditions hold in s_0), sorted by
    signature."""
    fluent = fluent_predicates(schemas)
    actions: list[Action] = []
    members = ObjectsOf(objects, types)
    static = _static_truth(fluent, init) if prune_static else _unknown
    for schema in schemas:
        domains = [members(pt) for _, pt in schema.params]
        checks = _checks(schema, lambda p: prune_static and p not in fluent, init)
        for sigma in _bindings(schema, domains, checks):
            action = _ground_action(schema, sigma, members, static)
            if action is not None:
                actions.append(action)
    _check_alternatives(actions)
    return tuple(sorted(actions, key=lambda a: a.signature))


def _ground_action(schema: Schema, sigma: Binding, members: Callable[[str], Sequence[str]],
                   static: Callable[[Atom], bool | None]) -> Action | None:
    """σ(a), its condition (if any) compiled into alternatives; None if that condition is false."""
    action = instantiate(schema, sigma)
    if schema.condition is None:
        return action
    disjuncts = compile_condition(schema.condition, sigma, members, f"the precondition of {action}", static)
    return with_condition(action, disjuncts)


def _unknown(atom: Atom) -> bool | None:
    return None


@dataclass
class ObjectsOf:
    """type -> its objects (of it or a subtype), sorted by name; computed once per type (not per
    schema, parameter or quantifier)."""

    objects: Mapping[str, str]
    types: TypeHierarchy
    known: dict[str, list[str]] = field(default_factory=dict)

    def __call__(self, type_name: str) -> list[str]:
        if type_name not in self.known:
            self.known[type_name] = sorted(o for o, t in self.objects.items()
                                           if self.types.is_subtype(t, type_name))
        return self.known[type_name]


def _static_truth(fluent: frozenset[str], init: State) -> Callable[[Atom], bool | None]:
    """An atom's truth in every state if no action changes its predicate (None for a fluent)."""
    return lambda atom: None if atom.predicate in fluent else atom in init


def _check_alternatives(actions: Sequence[Action]) -> None:
    """Refuse more than MAX_GROUND_ACTIONS ground actions counting each alternative as one (as
    many as a compilation into one copy per disjunct would make): each is tested in every state."""
    total = sum(max(1, len(a.alternatives)) for a in actions)
    if total > MAX_GROUND_ACTIONS:
        worst = max(actions, key=lambda a: len(a.alternatives))
        raise TooLarge(f"the task compiles to {total} ground actions counting each disjunct of a "
                       f"precondition ({worst}: {len(worst.alternatives)}); lgp grounds at most "
                       f"{MAX_GROUND_ACTIONS}")
