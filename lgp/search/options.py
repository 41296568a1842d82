"""Settings of the search (and, inherited, of the refinement of each skeleton)."""

from __future__ import annotations

from dataclasses import dataclass

from lgp.refinement.options import AUTO_FLAT_VARIABLES, RefineOptions, path_hessian

__all__ = ["AUTO_FLAT_VARIABLES", "RefineOptions", "SolveOptions", "path_hessian"]


@dataclass(frozen=True)
class SolveOptions(RefineOptions):
    """`budget_s` [s] of wall time for the whole solve; `top_k` certified skeletons to find
    before stopping (ranked by path cost); `max_length` longest skeleton tried (None: the
    shortest plan's length + `extra_length`); `max_open` cap on open search nodes (memory);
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
