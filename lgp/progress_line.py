"""What `lgp solve` shows while it works: on a terminal one live status line (skeletons tried,
the current stage, the best cost so far, elapsed time against the budget), rewritten in place
and erased at the end; with -v one line per search event; piped, nothing."""

from __future__ import annotations

import math
import shutil
from typing import TextIO

from lgp.search.events import Event, Progress, quiet


class StatusLine:
    """A Progress that rewrites one line of `stream` (a terminal) in place."""

    def __init__(self, stream: TextIO, budget_s: float) -> None:
        self.stream, self.budget_s, self.shown = stream, budget_s, 0

    def __call__(self, e: Event) -> None:
        if e.kind == "done":
            self.close()
            return
        best = "-" if math.isnan(e.best_cost) else f"{e.best_cost:.4g}"
        stage = e.kind if not e.skeleton else f"{e.kind} of {e.skeleton}"
        text = f"lgp: {e.elapsed_s:5.1f}/{self.budget_s:g} s, {e.tried} skeletons tried, best cost {best}, " \
            f"{stage}"
        width = max(20, shutil.get_terminal_size((100, 20)).columns - 1)
        text = text[:width]
        self.stream.write("\r" + text + " " * max(0, self.shown - len(text)))
        self.stream.flush()
        self.shown = len(text)

    def close(self) -> None:
        if self.shown:
            self.stream.write("\r" + " " * self.shown + "\r")
            self.stream.flush()
            self.shown = 0


class EventLog:
    """A Progress that writes one line per event to `stream` (-v)."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream

    def __call__(self, e: Event) -> None:
        print(e.line(), file=self.stream, flush=True)


def progress_for(stream: TextIO, verbose: bool, budget_s: float) -> Progress:
    """-v: the event log; a terminal: the status line; else quiet."""
    if verbose:
        return EventLog(stream)
    if stream.isatty():
        return StatusLine(stream, budget_s)
    return quiet
