"""Rows that depend on the variables in form only are dropped before IPOPT sees them (a
constant equality would count as a degree of freedom taken), and reported when they fail."""

from __future__ import annotations

import casadi as ca
import numpy as np

from lgp.refinement.named_rows import identities


def test_identities_are_found_and_judged() -> None:
    z = ca.SX.sym("z", 2)
    rows = ca.vertcat(ca.sin(z[0]) ** 2 + ca.cos(z[0]) ** 2 - 1,  # holds everywhere: dropped
                      z[1] * z[0],                                 # a real row: kept
                      ca.sin(z[1]) ** 2 + ca.cos(z[1]) ** 2)       # always 1, must be 0: infeasible
    keep, lost = identities(rows, z, np.zeros(3), np.zeros(3))
    assert keep.tolist() == [False, True, False]
    assert [i for i, _ in lost] == [2]
    assert "row is 1 at every configuration, must be in [0, 0]" in lost[0][1]


def test_a_row_flat_at_one_point_only_is_kept() -> None:
    z = ca.SX.sym("z", 1)
    keep, lost = identities(z[0] ** 2, z, np.zeros(1), np.ones(1))  # gradient 0 at z = 0 alone
    assert keep.tolist() == [True] and lost == []
