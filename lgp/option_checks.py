"""Checks of option values where the options are built (lgp.SolveOptions, lgp.RefineOptions,
the CLI): a wrong value is an OptionError naming the option, its value and what it may be."""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

from lgp.errors import OptionError


def choice(name: str, value: Any, allowed: Iterable[str]) -> None:
    allowed = tuple(allowed)
    if value not in allowed:
        raise OptionError(f"{name} = {value!r}: expected one of {', '.join(map(repr, allowed))}")


def number(name: str, value: Any, low: float, high: float = math.inf, *, integer: bool = False,
           none: bool = False, infinite: bool = False) -> None:
    """value within [low, high], finite (or +inf if `infinite`: no limit), an int if `integer`,
    or None if `none`."""
    if value is None and none:
        return
    kind = "an integer" if integer else "a number"
    ok_type = isinstance(value, int) if integer else isinstance(value, (int, float))
    if isinstance(value, bool) or not ok_type:
        raise OptionError(f"{name} = {value!r}: expected {kind}" + (" or None" if none else ""))
    if infinite and value == math.inf:
        return
    if not math.isfinite(value) or not low <= value <= high:
        fmt = (lambda v: str(int(v))) if integer else (lambda v: f"{v:g}")
        span = f"≥ {fmt(low)}" if high == math.inf else f"in [{fmt(low)}, {fmt(high)}]"
        raise OptionError(f"{name} = {value!r}: expected {kind} {span}")
