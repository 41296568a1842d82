"""Loading a PDDL domain and problem into a ground STRIPS Task.

Supported: :strips, :typing (single types, no `either`), :negative-preconditions, :equality,
domain constants, :disjunctive-preconditions, :existential-preconditions,
:universal-preconditions and :quantified-preconditions (in preconditions and the goal, compiled
to STRIPS by lgp.logic.conditions: ground actions with disjunctive alternatives, a goal with
alternative conjunctions) and :action-costs (lgp.logic.pddl_costs). Names are case-insensitive
in PDDL and are lower-cased. Besides what the pddl library checks, this module checks that every
predicate, object, constant and variable used is declared, that arities match, that init/goal
arguments have the predicate's types, and that each construct's requirement is declared.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lgp.input_files import MAX_GROUND_ACTIONS
from lgp.logic.conditions import AllOf, Equality, Formula, Literal, TooLarge, compile_condition, conjuncts
from lgp.logic.grounding import ObjectsOf, Schema, ground
from lgp.logic.pddl_costs import action_cost, check_functions, check_metric, is_cost_init
from lgp.logic.pddl_errors import SUPPORTED_REQUIREMENTS, SUPPORTED_TEXT, Source, parse_with, section
from lgp.logic.pddl_formulas import Literals, Place, check_requirements, condition, effect
from lgp.logic.strips import Atom, Goal, Task
from lgp.logic.type_hierarchy import ROOT, TypeHierarchy


@dataclass(frozen=True)
class Vocabulary:
    """What a domain declares: its name, requirements, types, constants, predicate signatures
    and whether it declares the (total-cost) function."""

    name: str
    requirements: frozenset[str]
    types: TypeHierarchy
    constants: Mapping[str, str]
    predicates: Mapping[str, tuple[str, ...]]
    """predicate -> the types of its arguments."""
    total_cost: bool = False


def load_task(domain_path: str | Path, problem_path: str | Path, *, prune_static: bool = True) -> Task:
    """Parse, check and ground a PDDL domain + problem; InputError (file, line, what) on bad input.

    prune_static=False keeps ground actions whose static preconditions are false in s_0 (never applicable).
    """
    return load_task_and_domain(domain_path, problem_path, prune_static=prune_static)[0]


def load_task_and_domain(
    domain_path: str | Path, problem_path: str | Path, *, prune_static: bool = True
) -> tuple[Task, Vocabulary, tuple[Schema, ...]]:
    """load_task, plus the domain's vocabulary and lifted schemas (for layers that map names to geometry)."""
    from lgp.logic.pddl_parsers import domain_parser, problem_parser

    domain_source, problem_source = Source.read(domain_path), Source.read(problem_path)
    domain = parse_with(domain_parser(), domain_source)
    problem = parse_with(problem_parser(), problem_source)
    vocabulary, schemas = read_domain(domain, domain_source)
    task = read_problem(problem, problem_source, vocabulary, schemas, prune_static=prune_static)
    return task, vocabulary, schemas


def read_domain(domain: Any, source: Source) -> tuple[Vocabulary, tuple[Schema, ...]]:
    """The vocabulary and action schemas of a parsed pddl Domain."""
    requirements = _requirements(domain.requirements, source)
    if domain.derived_predicates:
        raise source.error(f"derived predicates are not supported ({SUPPORTED_TEXT})",
                           source.find_form(":derived"))
    total_cost = check_functions(domain.functions, requirements, source)
    types = TypeHierarchy.from_mapping({_lower(t): _lower(p) if p else None for t, p in domain.types.items()})
    constants = _typed_names(domain.constants, types, source, "constant")
    predicates = _predicates(domain.predicates, types, source)
    vocabulary = Vocabulary(_lower(domain.name), requirements, types, constants, predicates, total_cost)
    actions = sorted(domain.actions, key=lambda a: _lower(a.name))
    schemas = tuple(_schema(a, vocabulary, source) for a in actions)
    names = Counter(s.name for s in schemas)
    for name in sorted(n for n, count in names.items() if count > 1):
        raise source.error(f"action {name} is defined twice", source.find_form(f":action {name}"))
    return vocabulary, schemas


def _lower(name: Any) -> str:
    return str(name).lower()


def _requirements(requirements: Iterable[Any], source: Source) -> frozenset[str]:
    """The declared requirement names; InputError naming the first unsupported one."""
    names = sorted(str(r).lstrip(":") for r in requirements)
    for name in names:
        if name not in SUPPORTED_REQUIREMENTS:
            line = source.find_token(f":{name}")
            raise source.error(f"requirement :{name} is not supported ({SUPPORTED_TEXT})", line)
    return frozenset(names)


