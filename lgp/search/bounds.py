"""Keyframe bounds of skeleton prefixes, each refined at most once and cached.

A prefix's keyframe program holds the constraints of its actions only; if it is infeasible,
so is every skeleton that starts with it, and the search prunes that whole subtree. A
feasible prefix's keyframes warm-start the programs of the skeletons below it.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import numpy as np

from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import Action
from lgp.problem import Problem
from lgp.refinement.driver import KeyframeBound, keyframe_bound
from lgp.search.options import SolveOptions

Prefix = tuple[Action, ...]


class PrefixBounds:
    """The cache of keyframe bounds by action prefix, and the set of pruned prefixes."""

    def __init__(self, problem: Problem, options: SolveOptions, deadline: float) -> None:
        nlp = replace(options.nlp, max_iter=min(options.nlp.max_iter, options.search_keyframe_iter))
        self.problem, self.options, self.deadline = problem, replace(options, nlp=nlp), deadline
        self.cache: dict[Prefix, KeyframeBound] = {}
        self.refined: Counter[Prefix] = Counter()
        self.pruned: set[Prefix] = set()
        self.trace: list[tuple[Prefix, bool]] = []  # every keyframe program solved: prefix, feasible

    def keyframes(self, skeleton: Skeleton) -> KeyframeBound:
        """The bound of skeleton (a prefix or complete), solved on first request only."""
        key = skeleton.actions
        if key not in self.cache:
            self.refined[key] += 1
            bound = keyframe_bound(self.problem, skeleton, self.options, self._warm_start(key), self.deadline)
            self.cache[key] = bound
            self.trace.append((key, bound.feasible))
            if not bound.feasible and not bound.out_of_time:
                self.pruned.add(key)
        return self.cache[key]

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
