"""IPOPT's per-iteration record is kept on the NlpResult (`history`), so convergence can be
plotted (notebooks/panda_tower.ipynb): one entry per iteration plus the warm start, the last
cost the program's cost at the solution, the last primal infeasibility its violation."""

from __future__ import annotations

import numpy as np

from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import states_along
from lgp.refinement.layout import Layout
from lgp.refinement.nlp import solve_program
from lgp.refinement.program import build_program


def test_history_records_every_iteration(seed_lab_problem) -> None:  # type: ignore[no-untyped-def]
    p = seed_lab_problem
    actions = (p.task.action(["pick", "r", "box", "table"]), p.task.action(["place", "r", "box", "shelf"]))
    switches, modes = p.modes(Skeleton(actions, states_along(p.task.init, list(actions))))
    layout = Layout(len(actions), 1, 0)
    program = build_program(p.world, layout, modes, switches, x0=np.tile(p.world.q_start(), layout.points))
    res = solve_program(program)
    assert res.success and res.iterations > 0
    h = res.history
    assert set(h) == {"obj", "inf_pr", "inf_du"}
    assert all(len(v) == res.iterations + 1 for v in h.values())
    assert h["inf_pr"][0] > 1e-3 > h["inf_pr"][-1]  # the start violates the grasp; the solution does not
    assert abs(h["obj"][-1] - res.cost) < 1e-9