def _single_type(term: Any, types: TypeHierarchy, source: Source, what: str) -> str:
    """The one declared type of a typed name or variable (`object` if untyped)."""
    tags = sorted(_lower(t) for t in term.type_tags)
    if len(tags) > 1:
        raise source.error(f"{what} has an (either ...) type, which is not supported",
                           source.find_form("either"))
    type_name = tags[0] if tags else ROOT
    if type_name not in types.types:
        raise source.error(f"{what} has undeclared type {type_name}", source.find_token(type_name))
    return type_name


def _typed_names(terms: Iterable[Any], types: TypeHierarchy, source: Source, what: str) -> dict[str, str]:
    """{name: type} for declared constants or objects, sorted by name."""
    found = {}
    for term in sorted(terms, key=lambda t: _lower(t.name)):
        name = _lower(term.name)
        found[name] = _single_type(term, types, source, f"{what} {name}")
    return found


def _predicates(predicates: Iterable[Any], types: TypeHierarchy,
                source: Source) -> dict[str, tuple[str, ...]]:
    """{predicate: argument types}; InputError if a predicate is declared twice."""
    found: dict[str, tuple[str, ...]] = {}
    for p in sorted(predicates, key=lambda p: (_lower(p.name), len(p.terms))):
        name = _lower(p.name)
        if name in found:
            line = source.find_form(name, section(":predicates"))
            raise source.error(f"predicate {name} is declared twice", line)
        found[name] = tuple(_single_type(v, types, source, f"argument ?{_lower(v.name)} of {name}")
                            for v in p.terms)
    return found


def _schema(action: Any, vocabulary: Vocabulary, source: Source) -> Schema:
    """The lifted STRIPS schema of a pddl Action."""
    name = _lower(action.name)
    at = section(f":action {name}")
    params = _parameters(action, name, vocabulary, source)
    lift = _Lifter(vocabulary, frozenset(v for v, _ in params), source, at, f"action {name}")
    place = Place(source, f"the precondition of action {name}", at)
    pre = condition(action.precondition, place, lift)
    negation = source.error(f"negative precondition in action {name} needs requirement "
                            ":negative-preconditions in (:requirements ...)", source.find(_NEGATED_ATOM, at))
    check_requirements(pre, vocabulary.requirements, place, negation)
    effect_place = Place(source, f"the effect of action {name}", at)
    literals, increases = effect(action.effect, effect_place)
    _check_effect(literals, effect_place)
    cost = action_cost(increases, vocabulary.requirements, vocabulary.total_cost, effect_place)
    parts = _Split.of(pre.formula)
    return Schema(name, params, parts.pos, parts.neg, lift.atoms(literals.pos), lift.atoms(literals.neg),
                  parts.equal, parts.unequal, parts.rest, cost)


_NEGATED_ATOM = r"\(\s*not\s*\(\s*(?!=)"


@dataclass(frozen=True)
class _Split:
    """A schema's precondition: its top-level literals (for grounding's early pruning) and the rest."""

    pos: frozenset[Atom]
    neg: frozenset[Atom]
    equal: frozenset[tuple[str, str]]
    unequal: frozenset[tuple[str, str]]
    rest: Formula | None

    @classmethod
    def of(cls, formula: Formula) -> _Split:
        parts = conjuncts(formula)
        atoms = [p for p in parts if isinstance(p, Literal)]
        pairs = [p for p in parts if isinstance(p, Equality)]
        rest = tuple(p for p in parts if not isinstance(p, (Literal, Equality)))
        return cls(frozenset(a.atom for a in atoms if a.positive),
                   frozenset(a.atom for a in atoms if not a.positive),
                   frozenset((e.left, e.right) for e in pairs if e.positive),
                   frozenset((e.left, e.right) for e in pairs if not e.positive),
                   (rest[0] if len(rest) == 1 else AllOf(rest)) if rest else None)


def _parameters(action: Any, name: str, vocabulary: Vocabulary,
                source: Source) -> tuple[tuple[str, str], ...]:
    """((?x, type), ...) in declaration order; InputError on a repeated variable."""
    params = []
    for v in action.parameters:
        variable = f"?{_lower(v.name)}"
        what = f"parameter {variable} of action {name}"
        params.append((variable, _single_type(v, vocabulary.types, source, what)))
    if len({v for v, _ in params}) != len(params):
        raise source.error(f"action {name} has a repeated parameter", source.find(section(f":action {name}")))
    return tuple(params)


def _check_effect(effect: Literals, place: Place) -> None:
    if effect.equal or effect.unequal:
        raise place.error(f"'(= ...)' in {place.where} is not allowed (effects add or delete atoms)", "=")


