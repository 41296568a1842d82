"""Plan skeletons: loop-free action sequences that reach the goal, enumerated shortest first.

A skeleton of length T is a_1..a_T with states s_t = γ(s_{t-1}, a_t) such that
  * s_0, ..., s_T are pairwise distinct (loop-free),
  * G holds in s_T and in no s_t with t < T (it stops at the first goal state).
With exact goal distances d(s) (fewest actions from s to a goal state; ∞ if none) a prefix of
length i ending in s can be completed to length L only if d(s) ≤ L − i, which prunes every
dead end of the length-L depth-first search.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from itertools import count
from types import MappingProxyType
from typing import Generic, TypeVar

from lgp.errors import LgpError
from lgp.logic.strips import Action, State, Task, successor

DEFAULT_MAX_STATES = 200_000


@dataclass(frozen=True)
class Skeleton:
    """a_1..a_T with the states s_0..s_T it visits (len(states) == len(actions) + 1)."""

    actions: tuple[Action, ...]
    states: tuple[State, ...]

    def __post_init__(self) -> None:
        if len(self.states) != len(self.actions) + 1:
            raise ValueError(f"a skeleton of {len(self.actions)} actions needs {len(self.actions) + 1} states")

    def __len__(self) -> int:
        return len(self.actions)

    def __str__(self) -> str:
        return " ; ".join(str(a) for a in self.actions) if self.actions else "(empty)"

    @property
    def signatures(self) -> tuple[tuple[str, ...], ...]:
        """The (name, *args) of each action: the skeleton's identity and sort key."""
        return tuple(a.signature for a in self.actions)


@dataclass(frozen=True, eq=False)
class StateGraph:
    """The states reachable from s_0 (explored breadth-first) with exact goal distances d(s).

    truncated is True when exploration stopped at max_states; then the graph is partial and
    the distances are not exact, so goal_distance refuses to answer.
    """

    states: tuple[State, ...]
    index: Mapping[State, int]
    edges: tuple[tuple[tuple[Action, int], ...], ...]
    """edges[i]: (a, j) with γ(states[i], a) = states[j], in signature order."""
    distances: tuple[int | None, ...]
    truncated: bool

    @classmethod
    def build(cls, task: Task, max_states: int = DEFAULT_MAX_STATES) -> StateGraph:
        """Forward BFS from s_0 (at most max_states states), then backward BFS from the goal states."""
        states, index, edges, truncated = _explore(task, max_states)
        goals = [i for i, s in enumerate(states) if task.goal.satisfied(s)]
        distances = _distances_to(goals, edges)
        return cls(tuple(states), MappingProxyType(index), tuple(edges), distances, truncated)

    def __len__(self) -> int:
        return len(self.states)

    def goal_distance(self, s: State) -> int | None:
        """d(s): fewest actions from s to a goal state; None if unreachable (or s not reachable from s_0)."""
        if self.truncated:
            raise LgpError(f"state graph truncated at {len(self.states)} states: goal distances are not exact")
        i = self.index.get(s)
        return None if i is None else self.distances[i]

    @property
    def shortest_plan_length(self) -> int | None:
        """d(s_0): the length of a shortest plan, None if the goal is unreachable."""
        return self.goal_distance(self.states[0])


def _explore(task: Task, max_states: int) -> tuple[list[State], dict[State, int], list, bool]:
    states, index, edges, truncated = [task.init], {task.init: 0}, [], False
    for i in count():
        if i == len(states):
            return states, index, edges, truncated
        out = []
        for a in task.applicable_actions(states[i]):
            t = successor(states[i], a)
            j = index.get(t)
            if j is None and len(states) >= max_states:
                truncated = True
                continue
            if j is None:
                j = index[t] = len(states)
                states.append(t)
            out.append((a, j))
        edges.append(tuple(out))
    raise AssertionError("unreachable")  # pragma: no cover


def _distances_to(goals: Iterable[int], edges: list) -> tuple[int | None, ...]:
    """Backward BFS: d(s) = 0 for goal states, else 1 + min over successors."""
    predecessors: list[list[int]] = [[] for _ in edges]
    for i, out in enumerate(edges):
        for _, j in out:
            predecessors[j].append(i)
    distances: list[int | None] = [None] * len(edges)
    queue = deque(goals)
    for g in queue:
        distances[g] = 0
    while queue:
        j = queue.popleft()
        for i in predecessors[j]:
            if distances[i] is None:
                distances[i] = distances[j] + 1  # type: ignore[operator]
                queue.append(i)
    return tuple(distances)


