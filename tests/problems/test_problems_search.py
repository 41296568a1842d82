"""Problems for the LGP tree search: panda_tower5 (a 25 cm tower), panda_nonmonotonic (the goal
spot is taken) and panda_ceiling (no tower fits under a low ceiling), after Lagriffoul et al. 2018.

Each shipped skeleton solves and certifies; each shortest symbolic plan (the `_short` files) is
geometrically infeasible and refuted by the keyframe program alone, so a search that refines
keyframe programs of prefixes can prune it before any path is computed.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]

SOLVED = [
    pytest.param("panda_tower5", marks=pytest.mark.slow),
    "panda_nonmonotonic",
    pytest.param("panda_ceiling", marks=pytest.mark.slow),
]
REFUTED = ["panda_nonmonotonic", "panda_ceiling"]
TOWER5 = ["b1", "b2", "b3", "b4", "b5"]


@pytest.mark.parametrize("name", SOLVED)
def test_skeleton_file_solves_and_certifies(solved_file, name: str) -> None:  # type: ignore[no-untyped-def]
    problem, skeleton, result = solved_file(name, name)
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.status == "solved", best.reason if best else result.reason
    assert best.certificate.ok, best.certificate.summary()
    assert [a.signature for a in best.skeleton.actions] == [a.signature for a in skeleton.actions]
    assert problem.task.goal.satisfied(best.skeleton.states[-1])
    assert best.trajectory.q.shape == (len(skeleton) * problem.scene.options.steps + 1, problem.world.nq)


@pytest.mark.parametrize("name", REFUTED)
def test_short_skeleton_is_refuted_at_the_keyframes(solved_file, name: str) -> None:  # type: ignore[no-untyped-def]
    """Symbolically valid (read_skeleton checks preconditions and goal), geometrically infeasible:
    the keyframe program fails and no path program is built."""
    _, _, result = solved_file(name, f"{name}_short")
    assert result.status == "infeasible", result.reason
    assert result.best is None
    (sol,) = result.candidates
    assert sol.status == "infeasible"
    assert list(sol.stages) == ["keyframes"], sol.stages
    assert not sol.stages["keyframes"].success
    assert sol.reason.startswith("keyframes infeasible"), sol.reason
    assert sol.trajectory is None


@pytest.mark.parametrize("name", REFUTED)
def test_short_skeleton_is_the_shortest_plan(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    """What a shortest-first search meets first is the infeasible plan, and the working one is longer."""
    import lgp
    from lgp.logic.skeletons import skeletons

    problem = loaded(name)
    short = lgp.read_skeleton(REPO / "skeletons" / f"{name}_short.yaml", problem)
    working = lgp.read_skeleton(REPO / "skeletons" / f"{name}.yaml", problem)
    first = next(iter(skeletons(problem.task)))
    assert [a.signature for a in first.actions] == [a.signature for a in short.actions]
    assert len(working) > len(short)


def _tower_final(solved_file):  # type: ignore[no-untyped-def]
    problem, _, result = solved_file("panda_tower5", "panda_tower5")
    assert result.best is not None, result.reason
    frames = result.best.trajectory.frames
    return problem, {b: frames[b][-1] for b in TOWER5}


@pytest.mark.slow
def test_tower5_is_stacked(solved_file) -> None:  # type: ignore[no-untyped-def]
    """At the last point: b1 inside the spot region, each box's centre within the stack tolerance
    (5 mm per axis, in the frame of the box below), its bottom on the top of the one below within
    1 mm, all upright; the top at 25 cm."""
    problem, final = _tower_final(solved_file)
    half = {b.name: b.size[2] / 2 for b in problem.scene.objects}
    spot = next(s for s in problem.scene.supports if s.name == "spot")
    x0, y0, x1, y1 = spot.region
    p1 = final["b1"][:3, 3]
    assert x0 + 0.025 - 1e-6 <= p1[0] <= x1 - 0.025 + 1e-6 and y0 + 0.025 - 1e-6 <= p1[1] <= y1 - 0.025 + 1e-6
    assert abs(p1[2] - half["b1"] - spot.height) < 1e-3
    for below, above in itertools.pairwise(TOWER5):
        local = final[below][:3, :3].T @ (final[above][:3, 3] - final[below][:3, 3])
        assert np.linalg.norm(local[:2]) <= 5e-3 + 1e-6, (below, above, local)
        gap = local[2] - half[above] - half[below]
        assert abs(gap) <= 1e-3, (below, above, gap)
    for b in TOWER5:
        assert final[b][2, 2] > 0.999, (b, final[b][:3, :3])
    assert final["b5"][2, 3] + half["b5"] == pytest.approx(0.25, abs=2e-3)


@pytest.mark.slow
def test_tower5_centres_within_5mm_horizontally(solved_file) -> None:  # type: ignore[no-untyped-def]
    _, final = _tower_final(solved_file)
    for below, above in itertools.pairwise(TOWER5):
        offset = final[above][:2, 3] - final[below][:2, 3]
        assert np.linalg.norm(offset) <= 5e-3 + 1e-6, (below, above, offset)
