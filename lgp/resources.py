"""The resources a solve runs within: a wall-clock deadline and a memory cap.

Every long loop (the symbolic state graph, program construction, the tree search, IPOPT's
iterations) asks `limits.hit()` now and then; a hit limit ends the work with a truthful status
(`budget` for the deadline, `capped` for memory), never with a wrong "no solution".
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

GB = 1024**3
_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def rss_bytes() -> int:
    """Resident memory of this process now [bytes] (Linux /proc; 0 where unknown)."""
    try:
        with open("/proc/self/statm", "rb") as f:
            return int(f.read().split()[1]) * _PAGE
    except (OSError, ValueError, IndexError):  # pragma: no cover - not Linux
        return 0


@dataclass(frozen=True)
class Limits:
    """`deadline`: time.perf_counter() at which the work must stop (None: none);
    `max_memory_bytes`: resident memory at which it must stop (None: none)."""

    deadline: float | None = None
    max_memory_bytes: int | None = None

    def out_of_time(self) -> bool:
        return self.deadline is not None and time.perf_counter() >= self.deadline

    def out_of_memory(self) -> bool:
        return self.max_memory_bytes is not None and rss_bytes() >= self.max_memory_bytes

    def hit(self) -> str | None:
        """"budget" or "memory" when that limit is reached, else None."""
        if self.out_of_time():
            return "budget"
        if self.out_of_memory():
            return "memory"
        return None


class LimitHit(Exception):
    """Raised inside long constructions when a limit is hit; `kind` is "budget" or "memory"."""

    def __init__(self, kind: str, where: str) -> None:
        self.kind, self.where = kind, where
        super().__init__(f"{kind} limit hit in {where}")


def check(limits: Limits | None, where: str) -> None:
    """Raise LimitHit if a limit is hit (no-op without limits)."""
    kind = None if limits is None else limits.hit()
    if kind is not None:
        raise LimitHit(kind, where)


_ACTIVE: ContextVar[Limits | None] = ContextVar("lgp_limits", default=None)


@contextmanager
def active(limits: Limits) -> Iterator[Limits]:
    """Within this block, `checkpoint` checks `limits` (the solve's, set by lgp.solve/refine)."""
    token = _ACTIVE.set(limits)
    try:
        yield limits
    finally:
        _ACTIVE.reset(token)


def checkpoint(where: str) -> None:
    """Raise LimitHit if the active limits are hit: the loops of program construction call
    this, so that building a large program can be interrupted."""
    check(_ACTIVE.get(), where)


def reserve(where: str, seconds: float) -> None:
    """Raise LimitHit ("budget") if the active deadline leaves less than `seconds`: a step that
    cannot be interrupted (one CasADi construction) and takes about that long is not started
    when it could not end in time."""
    limits = _ACTIVE.get()
    if limits is None or limits.deadline is None:
        return
    if time.perf_counter() + seconds >= limits.deadline:
        raise LimitHit("budget", where)
