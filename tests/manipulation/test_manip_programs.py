"""The Panda problems' trajectory programs, built but not solved: their named grasp, placement and
stack blocks, and every block's Jacobian (and the cost's gradient) against central finite
differences at seeded configurations within the program's bounds.

Two programs per problem: the keyframe program (one step per action, no substeps) and a short
path (three steps per action, one substep), both with every candidate distance row. The grasp,
placement and stack rows are CasADi kinematics: they agree with the differences to ~1e-9. The
collision rows go through coal; distances above the program's cap are constant (zero rows).
"""

from __future__ import annotations

import re
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from manipulation_helpers import MODELS, replace_once

import lgp
from lgp.logic.skeletons import skeletons
from lgp.refinement.layout import Layout
from lgp.refinement.nlp import solve_program
from lgp.refinement.program import build_program

#: what each switch of the blocks domain puts at its keyframe
GRASP_ROWS = ("grasp_down", "grasp_at", "grasp_faces")
PLACE_ROWS = ("on_surface", "upright", "inside")
STACK_ROWS = ("on_surface", "upright", "centred")


@pytest.fixture(scope="module")
def problems():  # type: ignore[no-untyped-def]
    """name -> (problem, first skeleton, switches, modes)."""
    out = {}
    for name in ("panda_pick_place", "panda_tower3"):
        p = lgp.load(MODELS / name)
        sk = next(iter(skeletons(p.task)))
        switches, modes = p.modes(sk)
        out[name] = (p, sk, switches, modes)
    return out


LAYOUTS = {"keyframes": (1, 0), "path": (3, 1)}


@pytest.fixture(scope="module")
def programs(problems):  # type: ignore[no-untyped-def]
    """(name, layout) -> (program, derivative function, value function)."""
    out = {}
    for name, (p, sk, switches, modes) in problems.items():
        for kind, (steps, substeps) in LAYOUTS.items():
            prog = build_program(p.world, Layout(len(sk), steps, substeps), modes, switches)
            jac = ca.Function("derivatives", [prog.x],
                              [ca.jacobian(prog.g, prog.x), ca.gradient(prog.f, prog.x)])
            val = ca.Function("values", [prog.x], [prog.g, prog.f])
            out[(name, kind)] = (prog, jac, val)
    return out


def test_skeletons_are_the_expected_ones(problems) -> None:  # type: ignore[no-untyped-def]
    assert str(problems["panda_pick_place"][1]) == "pick(panda,b1,table) ; place(panda,b1,goal)"
    assert str(problems["panda_tower3"][1]) == (
        "pick(panda,b1,table) ; place(panda,b1,spot) ; pick(panda,b2,table) ; stack(panda,b2,b1) ; "
        "pick(panda,b3,table) ; stack(panda,b3,b2)")


@pytest.mark.parametrize("kind", list(LAYOUTS))
def test_tower_blocks_are_named_after_keyframe_and_action(programs, kind: str) -> None:  # type: ignore[no-untyped-def]
    prog = programs[("panda_tower3", kind)][0]
    names = [b.name for b in prog.blocks]
    expected = []
    actions = ["pick(panda,b1,table)", "place(panda,b1,spot)", "pick(panda,b2,table)", "stack(panda,b2,b1)",
               "pick(panda,b3,table)", "stack(panda,b3,b2)"]
    for k, a in enumerate(actions, start=1):
        rows = GRASP_ROWS if a.startswith("pick") else PLACE_ROWS if a.startswith("place") else STACK_ROWS
        expected += [f"k{k}.{a}.{r}" for r in rows]
    assert names == expected + ["collisions"]
    assert prog.infeasible == []
    sizes = {b.name.rsplit(".", 1)[-1]: b.size for b in prog.blocks}
    assert sizes == {"grasp_down": 3, "grasp_at": 3, "grasp_faces": 1, "on_surface": 1, "upright": 3,
                     "centred": 2, "inside": 8, "collisions": prog.block("collisions").size}
    assert sum(b.size for b in prog.blocks) == prog.g.shape[0] == prog.lbg.size
    c = prog.block("collisions")
    assert c.start + c.size == prog.g.shape[0] and c.size > 100


