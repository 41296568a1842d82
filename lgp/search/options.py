"""Settings of refinement and search."""

from __future__ import annotations

from dataclasses import dataclass, field

from lgp.refinement.nlp import NlpOptions


@dataclass(frozen=True)
class SolveOptions:
    """`budget_s` [s] of wall time for the whole solve; `top_k` certified skeletons to find
    before stopping (ranked by path cost); `max_length` longest skeleton tried (None: the
    shortest plan's length + `extra_length`); `max_open` cap on open search nodes (memory);
    `seed` of the warm-start noise."""

    budget_s: float = 60.0
    top_k: int = 1
    max_length: int | None = None
    extra_length: int = 4
    max_open: int = 100_000
    seed: int = 0
    nlp: NlpOptions = field(default_factory=NlpOptions)
    keyframe_hessian: str = "linear-distances"
    path_hessian: str = "flat-distances"  # cheapest per iteration; building the exact one costs seconds
