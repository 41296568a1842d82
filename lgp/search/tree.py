"""The symbolic search tree: nodes are loop-free action prefixes from s_0, expanded
best-first by f = g + h (g = actions so far, h = exact goal distance from the state graph),
ties broken deeper first, then in the order the actions were generated: deterministic.

One loop is allowed, `round_trips` times per prefix: two actions that lead back to the state
before them (pick(b, s) ; place(b, s)). It changes no fluent but may move b geometrically
inside its region, freeing space (a block moved aside within the goal region); the prefix
is loop-free again from there on (states before the trip may recur: the geometry differs).
Each trip costs two actions and the length limit holds, so the tree stays finite, and such
prefixes come after the plain ones of equal promise.

Among nodes of equal f, those whose prefix puts fewer objects where the goal wants another
come first (`occupies`: an action adding p(b, s) where the goal has p(c, s), c ≠ b, and not
p(b, s): a box parked on the goal region of another, a block stacked where another belongs).
It is an order, not a pruning: such prefixes are still searched, after the others.

A node whose state satisfies the goal is a leaf (a complete skeleton). The open list is
capped: past `max_open` nodes the worst are dropped and the drop is counted, so memory
stays bounded on domains whose trees explode.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable, Iterator
from dataclasses import dataclass, field
from itertools import count

from lgp.logic.skeletons import SearchSpace, Skeleton
from lgp.logic.strips import Action, Atom


@dataclass(frozen=True)
class Node:
    """A prefix a_1..a_g through space nodes n_0..n_g, with h = bound(n_g)."""

    actions: tuple[Action, ...]
    path: tuple[Hashable, ...]
    h: int
    trips: int = 0  # round trips (two actions back to the state before them) in the prefix
    since: int = 0  # the path is loop-free from this index on (the state the last trip returned to)
    taken: int = 0  # actions of the prefix that occupy a place the goal wants for another object

    @property
    def f(self) -> int:
        return len(self.actions) + self.h

    @property
    def is_leaf(self) -> bool:
        return self.h == 0


@dataclass
class Frontier:
    """Open nodes of the tree; `dropped` counts nodes cut by the cap (reported, never silent)."""

    space: SearchSpace
    max_length: int
    max_open: int
    round_trips: int = 0
    goal: frozenset[Atom] = frozenset()  # the goal's atoms (every alternative's), for `occupies`
    dropped: int = 0
    peak: int = 0
    _heap: list = field(default_factory=list)
    _order: Iterator[int] = field(default_factory=count)

    def __post_init__(self) -> None:
        h = self.space.bound(self.space.root)
        if h is not None and h <= self.max_length:
            self.push(Node((), (self.space.root,), h))

    def __len__(self) -> int:
        return len(self._heap)

    def push(self, node: Node) -> None:
        heapq.heappush(self._heap, (node.f, node.taken, -len(node.actions), next(self._order), node))
        self.peak = max(self.peak, len(self._heap))
        if len(self._heap) > self.max_open:
            self._shrink()

    def pop(self) -> Node | None:
        return heapq.heappop(self._heap)[-1] if self._heap else None

    def expand(self, node: Node) -> None:
        """Push the children of node that can still reach the goal within max_length."""
        for a, child in self.space.expand(node.path[-1]):
            h = self.space.bound(child)
            if h is None or len(node.actions) + 1 + h > self.max_length:
                continue
            trip = child in node.path[node.since:]
            back = len(node.path) >= 2 and child == node.path[-2] and node.trips < self.round_trips
            if trip and not back:
                continue
            since = len(node.path) if trip else node.since
            taken = node.taken + occupies(a, self.goal)
            self.push(Node(node.actions + (a,), node.path + (child,), h, node.trips + trip, since, taken))

    def skeleton(self, node: Node) -> Skeleton:
        return Skeleton(node.actions, tuple(map(self.space.state, node.path)))

    def _shrink(self) -> None:
        keep = max(1, int(0.9 * self.max_open))
        self.dropped += len(self._heap) - keep
        self._heap = heapq.nsmallest(keep, self._heap)
        heapq.heapify(self._heap)


def occupies(action: Action, goal: frozenset[Atom]) -> bool:
    """Whether `action` adds a binary atom p(b, s) that the goal does not want while it wants
    p(c, s) for some other c: b takes a place the goal keeps for another object."""
    for atom in action.add:
        if len(atom.args) != 2 or atom in goal:
            continue
        if any(g.predicate == atom.predicate and len(g.args) == 2 and g.args[1] == atom.args[1]
               and g.args[0] != atom.args[0] for g in goal):
            return True
    return False
