"""The seed lab's trajectory program, inspected without solving: its variables, bounds and
named constraint blocks, its derivatives against central finite differences, the layout's
index arithmetic, and the modes and collision pairs it is built from.

The derivative check covers the grasp and placement rows (CasADi kinematics) and the
collision rows through the coal signed-distance callback with its analytic Jacobian.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import lgp
from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import states_along
from lgp.modes.modes import Mode
from lgp.refinement.contacts import hand_free
from lgp.refinement.layout import CheckPoint, Layout
from lgp.refinement.pairs import CONTACT, mode_pairs
from lgp.refinement.program import build_program
from lgp.solver import decode

LINK = ("link", "r", 0)  # the point robot's one collision sphere (its hand)
DISC = ("obstacle", "disc")
BOX = ("object", "box")


@pytest.fixture(scope="module")
def lab(seed_lab_problem):  # type: ignore[no-untyped-def]
    """(problem, skeleton, switches, modes) of the lab's plan pick(r,box,table) ; place(r,box,shelf)."""
    p = seed_lab_problem
    actions = (p.task.action(["pick", "r", "box", "table"]), p.task.action(["place", "r", "box", "shelf"]))
    skeleton = Skeleton(actions, states_along(p.task.init, list(actions)))
    switches, modes = p.modes(skeleton)
    return p, skeleton, switches, modes


@pytest.fixture(scope="module")
def program(lab):  # type: ignore[no-untyped-def]
    p, skeleton, switches, modes = lab
    opts = p.world.scene.options
    return build_program(p.world, Layout(len(skeleton.actions), opts.steps, opts.substeps), modes, switches)


# --- the program's structure ------------------------------------------------------------------


def test_blocks_are_named_after_keyframe_and_action(program) -> None:  # type: ignore[no-untyped-def]
    names = [b.name for b in program.blocks]
    assert "k1.pick(r,box,table).grasp_point" in names
    assert "k2.place(r,box,shelf).inside" in names
    assert "collisions" in names
    # on_surface is a block, or (the point robot's z is fixed) a constant row checked at build time
    assert "k2.place(r,box,shelf).on_surface" in names or not program.infeasible
    assert program.infeasible == []
    assert program.block("k2.place(r,box,shelf).inside").size == 8  # 4 footprint corners × (x, y)
    # blocks tile g without gaps
    starts = [b.start for b in program.blocks]
    assert starts[0] == 0 and starts == sorted(starts)
    assert sum(b.size for b in program.blocks) == program.g.shape[0] == program.lbg.size == program.ubg.size


def test_collision_rows_follow_the_pair_rules(program) -> None:  # type: ignore[no-untyped-def]
    """25 path points + 24 midpoints; q_0 is not constrained. Segment 0: the robot against the
    disc, the table's and the shelf's slabs (the box rests: its pairs are static, checked at
    keyframe 0 = the given start); segment 1: those and the held box against the three;
    keyframe 1 takes only pairs moving in both its segments; keyframe 2 the robot's three and the
    placed box against the disc and the table (static in mode 2, checked at the keyframe that
    starts it; the shelf's slab carries it). Points 1..11 and midpoints 0..11: 3·23 = 69 rows;
    point 12: 3; points 13..23 and midpoints 12..23: 6·23 = 138; point 24: 5. Total 215."""
    block = program.block("collisions")
    assert block.size == 215
    assert (program.lbg[block.start:block.start + block.size] == 0).all()
    assert np.isinf(program.ubg[block.start:block.start + block.size]).all()


def test_decision_vector_and_bounds(program, lab) -> None:  # type: ignore[no-untyped-def]
    p = lab[0]
    nq, points = p.world.nq, program.layout.points
    assert nq == 2 and points == 25
    assert program.x.shape == (nq * points, 1)
    assert program.lbx.shape == program.ubx.shape == (nq * points,)
    assert np.array_equal(program.lbx[:nq], [0.1, 0.1]) and np.array_equal(program.ubx[:nq], [0.1, 0.1])
    assert (program.lbx[nq:] == -0.2).all() and (program.ubx[nq:] == 1.2).all()
    assert np.array_equal(program.q_of(np.arange(50.0))[3], [6.0, 7.0])  # x = vec(Q), point-major


# --- finite differences ----------------------------------------------------------------------


CENTRE = np.array([0.5, 0.5])


def _arc(
    rng: np.random.Generator, n: int, degrees: tuple[float, float], radii: tuple[float, float]
) -> np.ndarray:
    ang = np.deg2rad(np.linspace(*degrees, n) + rng.uniform(-2.0, 2.0, n))
    rad = rng.uniform(*radii, n)
    return CENTRE + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])


def hugging(rng: np.random.Generator) -> np.ndarray:
    """A seeded path that hugs the disc (radius 0.2 m): before the grasp the robot circles it
    2.5–4.5 cm clear, the grasp keyframe is at the box (±5 mm), then the held box circles it
    1–4 cm clear. Close enough that the distances are below the program's distance cap (so the
    callback's Jacobian is exercised), never touching; q_0 exact."""
    q = np.zeros((25, 2))
    q[0] = [0.1, 0.1]
    q[1:12] = _arc(rng, 11, (150.0, 260.0), (0.235, 0.255))
    q[12] = np.array([0.2, 0.2]) + rng.uniform(-0.005, 0.005, 2)
    q[13:] = _arc(rng, 12, (225.0, 405.0), (0.245, 0.26))
    return q.ravel()


