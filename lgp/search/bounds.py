"""Keyframe bounds of skeleton prefixes, each refined at most once and cached.

A prefix's keyframe program holds the constraints of its actions only; if it is infeasible,
so is every skeleton that starts with it, and the search prunes that whole subtree. A
feasible prefix's keyframes warm-start the programs of the skeletons below it.

Conflicts: when a pruned prefix fails only because its last action a puts its object, or the
hand that grasps it, into collision with bodies that had not moved (obstacles, objects still
where the scene put them; lgp.refinement.blame.collision_context), any other prefix that ends
with a while those bodies have still not moved fails the same way: it is pruned without a
solve (place(b1, spot) while b5 still stands on the spot, after any moves of other boxes;
pick(t) while the boxes its fingers hit on every side still stand around it).

A context that holds bodies an earlier action of the prefix moved (a neighbour of t picked and
put down again beside it) is kept without them only once it is checked: the prefix without the
actions that moved them, in the scene with them parked out of reach (Problem.parked), fails at
its last action too. Bodies out of the way only make an action easier, so the action fails
wherever they are put while the rest of the context has not moved.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import Action, states_along
from lgp.modes.modes import ground_switch
from lgp.problem import Problem
from lgp.refinement.keyframe_stage import KeyframeBound, keyframe_bound
from lgp.search.options import SolveOptions

Prefix = tuple[Action, ...]


class PrefixBounds:
    """The cache of keyframe bounds by action prefix, and the set of pruned prefixes."""

    def __init__(self, problem: Problem, options: SolveOptions, deadline: float,
                 report: Callable[[str, str], None] | None = None) -> None:
        nlp = replace(options.nlp, max_iter=min(options.nlp.max_iter, options.search_keyframe_iter))
        self.problem, self.options, self.deadline = problem, replace(options, nlp=nlp), deadline
        self.report = report or (lambda kind, skeleton: None)
        self.cache: dict[Prefix, KeyframeBound] = {}
        self.refined: Counter[Prefix] = Counter()
        self.pruned: set[Prefix] = set()
        self.trace: list[tuple[Prefix, bool]] = []  # every keyframe program solved: prefix, feasible
        self.conflicts: dict[Action, list[frozenset[str]]] = {}  # action -> bodies that must not have moved
        self._object: dict[Action, str | None] = {}
        self.apart_checks = 0  # keyframe programs solved by fails_apart (not traced: another scene)
        self._apart: dict[tuple[Prefix, frozenset[str]], bool] = {}  # checked without moved bodies: fails

    def keyframes(self, skeleton: Skeleton) -> KeyframeBound:
        """The bound of skeleton (a prefix or complete), solved on first request only."""
        key = skeleton.actions
        if key not in self.cache:
            bound = self.cache[key] = self._solve(skeleton)
            if not bound.feasible and not bound.stopped:
                self.pruned.add(key)
                self._learn(skeleton, bound)
        return self.cache[key]

    def again_from_prefix(self, skeleton: Skeleton) -> KeyframeBound:
        """The bound of a skeleton whose program failed though the prefix it blames turned out
        feasible, solved once more from that prefix's keyframes (its last pose held for the
        rest): the prefix may have been solved from a start the skeleton's program never saw (a
        grasp's other side, another arm branch: lgp.refinement.grasp_sides, arm_branches).
        Feasible, it replaces the failed bound and the skeleton is no longer pruned."""
        bound = self._solve(skeleton)
        if bound.feasible:
            self.cache[skeleton.actions] = bound
            self.pruned.discard(skeleton.actions)
        return bound

    def again_with_seed(self, skeleton: Skeleton, seed: int) -> KeyframeBound:
        """The bound of a skeleton whose program failed, solved once more with `seed` (other
        noise, other IK draws) from the start pose, not from its prefixes' keyframes (the basin
        it failed in); feasible, it replaces the failure in the cache and the skeleton is no
        longer pruned (lgp.search.anytime's revisits)."""
        bound = self._solve(skeleton, seed)
        if bound.feasible:
            self.cache[skeleton.actions] = bound
            self.pruned.discard(skeleton.actions)
        return bound

    def _solve(self, skeleton: Skeleton, seed: int | None = None) -> KeyframeBound:
        """Solve the keyframe program of skeleton from the longest feasible cached prefix (with
        `seed` instead of the options': from the start pose), reported, counted and traced (not
        cached)."""
        key = skeleton.actions
        self.report("keyframes", str(skeleton))
        self.refined[key] += 1
        options, warm = (self.options, self._warm_start(key)) if seed is None else \
            (replace(self.options, seed=seed), None)
        bound = keyframe_bound(self.problem, skeleton, options, warm, self.deadline)
        self.trace.append((key, bound.feasible))
        return bound

    def _learn(self, skeleton: Skeleton, bound: KeyframeBound) -> None:
        """Keep the conflict of a pruned prefix whose last action fails only to place its object
        (a release) or only to get its hand onto it (a grasp): the context is what it collides
        with and what rests on its support (a release), or the object and every object its hand
        could touch around it (a grasp: lgp.refinement.grasp_sides.around_grasp), every one of
        them unmoved so far (else nothing is kept)."""
        key = skeleton.actions
        if bound.context is None or not key:
            return
        switches, modes = self.problem.modes(skeleton)
        last = switches[-1]
        if last is None or last.kind not in ("release", "grasp"):
            return
        movable = {b.name for b in self.problem.scene.objects}
        if last.kind == "release":
            resting = {b for b, s in modes[-2].resting if s == last.support and b != last.object}
            context = frozenset((bound.context & movable) | resting) - {last.object}
        else:  # a grasp: the object must not have moved either
            context = frozenset(bound.context & movable) | {last.object}
        moved = self.moved(key[:-1])
        if context & moved and self.fails_apart(key, context & moved):
            context -= moved
        if context and not context & moved:
            self.conflicts.setdefault(key[-1], []).append(context)

    def fails_apart(self, key: Prefix, away: frozenset[str]) -> bool:
        """Whether the prefix `key` still fails at its last action without the actions that move
        the objects `away` and with those objects parked out of reach (checked once per pair);
        False where that prefix cannot be formed: an object away is the last action's, or a
        support or argument of a kept action, or the kept actions are no plan from s_0."""
        kept = tuple(a for a in key if self.moved_by(a) not in away)
        if not kept or kept[-1] != key[-1]:
            return False
        if (kept, away) not in self._apart:
            self._apart[kept, away] = self._check_apart(kept, away)
        return self._apart[kept, away]

    def _check_apart(self, kept: Prefix, away: frozenset[str]) -> bool:
        if any(away & set(a.args) for a in kept):
            return False
        try:
            skeleton = Skeleton(kept, states_along(self.problem.task.init, kept))
        except ValueError:
            return False
        self.report("keyframes", f"{skeleton} (without {', '.join(sorted(away))})")
        bound = keyframe_bound(self.problem.parked(away), skeleton, self.options, None, self.deadline)
        self.apart_checks += 1
        return not bound.feasible and not bound.stopped and bound.blame == len(kept) - 1

    def moved_by(self, action: Action) -> str | None:
        """The object an action's mode switch moves (None: it switches nothing)."""
        if action not in self._object:
            p = self.problem
            sw = ground_switch(p.refinement, action, p.params[action.name], p.scene.robots[0].name)
            self._object[action] = sw.object if sw is not None else None
        return self._object[action]

    def moved(self, actions: Prefix) -> set[str]:
        return {o for o in map(self.moved_by, actions) if o is not None}

    def conflicted(self, actions: Prefix) -> Prefix | None:
        """The shortest prefix of `actions` that ends in a known conflict, if any."""
        moved: set[str] = set()
        for i, a in enumerate(actions):
            if any(not (ctx & moved) for ctx in self.conflicts.get(a, ())):
                return actions[:i + 1]
            moved |= {self.moved_by(a)} - {None}  # type: ignore[arg-type]
        return None

    def pruned_prefix(self, actions: Prefix) -> Prefix | None:
        """The pruned prefix `actions` starts with, if any."""
        return next((actions[:i] for i in range(1, len(actions) + 1) if actions[:i] in self.pruned), None)

    def _warm_start(self, actions: Prefix) -> np.ndarray | None:
        """Keyframes of the longest feasible cached prefix, its last pose held for the rest."""
        for i in range(len(actions) - 1, 0, -1):
            bound = self.cache.get(actions[:i])
            if bound is not None and bound.feasible:
                rest = np.repeat(bound.q[-1:], len(actions) - i, axis=0)
                return np.concatenate([bound.q, rest])
        return None