def shortest_plan_length(task: Task, max_states: int | None = None) -> int | None:
    """Length of a shortest plan by breadth-first search (None if the goal is unreachable).

    Exact: it stops at the first goal layer. With max_states set it raises LgpError when
    more states would be needed to decide.
    """
    layer, seen = [task.init], {task.init}
    for depth in count():
        if any(task.goal.satisfied(s) for s in layer):
            return depth
        layer = _next_layer(task, layer, seen)
        if not layer:
            return None
        if max_states is not None and len(seen) > max_states:
            raise LgpError(f"goal reachability undecided after {max_states} states")
    raise AssertionError("unreachable")  # pragma: no cover


def _next_layer(task: Task, layer: list[State], seen: set[State]) -> list[State]:
    """The states first reached one step after `layer`; adds them to `seen`."""
    fresh = []
    for s in layer:
        for a in task.applicable_actions(s):
            t = successor(s, a)
            if t not in seen:
                seen.add(t)
                fresh.append(t)
    return fresh


def goal_reachable(task: Task, max_states: int | None = None) -> bool:
    """Is some state satisfying G reachable from s_0? (exact; see shortest_plan_length)."""
    return shortest_plan_length(task, max_states) is not None


Node = TypeVar("Node", bound=Hashable)


@dataclass(frozen=True)
class SearchSpace(Generic[Node]):
    """What the length-L search needs: successors, a lower bound h on d, and the state of a node."""

    root: Node
    expand: Callable[[Node], Iterable[tuple[Action, Node]]]
    bound: Callable[[Node], int | None]
    """h(n) ≤ d(n), 0 exactly on goal states, None on dead ends."""
    state: Callable[[Node], State]
    longest: int | None
    """No skeleton is longer than this (None: unknown)."""


def _graph_space(graph: StateGraph) -> SearchSpace[int]:
    """Search over state ids with the exact distances; a skeleton visits distinct non-goal states."""
    dist = graph.distances
    longest = sum(1 for d in dist if d is not None and d > 0)
    return SearchSpace(0, graph.edges.__getitem__, dist.__getitem__, graph.states.__getitem__, longest)


def _task_space(task: Task) -> SearchSpace[State]:
    """Search over states generated on the fly with the trivial bound h = 0 on goals, 1 elsewhere."""
    def expand(s: State) -> Iterator[tuple[Action, State]]:
        return ((a, successor(s, a)) for a in task.applicable_actions(s))

    def bound(s: State) -> int:
        return 0 if task.goal.satisfied(s) else 1

    return SearchSpace(task.init, expand, bound, lambda s: s, None)


def search_space(task: Task, max_states: int = DEFAULT_MAX_STATES) -> SearchSpace:
    """The graph space if the reachable states fit in max_states, else the on-the-fly space."""
    graph = StateGraph.build(task, max_states)
    return _task_space(task) if graph.truncated else _graph_space(graph)


def _of_length(space: SearchSpace[Node], length: int) -> Iterator[Skeleton]:
    """Depth-first, in lexicographic signature order, all skeletons of exactly `length` actions.

    Returns (as the generator's value) whether a longer skeleton may exist: True iff some
    prefix was cut only because h(n) exceeded the remaining budget.
    """
    cut = False
    nodes, actions = [space.root], []
    on_path = {space.root}
    stack = [iter(space.expand(space.root))]
    while stack:
        step = next(stack[-1], None)
        if step is None:
            stack.pop()
            on_path.discard(nodes.pop())
            if actions:
                actions.pop()
            continue
        a, child = step
        h = space.bound(child)
        if h is None or child in on_path:
            continue
        depth = len(actions) + 1
        if h == 0:
            if depth == length:
                yield Skeleton(tuple(actions) + (a,), tuple(map(space.state, nodes + [child])))
            continue
        if h > length - depth:
            cut = True
            continue
        nodes.append(child)
        actions.append(a)
        on_path.add(child)
        stack.append(iter(space.expand(child)))
    return cut


def skeletons(
    task: Task, max_length: int | None = None, *, max_states: int = DEFAULT_MAX_STATES
) -> Iterator[Skeleton]:
    """All skeletons of length ≤ max_length, shortest first, lexicographic by signatures within a length.

    Uses a StateGraph's exact goal distances; if it would exceed max_states states, falls back to
    iterative deepening without distances (same output, more search).
    """
    space = search_space(task, max_states)
    first = space.bound(space.root)
    if first is None:
        return
    if first == 0:
        yield Skeleton((), (task.init,))
        return
    for length in count(first):
        if max_length is not None and length > max_length:
            return
        if space.longest is not None and length > space.longest:
            return
        longer = yield from _of_length(space, length)
        if not longer:
            return
