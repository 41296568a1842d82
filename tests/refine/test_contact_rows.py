"""Pairs that come into contact keep a lower bound of −half the certificate's penetration
tolerance, not 0: at 0 a row of a box sliding on a face is active with no gradient along the
face, and IPOPT's barrier stalls (the blocked lab's path ran into its 300-iteration limit with
the dual infeasibility stuck near 0.1, every seed)."""

from __future__ import annotations

from pathlib import Path

import pytest

import lgp
from lgp.modes.tolerances import Tolerances
from lgp.refinement.pairs import CONTACT

BLOCKED = Path(__file__).resolve().parents[1] / "search" / "data" / "lab_blocked"
PLAN = ["pick(r,plug,shelf)", "place(r,plug,floor)", "pick(r,box,table)", "place(r,box,shelf)"]


def test_contact_bound_is_half_the_certificates_penetration_tolerance() -> None:
    assert CONTACT == pytest.approx(-Tolerances().contact / 2)
    assert -Tolerances().contact < CONTACT < 0


@pytest.mark.parametrize("seed", [0, 1])
def test_the_blocked_labs_path_converges_where_objects_slide_on_their_supports(seed: int) -> None:
    result = lgp.solve(BLOCKED, lgp.SolveOptions(seed=seed), skeleton=PLAN)
    assert result.status == "solved"
    path = result.best.stages["path"]  # type: ignore[union-attr]
    assert path.status == "Solve_Succeeded" and path.iterations < 100, (path.status, path.iterations)
    collisions = next(c for c in result.best.certificate.checks if c.name == "collisions")  # type: ignore
    assert collisions.ok  # the certificate's own −0.5 mm limit holds
