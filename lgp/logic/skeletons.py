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
from collections.abc import Callable, Generator, Hashable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from itertools import count
from types import MappingProxyType
from typing import Generic, TypeVar

from lgp.errors import LgpError
from lgp.logic.strips import Action, Condition, Goal, State, Task, states_along, successor, validate_plan
from lgp.resources import Limits

DEFAULT_MAX_STATES = 200_000


@dataclass(frozen=True)
class Skeleton:
    """a_1..a_T with the states s_0..s_T it visits (len(states) == len(actions) + 1)."""

    actions: tuple[Action, ...]
    states: tuple[State, ...]

    def __post_init__(self) -> None:
        if len(self.states) != len(self.actions) + 1:
            n = len(self.actions)
            raise ValueError(f"a skeleton of {n} actions needs {n + 1} states")

    def __len__(self) -> int:
        return len(self.actions)

    def __str__(self) -> str:
        return " ; ".join(str(a) for a in self.actions) if self.actions else "(empty)"

    @property
    def signatures(self) -> tuple[tuple[str, ...], ...]:
        """The (name, *args) of each action: the skeleton's identity and sort key."""
        return tuple(a.signature for a in self.actions)

    @property
    def action_cost(self) -> float:
        """Σ of its actions' costs (:action-costs; 0 without)."""
        return float(sum(a.cost for a in self.actions))

    def goal_met(self, goal: Goal) -> Condition | None:
        """The disjunct of `goal` the skeleton claims to meet: the first that holds in s_T (for a
        goal without alternatives, the goal itself); None if the goal does not hold in s_T."""
        return goal.met(self.states[-1])

    @classmethod
    def of(cls, task: Task, actions: Sequence[str | Sequence[str]]) -> Skeleton:
        """The skeleton of ground actions given as texts ('pick(r,box,table)' or 'pick r box
        table') or (name, *args) lists, replayed from s_0; LgpError naming the action that is
        not one of the task's, not applicable, or a goal not reached."""
        ground = [task_action(task, a) for a in actions]
        check = validate_plan(task, ground)
        if not check.valid:
            raise LgpError(f"not a skeleton of {task.name}: {check.reason}")
        return cls(tuple(ground), states_along(task.init, ground))


def task_action(task: Task, action: str | Sequence[str]) -> Action:
    """One ground action of `task` from its text or its (name, *args); LgpError if it is none."""
    key = action.split() if isinstance(action, str) and "(" not in action else action
    try:
        return task.action(key)
    except (KeyError, ValueError) as e:
        raise LgpError(str(e.args[0]) if e.args else f"no action {action!r}") from None


@dataclass(frozen=True, eq=False)
class StateGraph:
    """The states reachable from s_0 (explored breadth-first) with goal distances d(s).

    `stop` says why exploration ended: None (every reachable state explored: the distances
    are exact), "depth" (states deeper than `depth_limit` were not explored: the distances are
    those within that depth, which is all a skeleton of at most `depth_limit` actions can
    visit, since its i-th state lies at depth ≤ i), or a cap: "states" (`max_states`),
    "budget" or "memory" (lgp.resources); then the graph is partial (`truncated`) and only
    `goal_depth` is known. Goal states are not expanded (a skeleton stops at its first goal).
    """

    states: tuple[State, ...]
    index: Mapping[State, int]
    edges: tuple[tuple[tuple[Action, int], ...], ...]
    """edges[i]: (a, j) with γ(states[i], a) = states[j], in signature order."""
    distances: tuple[int | None, ...]
    stop: str | None = None
    goal_depth: int | None = None
    """d(s_0), exact, when a goal state was reached before exploration stopped."""
    depth_limit: int | None = None

    @property
    def truncated(self) -> bool:
        return self.stop in CAPS

    @classmethod
    def build(cls, task: Task, max_states: int = DEFAULT_MAX_STATES, *, limits: Limits | None = None,
              max_length: int | None = None, extra_length: int | None = None) -> StateGraph:
        """Forward BFS from s_0, then backward BFS from the goal states. Exploration stops at
        `max_states` states or when `limits` are hit; with `max_length`, below that depth;
        with `extra_length`, that many layers below the first goal state."""
        ex = _Exploration(task, max_states, limits, max_length, extra_length)
        ex.run()
        goals = [i for i, goal in enumerate(ex.is_goal) if goal]
        distances = (None,) * len(ex.states) if ex.stop in CAPS else _distances_to(goals, ex.edges)
        return cls(tuple(ex.states), MappingProxyType(ex.index), tuple(ex.edges), distances,
                   ex.stop, ex.goal_depth, ex.limit_depth)

    def __len__(self) -> int:
        return len(self.states)

    def goal_distance(self, s: State) -> int | None:
        """d(s): fewest actions from s to a goal state; None if unreachable (or s not reachable from s_0)."""
        if self.truncated:
            raise LgpError(f"state graph truncated at {len(self.states)} states: "
                           "goal distances are not exact")
        i = self.index.get(s)
        return None if i is None else self.distances[i]

    @property
    def shortest_plan_length(self) -> int | None:
        """d(s_0): the length of a shortest plan, None if the goal is unreachable."""
        if self.goal_depth is None and self.stop is not None:
            raise LgpError(f"goal reachability undecided: exploration stopped ({self.stop}) "
                           f"after {len(self.states)} states")
        return self.goal_depth


