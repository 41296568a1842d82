"""Checked reading of YAML values: every number finite and in range, every entry's keys known,
each refusal an InputError naming the file, the line and the key path (YamlDoc.error).

YAML gives any type anywhere (`fingers: 3`, `steps: .inf`, `start: abc`); these helpers turn
each into the one type the key needs or say what was expected instead.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from lgp.problem.yaml_file import YamlDoc, shown


def listing(items: Iterable[str], at_most: int = 20) -> str:
    """`a, b, c` (the first `at_most`, then how many in all): a message stays one readable line."""
    items = list(items)
    more = f", ... ({len(items)} in all)" if len(items) > at_most else ""
    return ", ".join(items[:at_most]) + more


def known_keys(doc: YamlDoc, entry: dict[Any, Any], allowed: Iterable[str], *keys: str | int) -> None:
    """Refuse a key of `entry` that is not in `allowed`, listing the allowed ones."""
    valid = tuple(allowed)
    for key in entry:
        if key not in valid:
            raise doc.error(f"unknown key {shown(key)} (allowed: {', '.join(valid)})", *keys, str(key))


def mapping(doc: YamlDoc, value: Any, what: str, *keys: str | int) -> dict[Any, Any]:
    """`value` if it is a mapping; `what` says what it maps (for the message)."""
    if not isinstance(value, dict):
        raise doc.error(f"expected a mapping ({what}), got {shown(value)}", *keys)
    return value


def is_number(value: Any) -> bool:
    """A YAML int or float (not a bool: YAML reads `yes` as True, and True == 1 in Python)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _range_text(lo: float, hi: float, unit: str, lo_open: bool) -> str:
    lo_text = "(" if lo_open else "["
    return f"{lo_text}{lo:g}, {hi:g}]{' ' + unit if unit else ''}"


def number(doc: YamlDoc, value: Any, *keys: str | int, lo: float, hi: float, unit: str = "m",
           lo_open: bool = False) -> float:
    """A finite number in [lo, hi] (or (lo, hi] with `lo_open`)."""
    span = _range_text(lo, hi, unit, lo_open)
    if not is_number(value):
        raise doc.error(f"expected a number in {span}, got {shown(value)}", *keys)
    x = float(value)
    if not math.isfinite(x) or x > hi or x < lo or (lo_open and x == lo):
        raise doc.error(f"{shown(value)} is not a finite number in {span}", *keys)
    return x


def integer(doc: YamlDoc, value: Any, *keys: str | int, lo: int, hi: int) -> int:
    """A whole number in [lo, hi] (2.0 is accepted as 2; 2.5, .inf and .nan are not)."""
    if not is_number(value) or not math.isfinite(value) or value != int(value) or not lo <= value <= hi:
        raise doc.error(f"expected a whole number in [{lo}, {hi}], got {shown(value)}", *keys)
    return int(value)


def numbers(doc: YamlDoc, value: Any, sizes: tuple[int, ...], *keys: str | int, lo: float, hi: float,
            unit: str = "m", what: str = "numbers") -> list[float]:
    """A list of `sizes` finite numbers, each in [lo, hi]."""
    count = " or ".join(map(str, sizes))
    if not isinstance(value, list) or len(value) not in sizes:
        raise doc.error(f"expected a list of {count} {what}, got {shown(value)}", *keys)
    for i, v in enumerate(value):
        if not is_number(v) or not math.isfinite(float(v)) or not lo <= float(v) <= hi:
            raise doc.error(f"element {i + 1} is {shown(v)}; expected finite numbers in "
                            f"{_range_text(lo, hi, unit, False)}", *keys)
    return [float(v) for v in value]


def name(doc: YamlDoc, value: Any, what: str, *keys: str | int) -> str:
    """A non-empty string (a frame, joint, link or file name)."""
    if not isinstance(value, str) or not value:
        raise doc.error(f"expected {what} (a name), got {shown(value)}", *keys)
    return value


def names(doc: YamlDoc, value: Any, what: str, *keys: str | int) -> tuple[str, ...]:
    """A list of non-empty strings."""
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise doc.error(f"expected a list of {what} (names), got {shown(value)}", *keys)
    return tuple(value)