def detour(rng: np.random.Generator) -> np.ndarray:
    """A path far around the disc with seeded noise: start → box (0.2, 0.2) → (0.9, 0.2) →
    (0.9, 0.9), 12 steps per action; q_0 exact."""
    start, grasp, corner, end = map(np.array, ([0.1, 0.1], [0.2, 0.2], [0.9, 0.2], [0.9, 0.9]))
    pts = [start + (grasp - start) * s / 12 for s in range(13)]
    pts += [grasp + (corner - grasp) * s / 6 for s in range(1, 7)]
    pts += [corner + (end - corner) * s / 6 for s in range(1, 7)]
    q = np.array(pts)
    q[1:] += rng.uniform(-0.03, 0.03, size=q[1:].shape)
    return q.ravel()


@pytest.fixture(scope="module")
def functions(program):  # type: ignore[no-untyped-def]
    x = program.x
    jac = ca.Function("derivatives", [x], [ca.jacobian(program.g, x), ca.gradient(program.f, x)])
    val = ca.Function("values", [x], [program.g, program.f])
    return jac, val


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


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_jacobian_of_g_and_gradient_of_f_match_finite_differences(program, functions, seed: int) -> None:  # type: ignore[no-untyped-def]
    x = hugging(np.random.default_rng(seed))
    assert (x >= program.lbx).all() and (x <= program.ubx).all()
    jac, val = functions
    jg, jf = (np.array(v) for v in jac(x))
    g = np.array(val(x)[0]).ravel()
    fd_g, fd_f = central_differences(val, x)
    rel = np.abs(jg - fd_g) / np.maximum(1.0, np.abs(jg))
    assert np.abs(jf.ravel() - fd_f).max() < 1e-7
    coll = program.block("collisions")
    for b in program.blocks:
        if b is not coll:
            assert rel[b.start:b.start + b.size].max() < 1e-7, b.name
            if not b.name.endswith("on_surface"):  # the box's height at the place keyframe is fixed
                assert np.abs(jg[b.start:b.start + b.size]).max() > 0.1, b.name  # the rows depend on x
    rows = np.arange(coll.start, coll.start + coll.size)
    assert g[rows].min() > -0.015  # d = g + margin (≤ 0.02) > 5 mm: away from contact
    live = np.abs(jg[rows]).max(axis=1) > 0  # below the distance cap
    assert live.sum() >= 60
    # rows of the held box depend on the grasp keyframe q_12 (x[24:26]) through its relative pose
    box = np.abs(jg[rows, 24:26]).max(axis=1) > 0
    assert (live & box).sum() >= 20 and (live & ~box).sum() >= 20
    # robot sphere–disc: coal is exact for spheres, the Jacobian matches to ~1e-10
    assert rel[rows[~box]].max() < 1e-7
    # box–disc: GJK on a cylinder gives the normal only to ~1e-5 (measured up to 1.8e-5 here;
    # the values agree with the exact planar distance to 1e-11)
    assert rel[rows[box]].max() < 5e-5


def test_object_frames_follow_the_modes(program, lab) -> None:  # type: ignore[no-untyped-def]
    """Without solving: the box rests until keyframe 1, then moves with the gripper at the offset
    of the grasp keyframe, and rests where it was released."""
    x = detour(np.random.default_rng(0))
    traj = decode(program, x, lab[3])
    q, box = program.q_of(x), traj.frames["box"][:, :3, 3]
    assert np.allclose(box[:13], [0.2, 0.2, 0.02], atol=1e-12)
    offset = box[12] - [*q[12], 0.02]
    assert np.allclose(box[12:] - np.column_stack([q[12:], np.full(13, 0.02)]), offset, atol=1e-12)


# --- layout -----------------------------------------------------------------------------------


