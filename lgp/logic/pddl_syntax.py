"""One-line descriptions of lark syntax errors in PDDL files.

lark reports the unexpected token and the set of terminals the grammar allowed there; this
turns them into e.g. "syntax error: unexpected ':action', expected a predicate name".
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from lgp.errors import InputError
from lgp.logic.pddl_errors import SUPPORTED_TEXT, Source

_SYMBOLS = {
    "LPAR": "'('", "RPAR": "')'", "QMARK": "'?'", "TYPE_SEP": "'-'", "$END": "end of file",
    "NUMBER": "a number", "EQUAL_OP": "'='", "GREATER_OP": "'>'", "LESSER_OP": "'<'",
    "GREATER_EQUAL_OP": "'>='", "LESSER_EQUAL_OP": "'<='", "MINUS": "'-'", "PLUS": "'+'",
    "TIMES": "'*'", "DIVIDE": "'/'", "DOMAIN_P": "':domain'",
}
_SECTION_KEYWORDS = frozenset({
    "REQUIREMENTS", "TYPES", "CONSTANTS", "PREDICATES", "FUNCTIONS", "ACTION", "PARAMETERS",
    "PRECONDITION", "EFFECT", "DERIVED", "OBJECTS", "INIT", "GOAL", "METRIC",
})
_REQUIREMENT_TERMINALS = frozenset({
    "STRIPS", "TYPING", "EQUALITY", "ADL", "NON_DETERMINISTIC", "NEG_PRECONDITION", "DIS_PRECONDITION",
    "DERIVED_PREDICATES", "CONDITIONAL_EFFECTS", "EXISTENTIAL_PRECONDITIONS", "UNIVERSAL_PRECONDITIONS",
    "QUANTIFIED_PRECONDITIONS", "NUMERIC_FLUENTS", "FLUENTS", "ACTION_COSTS",
})
_NAME_AFTER = {
    "ACTION": "an action name", "DOMAIN": "a domain name", "DOMAIN_P": "a domain name",
    "PROBLEM": "a problem name", "QMARK": "a variable name", "TYPE_SEP": "a type name",
}
_PREDICATE_SECTIONS = frozenset({":predicates", ":precondition", ":effect", ":init", ":goal"})


def syntax_error(source: Source, exc: Any) -> InputError:
    """Translate a lark UnexpectedToken / UnexpectedCharacters / UnexpectedEOF into one line."""
    token = getattr(exc, "token", None)
    offset = getattr(exc, "pos_in_stream", None)
    if token is not None:
        offset = None if token.type == "$END" else token.start_pos
        found = "end of file" if token.type == "$END" else f"'{token.value}'"
    elif offset is not None:
        found = f"'{_word_at(source.text, offset)}'"
    else:
        found = "end of file"
    expected = set(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    if expected & _REQUIREMENT_TERMINALS and found.startswith("':"):
        return source.error(f"unknown requirement {found[1:-1]} ({SUPPORTED_TEXT})", exc.line)
    context = _Context(_previous_type(exc), _open_section(source, offset))
    message = f"syntax error: unexpected {found}"
    if expected:
        message += f", expected {_alternatives(expected, context)}"
    line = getattr(exc, "line", None)
    return source.error(message, line if isinstance(line, int) and line > 0 else None)


def _word_at(text: str, offset: int) -> str:
    match = re.compile(r"[^\s()]+|.").match(text, offset)
    return match.group() if match else "?"


def _previous_type(exc: Any) -> str | None:
    history = getattr(exc, "token_history", None) or ()
    return getattr(history[-1], "type", None) if history else None  # lark puts None there at the start


def _open_section(source: Source, offset: int | None) -> str | None:
    """The innermost '(:keyword' still open at offset, e.g. ':predicates'."""
    if offset is None:
        return None
    stack: list[str | None] = []
    for match in re.finditer(r"\(\s*(:[\w\-]+)?|\)", source.code[:offset]):
        if match.group().startswith("("):
            stack.append(match.group(1))
        elif stack:
            stack.pop()
    return next((s.lower() for s in reversed(stack) if s), None)


@dataclass(frozen=True)
class _Context:
    """Where the error is: the previous token's terminal and the enclosing section keyword."""

    previous: str | None
    section: str | None

    def name(self) -> str:
        """What kind of NAME the grammar wants here."""
        if self.previous in _NAME_AFTER:
            return _NAME_AFTER[self.previous]
        if self.previous == "LPAR" and self.section in _PREDICATE_SECTIONS:
            return "a predicate name"
        return "a name"


def _describe(terminal: str, context: _Context) -> str:
    if terminal == "NAME":
        return context.name()
    if terminal in _SYMBOLS:
        return _SYMBOLS[terminal]
    if terminal in _REQUIREMENT_TERMINALS:
        return "a requirement"
    if terminal in _SECTION_KEYWORDS:
        return f"':{terminal.lower()}'"
    return f"'{terminal.lower().replace('_', '-')}'"


def _alternatives(terminals: set[str], context: _Context) -> str:
    """'a name', "a name or ')'", "'(', ')' or ':effect'": at most five, in a stable order."""
    words = sorted({_describe(t, context) for t in terminals}, key=lambda w: (not w[0].isalpha(), w))
    if len(words) > 5:
        words = words[:4] + ["..."]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]
