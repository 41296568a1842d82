"""Reading PDDL files and turning whatever goes wrong into a one-line InputError with file and line.

The pddl library reports syntax errors as multi-line lark exceptions, missing requirements as
PDDLMissingRequirementError, some semantic errors as PDDLParsingError, PDDLValidationError,
lark.ParseError or ValueError, and crashes with TypeError on an action without :precondition
or :effect. Everything is caught here; lines are taken from lark or found by searching the text.
"""

from __future__ import annotations

import contextlib
import re
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

from lgp.errors import InputError
from lgp.input_files import MAX_PDDL_BYTES, MAX_PDDL_DEPTH, read_text

SUPPORTED_REQUIREMENTS = ("strips", "typing", "negative-preconditions", "equality",
                          "disjunctive-preconditions", "existential-preconditions", "universal-preconditions",
                          "quantified-preconditions", "action-costs")
_OTHERS = [f":{r}" for r in SUPPORTED_REQUIREMENTS if not r.endswith("-preconditions")]
_CONDITIONS = [f":{r.removesuffix('preconditions')}" for r in SUPPORTED_REQUIREMENTS
               if r.endswith("-preconditions")]
SUPPORTED_TEXT = f"lgp supports {', '.join(_OTHERS)} and {', '.join(_CONDITIONS)}preconditions"

_NAME_CHAR = r"[\w\-]"


@dataclass(frozen=True)
class Source:
    """A PDDL file's path and text, with searches that return 1-based line numbers."""

    path: str
    text: str

    @classmethod
    def read(cls, path: str | Path) -> Source:
        """Read a UTF-8 text file within the PDDL cap; InputError if missing, not a regular file, too
        large, binary, not UTF-8, or nested deeper than lgp parses (lgp.input_files)."""
        source = cls(str(path), read_text(path, MAX_PDDL_BYTES, "PDDL"))
        source.check_depth()
        return source

    def check_depth(self) -> None:
        """Refuse parentheses nested deeper than MAX_PDDL_DEPTH (the parser would recurse or crawl)."""
        depth = 0
        for match in re.finditer(r"[()]", self.code):
            depth += 1 if match.group() == "(" else -1
            if depth > MAX_PDDL_DEPTH:
                raise self.error(f"parentheses nested more than {MAX_PDDL_DEPTH} deep",
                                 self.line_at(match.start()))

    @cached_property
    def code(self) -> str:
        """The text with ;-comments blanked out (same length, so offsets and lines are kept)."""
        return re.sub(r";[^\n]*", lambda m: " " * len(m.group()), self.text)

    def line_at(self, offset: int) -> int:
        return self.text.count("\n", 0, offset) + 1

    def find(self, pattern: str, after: str | None = None, nth: int = 1) -> int | None:
        """Line of the nth match of a regex (case-insensitive); with `after`, only inside that section."""
        start, end = 0, len(self.code)
        if after is not None:
            anchor = re.search(after, self.code, re.IGNORECASE)
            if anchor is None:
                return None
            start, end = anchor.start(), self.extent(anchor.start())
        return self.nth_line(pattern, start, end, nth)

    def nth_line(self, pattern: str, start: int, end: int, nth: int = 1) -> int | None:
        """Line of the nth match of a regex in code[start:end]."""
        for i, match in enumerate(re.finditer(pattern, self.code[start:end], re.IGNORECASE), 1):
            if i == nth:
                return self.line_at(start + match.start())
        return None

    def count(self, pattern: str, start: int = 0, end: int | None = None) -> int:
        """How many times a regex matches in code[start:end]."""
        return len(re.findall(pattern, self.code[start:end], re.IGNORECASE))

    def extent(self, start: int) -> int:
        """The offset just past the ')' closing the '(' at or after start (end of text if unbalanced)."""
        depth = 0
        for match in re.finditer(r"[()]", self.code[start:]):
            depth += 1 if match.group() == "(" else -1
            if depth == 0:
                return start + match.end()
        return len(self.code)

    def find_token(self, token: str, after: str | None = None, nth: int = 1) -> int | None:
        """Line of the nth occurrence of a whole PDDL name (or '?var')."""
        return self.find(token_pattern(token), after, nth)

    def find_form(self, head: str, after: str | None = None) -> int | None:
        """Line of the first '(head ...' form, e.g. head 'or' or ':action pick'."""
        words = r"\s+".join(re.escape(w) for w in head.split())
        return self.find(rf"\(\s*{words}(?!{_NAME_CHAR})", after)

    @property
    def is_problem(self) -> bool:
        """A problem file names its domain with '(:domain ...)'; a domain file does not."""
        return self.find_form(":domain") is not None

    def error(self, message: str, line: int | None = None) -> InputError:
        return InputError(self.path, message, line)


def token_pattern(token: str) -> str:
    """A regex for a whole PDDL name: 'box' matches in '(on box t)' but not in 'boxes' or '?box'."""
    return rf"(?<![\w\-?]){re.escape(token)}(?!{_NAME_CHAR})"


def section(keyword: str) -> str:
    """A regex for the start of a section such as ':goal' or ':action pick' (for Source.find's `after`)."""
    words = r"\s+".join(re.escape(w) for w in keyword.split())
    return rf"\(\s*{words}(?!{_NAME_CHAR})"