@dataclass(frozen=True)
class _Lifter:
    """Turns pddl atoms of one action into Atoms over '?variables' and constants, checking declarations."""

    vocabulary: Vocabulary
    variables: frozenset[str]
    source: Source
    at: str
    where: str

    def term(self, term: Any, scope: frozenset[str] = frozenset()) -> str:
        if type(term).__name__ == "Variable":
            name = f"?{_lower(term.name)}"
            if name not in self.variables and name not in scope:
                raise self.source.error(f"undeclared variable {name} in {self.where}",
                                        self.source.find_token(name, self.at))
            return name
        name = _lower(term.name)
        if name not in self.vocabulary.constants:
            raise self.source.error(f"undefined constant {name} in {self.where}",
                                    self.source.find_token(name, self.at))
        return name

    def atom(self, predicate: Any, scope: frozenset[str] = frozenset()) -> Atom:
        args = tuple(self.term(t, scope) for t in predicate.terms)
        place = Place(self.source, self.where, self.at)
        _check_signature(_lower(predicate.name), args, self.vocabulary, place)
        return Atom(_lower(predicate.name), args)

    def atoms(self, predicates: Iterable[Any]) -> frozenset[Atom]:
        return frozenset(self.atom(p) for p in predicates)

    def variable(self, variable: Any) -> tuple[str, str]:
        name = f"?{_lower(variable.name)}"
        what = f"variable {name} in {self.where}"
        return name, _single_type(variable, self.vocabulary.types, self.source, what)


def _check_signature(name: str, args: tuple[str, ...], vocabulary: Vocabulary, place: Place) -> None:
    """The predicate is declared and applied to as many arguments as declared."""
    if name not in vocabulary.predicates:
        known = ", ".join(sorted(vocabulary.predicates))
        raise place.error(f"unknown predicate {name} in {place.where} (declared: {known})", name)
    arity = len(vocabulary.predicates[name])
    if len(args) != arity:
        text = f"({' '.join((name, *args))})"
        raise place.error(f"predicate {name} takes {arity} argument{'s' * (arity != 1)} "
                          f"({', '.join(vocabulary.predicates[name]) or 'none'}), got {len(args)} "
                          f"in {place.where}: {text}", name)


def read_problem(
    problem: Any, source: Source, vocabulary: Vocabulary, schemas: tuple[Schema, ...],
    prune_static: bool = True,
) -> Task:
    """The ground Task of a parsed pddl Problem over a domain's vocabulary and schemas."""
    _check_domain_name(problem, source, vocabulary)
    declared = _requirements(problem.requirements, source) | vocabulary.requirements
    check_metric(problem.metric, vocabulary.requirements, source)
    objects = _objects(problem.objects, vocabulary, source)
    grounder = _Grounder(vocabulary, objects, source)
    init = frozenset(grounder.fact(f) for f in problem.init if not is_cost_init(f, vocabulary.requirements))
    goal = grounder.goal(problem.goal, declared)
    _check_ground_size(schemas, objects, vocabulary.types, source)
    try:
        actions = ground(schemas, objects, vocabulary.types, init, prune_static)
    except TooLarge as e:
        raise source.error(str(e), source.find_form(":objects")) from None
    return Task(_lower(problem.name), vocabulary.name, tuple(sorted(objects.items())), actions, init, goal,
                vocabulary.types)


def _check_ground_size(schemas: tuple[Schema, ...], objects: Mapping[str, str], types: TypeHierarchy,
                       source: Source) -> None:
    """Refuse a task whose grounding could exceed MAX_GROUND_ACTIONS (bounded by the product of the
    type-compatible objects of each parameter), before any is built: grounding and the search
    that follows take time and memory in proportion."""
    per_type = Counter(objects.values())
    members: dict[str, int] = {}
    sizes = {}
    for schema in schemas:
        count = 1
        for _, wanted in schema.params:
            if wanted not in members:
                members[wanted] = sum(n for t, n in per_type.items() if types.is_subtype(t, wanted))
            count *= members[wanted]
        sizes[schema.name] = count
    total = sum(sizes.values())
    if total > MAX_GROUND_ACTIONS:
        worst = max(sizes, key=lambda n: sizes[n])
        raise source.error(f"the task grounds to up to {total} actions ({worst}: {sizes[worst]}) over "
                           f"{len(objects)} objects; lgp grounds at most {MAX_GROUND_ACTIONS}",
                           source.find_form(":objects"))


