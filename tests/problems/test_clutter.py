"""The bundled problem panda_clutter (after Lagriffoul et al.'s TAMP benchmarks), written as an
outside user would: the target t stands among four boxes of its size, 1.5 cm from it on every
side, and goes to a goal region.

The scene is checked against that description; with the skeleton that moves both x neighbours
to the table first, the Panda grasps t across x and the result passes the outside re-check.
When it was written (this stop) no seed solved it: the keyframe program closed the fingers
along y into the y neighbours even once the x ones were gone (lgp.refinement.grasp_sides is
the fix), and the search spent its budget on moves of one neighbour at a time (the grasp
conflicts of lgp.search.bounds, the order of lgp.search.tree.occupies and the re-solve from a
feasible prefix are). The search itself took 40-100 s (seeds 0-3) then; it is measured by
`lgp bench`, not here (stop 12: 10 of 10 seeds, median 22 s).

panda_clutter_wall puts a low wall where one neighbour stood: the y axis stays blocked, and
only moving both x neighbours frees t.
"""

from __future__ import annotations

import numpy as np
import pytest

import lgp

GAP = 0.015


def test_four_boxes_stand_1_5_cm_from_the_target_on_every_side() -> None:
    scene = lgp.load("models/panda_clutter").scene
    t = scene.body("t")
    centre = np.asarray(t.pose, float)[:3, 3]
    sides = set()
    for name in ("n1", "n2", "n3", "n4"):
        n = scene.body(name)
        assert n.size == t.size
        offset = np.asarray(n.pose, float)[:3, 3] - centre
        axis = int(np.argmax(np.abs(offset)))
        assert abs(offset[axis]) - t.size[axis] == pytest.approx(GAP)
        assert np.abs(np.delete(offset, axis)).max() == 0
        sides.add((axis, np.sign(offset[axis])))
    assert sides == {(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)}
    assert GAP < 2 * scene.options.margin  # no finger fits between two boxes at the margin


@pytest.mark.slow
def test_moving_the_x_neighbours_first_is_certified_and_rechecked() -> None:
    from outside.recheck import recheck

    from lgp.io.result_json import result_dict

    problem = lgp.load("models/panda_clutter")
    options = lgp.SolveOptions(seed=0)
    result = lgp.solve(problem, options, skeleton="skeletons/panda_clutter.yaml")
    assert result.status == "solved", result.reason
    assert recheck(result_dict(problem, result, options)) == []


def test_against_the_wall_t_has_boxes_on_three_sides_and_the_wall_on_the_fourth() -> None:
    scene = lgp.load("models/panda_clutter_wall").scene
    t, wall = scene.body("t"), scene.body("wall")
    centre = np.asarray(t.pose, float)[:3, 3]
    offsets = {n: np.asarray(scene.body(n).pose, float)[:3, 3] - centre for n in ("a", "b", "c")}
    assert offsets["a"][0] - t.size[0] == pytest.approx(GAP)
    assert offsets["b"][0] + t.size[0] == pytest.approx(-GAP)
    assert offsets["c"][1] - t.size[1] == pytest.approx(GAP)
    wall_at = np.asarray(wall.pose, float)[:3, 3]
    assert (centre[1] - t.size[1] / 2) - (wall_at[1] + wall.size[1] / 2) == pytest.approx(GAP)  # its -y side
    assert wall.size[2] == t.size[2]  # as low as t: the palm passes over it on an x grasp
    assert wall.size[0] < 2 * t.size[0]  # a and b are free on their -y sides: they can be grasped