@contextlib.contextmanager
def _tracebacklimit_kept() -> Iterator[None]:
    """pddl sets sys.tracebacklimit = 0 while parsing and leaves it there after an error; undo that."""
    missing = object()
    old = getattr(sys, "tracebacklimit", missing)
    try:
        yield
    finally:
        if old is missing:
            with contextlib.suppress(AttributeError):
                del sys.tracebacklimit
        else:
            sys.tracebacklimit = old  # type: ignore[assignment]


def parse_with(parser: Callable[[str], Any], source: Source) -> Any:
    """parser(source.text) (the text read within its cap, not the file again), with every failure
    translated into an InputError for source."""
    from lark.exceptions import UnexpectedInput

    from lgp.logic.pddl_syntax import syntax_error

    with _tracebacklimit_kept():
        try:
            return parser(source.text)
        except UnexpectedInput as exc:
            raise syntax_error(source, exc) from None
        except Exception as exc:  # the library raises many kinds; none may escape as a traceback
            raise library_error(source, exc) from exc


def library_error(source: Source, exc: Exception) -> InputError:
    """Translate a non-syntax exception raised by the pddl library."""
    requirement = getattr(exc, "requirement", None)
    if requirement is not None:
        return requirement_error(source, str(requirement).lstrip(":"))
    if isinstance(exc, TypeError) and "NoneType" in str(exc):
        return _missing_body_error(source) or _generic_error(source, exc)
    if match := re.match(r"Constant '(.+?)' not defined", str(exc)):
        return source.error(f"undefined constant {match.group(1)}", source.find_token(match.group(1)))
    return _generic_error(source, exc)


_CONSTRUCTS = {
    "disjunctive-preconditions": ("or", "imply"),
    "universal-preconditions": ("forall",),
    "existential-preconditions": ("exists",),
    "quantified-preconditions": ("forall", "exists"),
    "conditional-effects": ("when", "forall"),
    "non-deterministic": ("oneof",),
    "numeric-fluents": (":functions", ">=", "<=", ">", "<", "increase", "decrease", "assign", "scale-up",
                        "scale-down"),
    "equality": ("=",),
    "action-costs": (":functions", "increase"),
    "typing": (":types",),
}


def requirement_error(source: Source, requirement: str) -> InputError:
    """A construct that needs `requirement` was used; name the construct, the requirement and the line."""
    found = [(line, kw) for kw in _CONSTRUCTS.get(requirement, ()) if (line := source.find_form(kw))]
    line, keyword = min(found) if found else (None, None)
    construct = f"'({keyword} ...)'" if keyword else "a construct"
    if requirement not in SUPPORTED_REQUIREMENTS:
        return source.error(f"{construct} needs requirement :{requirement}, which is not supported "
                            f"({SUPPORTED_TEXT})", line)
    if source.is_problem:  # the library never allows these in a problem's goal, whatever the requirements
        return source.error(f"{construct} is not supported in a problem's :goal", line)
    return source.error(f"{construct} needs requirement :{requirement} in (:requirements ...)", line)


def _missing_body_error(source: Source) -> InputError | None:
    """The library crashes on an action without :precondition or :effect; say which one."""
    for match in re.finditer(rf"\(\s*:action\s+({_NAME_CHAR}+)", source.code, re.IGNORECASE):
        end = source.code.find(":action", match.end())
        body = source.code[match.end():end if end >= 0 else None].lower()
        for part in (":precondition", ":effect"):
            if part not in body:
                message = (f"action {match.group(1)} has no {part} (the pddl library requires one; "
                           f"write '{part} ()' for none)")
                return source.error(message, source.line_at(match.start()))
    return None


_QUOTED = re.compile(r"'([A-Za-z][\w\-]*)'")
_TYPED_LISTS = r"\(\s*:(?:objects|constants|types)(?![\w\-])|:parameters\s*(?=\()"


def _generic_error(source: Source, exc: Exception) -> InputError:
    """Use the shortest informative message (the cause's, if any) and locate its first quoted name."""
    cause = exc.__cause__ if isinstance(exc.__cause__, ValueError) else exc
    message = " ".join(str(cause).split()) or type(exc).__name__
    if match := re.match(r"types \[(.*?)\] of term .* are not in available types", message):
        name = match.group(1).strip("'")
        return source.error(f"undeclared type {name}", source.find_token(name))
    if "numeric" in message:
        return requirement_error(source, "numeric-fluents")
    if "action costs requirement is not specified" in message:
        return requirement_error(source, "action-costs")
    message = re.sub(r"Variable\((\w[\w\-]*)\)", r"?\1", message)
    names = _QUOTED.findall(message)
    repeated = "duplicate" in message or "previous known" in message
    line = None
    if names:
        line = _repeated_line(source, names[0]) if repeated else _unique_line(source, names[0])
    return source.error(f"invalid PDDL: {message}", line)


def _unique_line(source: Source, name: str) -> int | None:
    """The line of name if it occurs exactly once (an ambiguous line would mislead)."""
    return source.find_token(name) if source.count(token_pattern(name)) == 1 else None


def _repeated_line(source: Source, name: str) -> int | None:
    """The line of the second occurrence of name (or ?name) inside one typed list."""
    pattern = rf"(?<![\w\-?])\??{re.escape(name)}(?!{_NAME_CHAR})"
    for match in re.finditer(_TYPED_LISTS, source.code, re.IGNORECASE):
        start = match.end() if match.group().startswith(":") else match.start()
        end = source.extent(start)
        if source.count(pattern, start, end) >= 2:
            return source.nth_line(pattern, start, end, 2)
    return None
