"""Settings of the search (and, inherited, of the refinement of each skeleton)."""

from __future__ import annotations

from dataclasses import dataclass

from lgp.option_checks import choice, number
from lgp.refinement.options import AUTO_FLAT_VARIABLES, RefineOptions, path_hessian

#: when the search solves prefix keyframe programs (SolveOptions.prefix_bounds)
PREFIX_BOUNDS = ("on-failure", "every-node")

__all__ = ["AUTO_FLAT_VARIABLES", "RefineOptions", "SolveOptions", "path_hessian"]


@dataclass(frozen=True)
class SolveOptions(RefineOptions):
    """`budget_s` [s] of wall time for the whole solve; `top_k` certified skeletons to find
    before stopping (ranked by path cost + `action_cost_weight` × action costs); `max_length`
    longest skeleton tried (None: the shortest plan's length + `extra_length`); `max_open` cap
    on open search nodes (memory);
    and the refinement's settings (RefineOptions: `seed` of the warm-start noise, ...)."""

    budget_s: float = 60.0
    top_k: int = 1
    max_length: int | None = None
    extra_length: int = 4
    max_open: int = 100_000
    search_keyframe_iter: int = 150  # IPOPT iterations before the search calls a keyframe program infeasible
    # when the search solves prefix keyframe programs: "on-failure" (of a complete skeleton's, at
    # the action it blames) or "every-node" (of every node before it is expanded, as in rai's MBTS)
    prefix_bounds: str = "on-failure"
    # prefixes may return to the state two actions back this often (lgp.search.tree): re-placing
    # an object inside its own region, which changes no fluent but can free space
    round_trips: int = 1
    # states the symbolic search explores at most (its memory); past it the answer is "capped"
    # unless a goal state was reached first
    max_states: int = 200_000
    # certified skeletons are ranked by path cost + action_cost_weight × Σ action costs
    # (:action-costs): 0 ranks by path cost alone; with unit costs a weight makes each action dearer,
    # so a user can prefer fewer actions
    action_cost_weight: float = 1.0
    # rounds of solving again, each with another seed, the skeletons whose keyframes were feasible
    # but whose paths failed, once the tree is exhausted with nothing certified (0: none)
    revisits: int = 3

    def __post_init__(self) -> None:
        super().__post_init__()
        number("budget_s", self.budget_s, 0.0, infinite=True)
        number("top_k", self.top_k, 1, 10**6, integer=True)
        number("max_length", self.max_length, 0, 10**4, integer=True, none=True)
        number("extra_length", self.extra_length, 0, 10**4, integer=True)
        number("max_open", self.max_open, 1, 10**9, integer=True)
        number("search_keyframe_iter", self.search_keyframe_iter, 1, 10**6, integer=True)
        choice("prefix_bounds", self.prefix_bounds, PREFIX_BOUNDS)
        number("round_trips", self.round_trips, 0, 100, integer=True)
        number("max_states", self.max_states, 1, 10**9, integer=True)
        number("action_cost_weight", self.action_cost_weight, 0.0)
        number("revisits", self.revisits, 0, 1000, integer=True)
