"""What the search reports while it works: one Event per step (the symbolic search done, a
skeleton or prefix whose keyframes are solved, a path solved, a verdict, a failed path solved
again with another seed once the tree is exhausted), for a progress line
(lgp.cli) or a log. A `Progress` is any callable taking an Event; it must be quick."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

#: the kinds of Event, in the order a skeleton's go
KINDS = ("symbolic", "keyframes", "path", "verdict", "revisit", "done")


@dataclass(frozen=True)
class Event:
    """`kind` (KINDS); `elapsed_s` since the solve began; `skeleton` its text ('' for the
    symbolic search); `detail`: a verdict's status and reason, or the symbolic search's figures;
    `tried`: skeletons tried so far; `best_cost`: the best certified cost so far (nan: none)."""

    kind: str
    elapsed_s: float
    skeleton: str = ""
    detail: str = ""
    tried: int = 0
    best_cost: float = math.nan

    def line(self) -> str:
        """One log line: time, kind, skeleton, detail."""
        what = f" {self.skeleton}" if self.skeleton else ""
        detail = f": {self.detail}" if self.detail else ""
        return f"[{self.elapsed_s:7.2f} s] {self.kind:<9}{what}{detail}"


Progress = Callable[[Event], None]


def quiet(_: Event) -> None:
    """The Progress that reports nothing."""