#: the reasons an exploration stops that leave the graph partial
CAPS = ("states", "budget", "memory")
CHECK_EVERY = 512  # states explored between two checks of the limits


class _Exploration:
    """The breadth-first exploration behind StateGraph.build."""

    def __init__(self, task: Task, max_states: int, limits: Limits | None, max_length: int | None,
                 extra_length: int | None) -> None:
        self.task, self.max_states, self.limits, self.extra = task, max_states, limits, extra_length
        self.states, self.index, self.depth = [task.init], {task.init: 0}, [0]
        self.edges: list[tuple[tuple[Action, int], ...]] = []
        self.is_goal: list[bool] = []
        self.stop: str | None = None
        self.goal_depth: int | None = None
        self.limit_depth = max_length

    def run(self) -> None:
        while len(self.edges) < len(self.states):
            i = len(self.edges)
            if i % CHECK_EVERY == 0 and self.limits is not None and (kind := self.limits.hit()):
                self.stop = kind  # out of time or memory: no further work (the answer is that limit)
                return
            self.edges.append(self._expand(i))
            if self.stop == "states":
                return self._scan_goals()

    def _expand(self, i: int) -> tuple[tuple[Action, int], ...]:
        s, d = self.states[i], self.depth[i]
        goal = self.task.goal.satisfied(s)
        self.is_goal.append(goal)
        if goal:
            if self.goal_depth is None:
                self.goal_depth = d
                if self.limit_depth is None and self.extra is not None:
                    self.limit_depth = d + self.extra
            return ()
        if self.limit_depth is not None and d >= self.limit_depth:
            self.stop = self.stop or "depth"
            return ()
        out = []
        for a in self.task.applicable_actions(s):
            t = successor(s, a)
            j = self.index.get(t)
            if j is None:
                if len(self.states) >= self.max_states:
                    self.stop = "states"
                    continue
                j = self.index[t] = len(self.states)
                self.states.append(t)
                self.depth.append(d + 1)
            out.append((a, j))
        return tuple(out)

    def _scan_goals(self) -> None:
        """After a cap: the first goal among the states reached but not expanded (still exact:
        breadth-first order), so the shortest plan length is known if a goal was reached."""
        if self.goal_depth is None:
            for i in range(len(self.edges), len(self.states)):
                if self.task.goal.satisfied(self.states[i]):
                    self.goal_depth = self.depth[i]
                    break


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
    return space_of(task, StateGraph.build(task, max_states))


def space_of(task: Task, graph: StateGraph) -> SearchSpace:
    """The graph space of a graph that is whole or cut below a depth, else the on-the-fly space."""
    return _task_space(task) if graph.truncated else _graph_space(graph)


def _of_length(space: SearchSpace[Node], length: int) -> Generator[Skeleton, None, bool]:
    """Depth-first, in lexicographic signature order, all skeletons of exactly `length` actions.

    Returns (as the generator's value) whether a longer skeleton may exist: True iff some
    prefix was cut only because h(n) exceeded the remaining budget.
    """
    cut = False
    nodes = [space.root]
    actions: list[Action] = []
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