def test_fingers_are_fixed_per_mode_in_the_bounds(programs) -> None:  # type: ignore[no-untyped-def]
    """Open (0.04 each) before a grasp and after a release, at half the box (0.025) while held,
    from the grasp keyframe through the release keyframe."""
    prog = programs[("panda_tower3", "path")][0]
    lo, hi = prog.lbx.reshape(-1, 9), prog.ubx.reshape(-1, 9)
    assert np.array_equal(lo[:, 7:], hi[:, 7:])
    fingers = lo[1:, 7]
    # 3..6, 9..12, 15..18
    held = np.array([(i // 3) % 2 == 1 or (i > 0 and i % 6 == 0) for i in range(1, prog.layout.points)])
    assert np.allclose(fingers[held], 0.025) and np.allclose(fingers[~held], 0.04)
    assert np.allclose(lo[1:, 8], lo[1:, 7])


def _x(prog, world, rng: np.random.Generator, near_start: bool) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Uniform within the joint limits, or the start plus 0.3 rad noise (arm above the table)."""
    lo, hi = world.limits()
    points = prog.layout.points
    if near_start:
        x = np.tile(world.q_start(), points) + rng.normal(scale=0.3, size=points * world.nq)
    else:
        x = rng.uniform(np.tile(lo, points), np.tile(hi, points))
    return np.clip(x, prog.lbx, prog.ubx)


def central_differences(val: ca.Function, x: np.ndarray, h: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    n = x.size
    g0 = np.array(val(x)[0]).ravel()
    jg, jf = np.zeros((g0.size, n)), np.zeros(n)
    for i in range(n):
        e = np.zeros(n)
        e[i] = h
        (gp, fp), (gm, fm) = val(x + e), val(x - e)
        jg[:, i] = (np.array(gp).ravel() - np.array(gm).ravel()) / (2 * h)
        jf[i] = (float(fp) - float(fm)) / (2 * h)
    return jg, jf


KEYFRAME_BLOCK = re.compile(r"^k\d+\.(pick|place|stack)\(.*\)\."
                            r"(grasp_down|grasp_at|grasp_faces|on_surface|upright|centred|inside)$")


@pytest.mark.parametrize("sampling", ["uniform", "near-start"])
@pytest.mark.parametrize("kind", list(LAYOUTS))
@pytest.mark.parametrize("name", ["panda_pick_place", "panda_tower3"])
def test_jacobian_and_gradient_match_finite_differences(programs, problems, name: str, kind: str,
                                                        sampling: str) -> None:  # type: ignore[no-untyped-def]
    prog, jac, val = programs[(name, kind)]
    world = problems[name][0].world
    seed = 1000 * list(LAYOUTS).index(kind) + (7 if sampling == "uniform" else 11)
    x = _x(prog, world, np.random.default_rng(seed), sampling == "near-start")
    assert (x >= prog.lbx).all() and (x <= prog.ubx).all()
    jg, jf = (np.array(v) for v in jac(x))
    fd_g, fd_f = central_differences(val, x)
    assert np.abs(jf.ravel() - fd_f).max() < 1e-6 * max(1.0, np.abs(fd_f).max())
    rel = np.abs(jg - fd_g) / np.maximum(1.0, np.abs(jg))
    coll = prog.block("collisions")
    checked = 0
    for b in prog.blocks:
        rows = slice(b.start, b.start + b.size)
        if b is coll:
            continue
        assert KEYFRAME_BLOCK.match(b.name), b.name
        assert rel[rows].max() < 1e-5, (b.name, rel[rows].max())
        assert np.abs(jg[rows]).max() > 0.05, b.name  # the rows do depend on x
        checked += 1
    assert checked == len(prog.blocks) - 1
    rows = slice(coll.start, coll.start + coll.size)
    assert rel[rows].max() < 5e-5, rel[rows].max()
    live = np.abs(jg[rows]).max(axis=1) > 0  # rows below the distance cap
    assert live.sum() >= 10, live.sum()
    assert (np.abs(fd_g[rows][~live]) < 1e-6).all()  # capped rows are flat for the differences too


# --- a box the hand cannot close on ------------------------------------------------------------


def test_box_wider_than_the_panda_opens_is_structurally_infeasible(copy_problem) -> None:  # type: ignore[no-untyped-def]
    """A 10 cm box (the Panda opens to 8 cm): the fingers_fit row is constant, checked at build
    time and reported, and refining the skeleton stops before IPOPT."""
    folder: Path = copy_problem("panda_pick_place")
    replace_once(folder / "scene.yaml", "size: [0.05, 0.05, 0.05]", "size: [0.1, 0.1, 0.05]")
    p = lgp.load(folder)
    assert p.world.robots["panda"].max_open == pytest.approx(0.08)
    sk = next(iter(skeletons(p.task)))
    switches, modes = p.modes(sk)
    prog = build_program(p.world, Layout(2, 1, 0), modes, switches)
    assert len(prog.infeasible) == 1
    assert prog.infeasible[0].startswith("k1.pick(panda,b1,table).fingers_fit (the object is 100 mm wide, "
                                         "the gripper opens 80 mm): ")
    assert "nothing can change it" in prog.infeasible[0]
    assert all("fingers_fit" not in b.name for b in prog.blocks)
    res = solve_program(prog)
    assert not res.success and res.status.startswith("structurally infeasible") and res.iterations == 0
    sol = lgp.refine(p, sk)
    assert sol.status == "infeasible" and "fingers_fit" in sol.reason
