"""The `pddl` library's parsers, built once per process and cached across processes.

pddl's DomainParser / ProblemParser build a new lark LALR parser from the grammar on every
construction (120-170 ms, twice per problem load). Here one lark parser with both start
symbols is built on first use, with lark's own grammar cache (a file in the temporary folder,
so later processes load it in milliseconds); each parse gets a fresh pddl transformer (they
keep per-file state), so a parse is the library's own, only faster.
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
        from pddl.parser.problem import ProblemTransformer

        tree = _lark().parse(text, start=self.start)
        transformer = DomainTransformer() if self.start == "domain" else ProblemTransformer()
        try:
            return transformer.transform(tree)
        except VisitError as e:  # the library's own exception, with its own cause kept
            raise e.orig_exc from e.orig_exc.__cause__


def domain_parser() -> CachedParser:
    return CachedParser("domain")


def problem_parser() -> CachedParser:
    return CachedParser("problem")