def _check_domain_name(problem: Any, source: Source, vocabulary: Vocabulary) -> None:
    wanted = _lower(problem.domain_name)
    if wanted != vocabulary.name:
        raise source.error(f"problem is for domain {wanted}, but the domain file defines domain "
                           f"{vocabulary.name}", source.find_form(":domain"))


def _objects(terms: Iterable[Any], vocabulary: Vocabulary, source: Source) -> dict[str, str]:
    """Domain constants plus problem objects: {name: type}."""
    objects = _typed_names(terms, vocabulary.types, source, "object")
    for name in sorted(objects.keys() & vocabulary.constants.keys()):
        raise source.error(f"object {name} is already a constant of domain {vocabulary.name}",
                           source.find_token(name, section(":objects")))
    return dict(sorted({**vocabulary.constants, **objects}.items()))


@dataclass(frozen=True)
class _Grounder:
    """Turns pddl init facts and goal literals into ground Atoms, checking objects, arities and types."""

    vocabulary: Vocabulary
    objects: Mapping[str, str]
    source: Source

    def fact(self, formula: Any) -> Atom:
        place = Place(self.source, "the initial state", section(":init"))
        name = type(formula).__name__
        if name == "Not":
            raise place.error("negative literal in the initial state (:init lists the true atoms only)",
                              "not")
        if name != "Predicate":
            raise place.error(f"numeric fluent in the initial state is not supported ({SUPPORTED_TEXT})", "=")
        return self.atom(formula, place)

    def goal(self, formula: Any, declared: frozenset[str]) -> Goal:
        """The goal in factored DNF (its quantifiers expanded over the objects, its equalities
        decided); InputError if a construct's requirement is not declared (in the domain or the
        problem), if it is too large, or if it is false whatever the state."""
        place = Place(self.source, "the goal", section(":goal"))
        reading = condition(formula, place, _GoalLeaves(self, place), precondition=False)
        negation = self.source.error("negative goal needs requirement :negative-preconditions in the domain",
                                     self.source.find(_NEGATED_ATOM, place.section))
        check_requirements(reading, declared, place, negation)
        try:
            disjuncts = compile_condition(reading.formula, {}, ObjectsOf(self.objects, self.vocabulary.types),
                                          "the goal")
        except TooLarge as e:
            raise place.error(str(e)) from None
        if not disjuncts:
            raise place.error("the goal is false in every state (its quantifiers expanded over the objects "
                              "and its (= ...) decided, no disjunct is left)")
        return Goal.of(disjuncts)

    def atom(self, predicate: Any, place: Place, scope: frozenset[str] = frozenset()) -> Atom:
        """An atom of the init or the goal (quantified variables in `scope` allowed), its objects'
        types checked (a variable ranges over its type's objects: atoms of other types stay false)."""
        name = _lower(predicate.name)
        args = tuple(self.argument(t, place, scope) for t in predicate.terms)
        _check_signature(name, args, self.vocabulary, place)
        for i, (arg, wanted) in enumerate(zip(args, self.vocabulary.predicates[name]), 1):
            if arg in scope:
                continue
            if not self.vocabulary.types.is_subtype(self.objects[arg], wanted):
                raise self.source.error(f"object {arg} has type {self.objects[arg]}, but argument {i} of "
                                        f"{name} must be {wanted} (in {place.where})",
                                        self.source.find_token(arg, place.section))
        return Atom(name, args)

    def argument(self, term: Any, place: Place, scope: frozenset[str] = frozenset()) -> str:
        name = _lower(term.name)
        if type(term).__name__ == "Variable":
            if f"?{name}" in scope:
                return f"?{name}"
            raise self.source.error(f"variable ?{name} in {place.where} (only objects are allowed, and "
                                    "variables of an enclosing exists or forall)",
                                    self.source.find_token(f"?{name}", place.section))
        if name not in self.objects:
            raise self.source.error(f"undefined object {name} in {place.where}",
                                    self.source.find_token(name, place.section))
        return name


@dataclass(frozen=True)
class _GoalLeaves:
    """The leaves of the goal's condition (lgp.logic.pddl_formulas.Leaves), read by a _Grounder."""

    grounder: _Grounder
    place: Place

    def atom(self, predicate: Any, scope: frozenset[str]) -> Atom:
        return self.grounder.atom(predicate, self.place, scope)

    def term(self, term: Any, scope: frozenset[str]) -> str:
        return self.grounder.argument(term, self.place, scope)

    def variable(self, variable: Any) -> tuple[str, str]:
        name = f"?{_lower(variable.name)}"
        types = self.grounder.vocabulary.types
        return name, _single_type(variable, types, self.grounder.source, f"variable {name} in the goal")