def test_layout_index_arithmetic() -> None:
    lay = Layout(2, 12, 1)
    assert lay.points == 25
    assert lay.keyframes() == [0, 12, 24] and lay.keyframe(1) == 12
    assert lay.segments_of_point(0) == (0,)
    assert lay.segments_of_point(5) == (0,)
    assert lay.segments_of_point(12) == (0, 1)
    assert lay.segments_of_point(13) == (1,)
    assert lay.segments_of_point(24) == (1, 2)  # the last keyframe opens the final resting mode
    checks = lay.check_points()
    assert len(checks) == 25 + 1 * 24
    assert checks[:25] == [CheckPoint(i, 0.0, lay.segments_of_point(i)) for i in range(25)]
    assert all(c.alpha == 0.5 and c.segments == (c.index // 12,) for c in checks[25:])
    assert [c.index for c in checks[25:]] == list(range(24))


@pytest.mark.parametrize("actions, steps, substeps", [(2, 12, 3), (3, 5, 0), (1, 1, 2), (2, 1, 0)])
def test_check_point_count(actions: int, steps: int, substeps: int) -> None:
    lay = Layout(actions, steps, substeps)
    n = actions * steps
    checks = lay.check_points()
    assert lay.points == n + 1
    assert len(checks) == (n + 1) + substeps * n
    assert sum(c.is_point for c in checks) == n + 1
    alphas = sorted({c.alpha for c in checks if not c.is_point})
    assert alphas == [s / (substeps + 1) for s in range(1, substeps + 1)]


def test_keyframe_layout() -> None:
    """The keyframe stage: one step per action, no substeps; every point is a keyframe."""
    lay = Layout(2, 1, 0)
    assert lay.points == 3 and lay.keyframes() == [0, 1, 2]
    assert [c.segments for c in lay.check_points()] == [(0,), (0, 1), (1, 2)]


# --- modes and pairs -------------------------------------------------------------------------


def test_modes_along_the_lab_skeleton(lab) -> None:  # type: ignore[no-untyped-def]
    _, _, switches, modes = lab
    assert len(modes) == 3
    assert [(s.kind, s.robot, s.object, s.support) for s in switches] == [
        ("grasp", "r", "box", "table"), ("release", "r", "box", "shelf")]
    m0, m1, m2 = modes
    assert m0.held == () and m0.support("box") == "table" and not m0.is_held("box")
    assert m1.holder("box") == "r" and m1.is_held("box") and dict(m1.resting) == {}
    assert m2.held == () and m2.support("box") == "shelf" and m2.holder("box") is None


def test_point_grasp_frees_the_hand(lab) -> None:  # type: ignore[no-untyped-def]
    """Segment 0 approaches the grasp, 1 holds, 2 has just released: a point grasp encloses the
    box (its gripper point lies inside it), so the hand is free against it in all three."""
    _, _, switches, modes = lab
    assert [hand_free(switches, modes, j) for j in range(3)] == [{("r", "box")}] * 3


def _pairs(world, mode: Mode, excl: set) -> dict:  # type: ignore[no-untyped-def]
    out = {}
    for p in mode_pairs(world, mode, excl, 0.02):
        out[(p.a, p.b)] = (p.margin, p.moving)
    return out


TABLE, SHELF = ("obstacle", "table_top"), ("obstacle", "shelf_top")


def test_mode_pairs_of_the_lab(lab) -> None:  # type: ignore[no-untyped-def]
    p, _, switches, modes = lab
    w = p.world
    excl = [hand_free(switches, modes, j) for j in range(3)]
    robot = {(LINK, DISC): (0.02, True), (LINK, TABLE): (0.02, True), (LINK, SHELF): (0.02, True)}
    # resting on the table (a region on the table's top, found under it: that pair is left out);
    # the margin from the disc, which is no support (as while held: a straight set-down keeps it)
    resting = {(BOX, DISC): (0.02, False), (BOX, SHELF): (CONTACT, False)}
    assert _pairs(w, modes[0], excl[0]) == robot | resting
    # held: the box keeps the margin from the disc, which is no support, and the contact bound
    # from the supports
    assert _pairs(w, modes[1], excl[1]) == robot | {(BOX, DISC): (0.02, True), (BOX, TABLE): (CONTACT, True),
                                                    (BOX, SHELF): (CONTACT, True)}
    # resting on the shelf
    on_shelf = {(BOX, DISC): (0.02, False), (BOX, TABLE): (CONTACT, False)}
    assert _pairs(w, modes[2], excl[2]) == robot | on_shelf
    # not free, the hand keeps the margin from the box
    assert _pairs(w, modes[0], set())[(LINK, BOX)] == (0.02, True)
    assert mode_pairs(w, modes[1], excl[1], 0.02) == mode_pairs(w, modes[1], excl[1], 0.02)  # deterministic


def test_mode_pairs_with_a_body_support(make_lab: Callable[..., Path]) -> None:
    """A support that is a body's top: resting on it excludes the pair; held, the object keeps
    only the contact bound from it (it must come down onto it), and the robot still keeps the margin."""
    lab = make_lab()
    scene = lab / "scene.yaml"
    scene.write_text(scene.read_text().replace("supports:\n", "supports:\n  disc_top: {body: disc}\n"))
    world = lgp.load(lab).world
    on_disc = Mode((), (("box", "disc_top"),))
    held = Mode((("box", "r"),), ())
    slabs = {(LINK, TABLE): (0.02, True), (LINK, SHELF): (0.02, True)}
    assert _pairs(world, on_disc, set()) == slabs | {
        (LINK, DISC): (0.02, True), (LINK, BOX): (0.02, True),
        (BOX, TABLE): (CONTACT, False), (BOX, SHELF): (CONTACT, False)}
    assert _pairs(world, held, {("r", "box")}) == slabs | {(LINK, DISC): (0.02, True),
                                                           (BOX, DISC): (CONTACT, True),
                                                           (BOX, TABLE): (CONTACT, True),
                                                           (BOX, SHELF): (CONTACT, True)}
