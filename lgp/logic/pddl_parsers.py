"""The `pddl` library's parsers, built once per process and cached across processes.

pddl's DomainParser / ProblemParser build a new lark LALR parser from the grammar on every
construction (120-170 ms, twice per problem load). Here one lark parser with both start
symbols is built on first use, with lark's own grammar cache (a file in the temporary folder,
so later processes load it in milliseconds); each parse gets a fresh pddl transformer (they
keep per-file state), so a parse is the library's own, only faster.

One difference: a problem's goal may use or, imply, exists, forall and '='. The library
checks their requirements in a problem against those of an inner domain transformer that it
never fills, so it refuses them always (and cannot read a quantifier's variables there);
lgp.logic.pddl_reader checks them itself, against the domain's and the problem's requirements.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from lark import Lark
from lark.exceptions import VisitError


@lru_cache(maxsize=1)
def _lark() -> Lark:
    from pddl.parser import GRAMMAR_FILE, PARSERS_DIRECTORY

    return Lark(GRAMMAR_FILE.read_text(), parser="lalr", import_paths=[PARSERS_DIRECTORY],
                start=["domain", "problem"], cache=True)


class CachedParser:
    """Callable like pddl's parsers: text -> pddl Domain or Problem; the library's exceptions
    raised from its transformer come out as themselves (not wrapped in lark's VisitError)."""

    def __init__(self, start: str) -> None:
        self.start = start

    def __call__(self, text: str) -> Any:
        from pddl.parser.domain import DomainTransformer

        tree = _lark().parse(text, start=self.start)
        transformer = DomainTransformer() if self.start == "domain" else _goal_transformer()()
        try:
            return transformer.transform(tree)
        except VisitError as e:  # the library's own exception, with its own cause kept
            raise e.orig_exc from e.orig_exc.__cause__


@lru_cache(maxsize=1)
def _goal_transformer() -> type:
    """pddl's ProblemTransformer, with or, imply, exists, forall and '=' allowed in the goal."""
    from pddl.parser.problem import ProblemTransformer
    from pddl.requirements import Requirements

    class GoalTransformer(ProblemTransformer):
        def __init__(self) -> None:
            super().__init__()
            self._domain_transformer._extended_requirements = {
                Requirements.DIS_PRECONDITION, Requirements.EXISTENTIAL_PRECONDITION,
                Requirements.UNIVERSAL_PRECONDITION, Requirements.EQUALITY}

        def typed_list_variable(self, args: Any) -> Any:  # the quantifiers' variables
            return self._domain_transformer.typed_list_variable(args)

        def type_def(self, args: Any) -> Any:
            return self._domain_transformer.type_def(args)

    return GoalTransformer


def domain_parser() -> CachedParser:
    return CachedParser("domain")


def problem_parser() -> CachedParser:
    return CachedParser("problem")
