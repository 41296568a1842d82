"""Settings of the refinement of one skeleton (keyframe program, path program, repairs)."""

from __future__ import annotations

from dataclasses import dataclass, field

from lgp.errors import OptionError
from lgp.option_checks import choice, number
from lgp.refinement.nlp import HESSIANS, NlpOptions

#: measured (lgp bench, 3 seeds): flat-distances is faster on paths of ≤ 549 variables (pick-place,
#: wall, tower-3, ceiling), linear-distances twice as fast on tower-5's 1359
AUTO_FLAT_VARIABLES = 1000


def path_hessian(mode: str, variables: int) -> str:
    """The Hessian mode of a path program of `variables` decision variables."""
    if mode != "auto":
        return mode
    return "flat-distances" if variables <= AUTO_FLAT_VARIABLES else "linear-distances"


@dataclass(frozen=True)
class RefineOptions:
    """`seed` of the warm-start noise; IPOPT's settings; how keyframe and path programs are built
    and retried."""

    seed: int = 0
    nlp: NlpOptions = field(default_factory=NlpOptions)
    keyframe_hessian: str = "linear-distances"
    # distance rows of a path program: those within this of their margin at the warm start [m]
    # (keyframe programs: lgp.refinement.program.ACTIVE_WINDOW); measured, 3 seeds: 0.03 m
    # instead of 0.1 m cuts tower-3's path from 870-950 to 430-750 ms, the wall's 850-1180 to 490-590
    path_window: float = 0.03
    #: IPOPT runs from different noise before a keyframe program counts as infeasible
    keyframe_attempts: int = 2
    # auto: flat-distances (cheapest per iteration) up to AUTO_FLAT_VARIABLES decision variables,
    # linear-distances above (fewer iterations pay on long paths); the exact one costs seconds to build
    path_hessian: str = "auto"
    # the path program's warm start: "auto" = straight lines in joint space between keyframes,
    # a segment whose straight line collides replaced by OMPL's path around the obstacles
    # (lgp.refinement.homotopy); "off" = straight lines only
    homotopy: str = "auto"
    # keyframe solutions from random restarts tried when the path of the first fails
    restarts: int = 1
    # resident memory [GB] at which program construction and IPOPT stop (status "capped"); None: no cap
    max_memory_gb: float | None = 4.0

    def __post_init__(self) -> None:
        number("seed", self.seed, 0, 2**32 - 1, integer=True)
        if not isinstance(self.nlp, NlpOptions):
            raise OptionError(f"nlp = {self.nlp!r}: expected an NlpOptions")
        choice("keyframe_hessian", self.keyframe_hessian, HESSIANS)
        choice("path_hessian", self.path_hessian, ("auto",) + HESSIANS)
        choice("homotopy", self.homotopy, ("auto", "off"))
        number("path_window", self.path_window, 0.0, 1.0)
        number("keyframe_attempts", self.keyframe_attempts, 1, 100, integer=True)
        number("restarts", self.restarts, 0, 100, integer=True)
        number("max_memory_gb", self.max_memory_gb, 0.0, none=True)
