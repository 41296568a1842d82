"""Grasp rows with a free offset (issue 10): a side grasp's height and a top grasp's depth are
the z entry of `grasp_at`, a range row (lb < ub) at the declared bounds, the x and y entries
equalities; their Jacobian in the Panda's program against central differences.

`grasp_residuals` takes the gripper pose in the object's frame (r_rel = R_bᵀ R_g, p_rel =
R_bᵀ (p_g − p_b)): here the object sits at the origin, so r_rel, p_rel are the gripper's pose.
"""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from finite_differences import central_jacobian

import lgp
from lgp.geometry.scene import Body
from lgp.logic.skeletons import skeletons
from lgp.modes.declaration import GraspRanges
from lgp.refinement.keyframes import Hand, grasp_residuals
from lgp.refinement.layout import Layout
from lgp.refinement.program import build_program

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"
TALL = Body("b1", "box", (0.04, 0.04, 0.07), np.eye(4))  # the box of models/panda_side_grasp
CAN = Body("c1", "cylinder", (0.02, 0.08), np.eye(4))  # r 2 cm, 8 cm tall
SIDE = GraspRanges(side_height=(-0.8, 0.8))
TOP = GraspRanges(top_depth=(0.01, 0.03))
PANDA = Hand(None, 0.08, SIDE)  # frame at the centre horizontally, opens 8 cm
TOL = 1e-9


def rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def down(yaw: float = 0.0) -> np.ndarray:
    """Gripper pointing down (z_g = −z), turned by `yaw` about the vertical."""
    return rz(yaw) @ np.diag([1.0, -1.0, -1.0])


def side(azimuth: float = 0.0) -> np.ndarray:
    """Gripper approaching horizontally at `azimuth` (its z), x_g up."""
    z = np.array([np.cos(azimuth), np.sin(azimuth), 0.0])
    x = np.array([0.0, 0.0, 1.0])
    return np.column_stack([x, np.cross(z, x), z])


def violated(rows) -> list[str]:  # type: ignore[no-untyped-def]
    bad = []
    for name, value, lo, hi in rows:
        v = np.array(value, dtype=float).ravel()
        if (v < np.asarray(lo, float) - TOL).any() or (v > np.asarray(hi, float) + TOL).any():
            bad.append(name)
    return bad


def row(rows, name: str):  # type: ignore[no-untyped-def]
    return next(r for r in rows if r[0] == name)


# --- the rows ----------------------------------------------------------------------------------


def test_side_grasp_height_is_a_range_row_at_the_declared_fractions() -> None:
    """±0.8 of the 3.5 cm half height: z in [−28, 28] mm, x and y equalities."""
    _, _, lo, hi = row(grasp_residuals("side", side(), np.zeros(3), TALL, PANDA), "grasp_at")
    assert lo == pytest.approx([0, 0, -0.028]) and hi == pytest.approx([0, 0, 0.028])
    for z in (-0.028, -0.01, 0.0, 0.019, 0.028):
        assert violated(grasp_residuals("side", side(), np.array([0, 0, z]), TALL, PANDA)) == [], z
    for z in (-0.0285, 0.0285, 0.035):
        assert violated(grasp_residuals("side", side(), np.array([0, 0, z]), TALL, PANDA)) == ["grasp_at"], z
    # the free offset is the height only: off the axis horizontally still fails
    assert violated(grasp_residuals("side", side(), np.array([0, 0.005, 0.02]), TALL, PANDA)) == ["grasp_at"]


def test_without_declared_ranges_a_hand_grasps_at_one_point() -> None:
    """Hand(ranges=None): the grasps before issue 10, the centre height and the robot's depth."""
    fixed = Hand(None, 0.08)
    _, _, lo, hi = row(grasp_residuals("side", side(), np.zeros(3), TALL, fixed), "grasp_at")
    assert np.array_equal(lo, hi) and np.array_equal(lo, np.zeros(3))
    assert violated(grasp_residuals("side", side(), np.array([0, 0, 0.01]), TALL, fixed)) == ["grasp_at"]
    # the default declaration: the middle half of the height
    _, _, lo, hi = row(grasp_residuals("side", side(), np.zeros(3), TALL, Hand(None, 0.08, GraspRanges())),
                       "grasp_at")
    assert lo[2] == pytest.approx(-0.0175) and hi[2] == pytest.approx(0.0175)


def test_top_grasp_depth_is_a_range_row_below_the_top_face() -> None:
    """Depth 1-3 cm below the top face of a 7 cm box: frame z in [0.5, 2.5] cm above the centre."""
    hand = Hand(None, 0.08, TOP)
    rows = grasp_residuals("top", down(), np.zeros(3), TALL, hand)
    _, _, lo, hi = row(rows, "grasp_at")
    assert lo == pytest.approx([0, 0, 0.005]) and hi == pytest.approx([0, 0, 0.025])
    assert [r[0] for r in rows] == ["grasp_down", "grasp_at", "grasp_faces"]
    for z in (0.005, 0.015, 0.025):
        assert violated(grasp_residuals("top", down(), np.array([0, 0, z]), TALL, hand)) == [], z
    for z in (0.0, 0.004, 0.026, 0.035):
        assert violated(grasp_residuals("top", down(), np.array([0, 0, z]), TALL, hand)) == ["grasp_at"], z


def test_top_depth_defaults_to_the_robots_and_is_cut_at_the_bottom_face() -> None:
    """No declared depth: the robot's grasp_depth (None: the centre); a range deeper than the
    object: cut at its bottom face; a suction tool (no fingers) holds at its face regardless."""
    declared = Hand(None, 0.08, GraspRanges())
    centre = row(grasp_residuals("top", down(), np.zeros(3), TALL, declared), "grasp_at")
    assert centre[2] == pytest.approx(np.zeros(3)) and centre[3] == pytest.approx(np.zeros(3))
    deep = GraspRanges(top_depth=(0.05, 0.5))
    _, _, lo, hi = row(grasp_residuals("top", down(), np.zeros(3), TALL, Hand(None, 0.08, deep)), "grasp_at")
    assert lo[2] == pytest.approx(-0.035) and hi[2] == pytest.approx(-0.015)
    suction = Hand(0.0, float("inf"), TOP, fingers=False)
    _, _, lo, hi = row(grasp_residuals("top", down(), np.zeros(3), TALL, suction), "grasp_at")
    assert lo[2] == pytest.approx(0.035) and hi[2] == pytest.approx(0.035)


@pytest.mark.parametrize("azimuth", np.linspace(-np.pi, np.pi, 7))
def test_standing_cylinder_from_the_side_at_any_azimuth_and_a_free_height(azimuth: float) -> None:
    rows = grasp_residuals("side", side(azimuth), np.array([0, 0, 0.02]), CAN, PANDA)
    assert [r[0] for r in rows] == ["grasp_level", "grasp_at"]  # no face to line up with
    assert violated(rows) == []
    above = np.array([0, 0, 0.033])  # 0.8 × 4 cm = 3.2 cm at most
    assert violated(grasp_residuals("side", side(azimuth), above, CAN, PANDA)) == ["grasp_at"]


@pytest.mark.parametrize("yaw", np.linspace(-np.pi, np.pi, 7))
def test_standing_cylinder_from_the_top_at_any_angle(yaw: float) -> None:
    hand = Hand(None, 0.08, TOP)
    rows = grasp_residuals("top", down(yaw), np.array([0, 0, 0.02]), CAN, hand)  # 2 cm below the top face
    assert [r[0] for r in rows] == ["grasp_down", "grasp_at"]
    assert violated(rows) == []


# --- the rows in the Panda's program -----------------------------------------------------------


def _program(folder: Path):  # type: ignore[no-untyped-def]
    """The keyframe program (one step per action) of the problem's first skeleton."""
    p = lgp.load(folder)
    sk = next(iter(skeletons(p.task)))
    switches, modes = p.modes(sk)
    return build_program(p.world, Layout(len(sk), 1, 0), modes, switches)


@pytest.mark.parametrize("folder, obj, blocks", [
    (REPO / "models" / "panda_side_grasp", "b1", ("grasp_level", "grasp_face", "grasp_at")),
    (DATA / "panda_cylinder_side", "c1", ("grasp_level", "grasp_at")),
    (DATA / "panda_cylinder_top", "c1", ("grasp_down", "grasp_at")),
])
def test_program_grasp_rows_are_ranges_and_match_finite_differences(folder: Path, obj: str,
                                                                   blocks: tuple[str, ...]) -> None:
    """The keyframe program's grasp blocks: `grasp_at` a range in z at the declared bounds (an
    equality in x, y), and their Jacobian against central differences at random joints."""
    prog = _program(folder)
    name = f"k1.pick(panda,{obj},table)"
    assert [b.name for b in prog.blocks if b.name.startswith(name)] == [f"{name}.{b}" for b in blocks]
    at = prog.block(f"{name}.grasp_at")
    lo, hi = prog.lbg[at.start:at.start + 3], prog.ubg[at.start:at.start + 3]
    want = {"panda_side_grasp": (-0.028, 0.028), "panda_cylinder_side": (-0.032, 0.032),
            "panda_cylinder_top": (0.01, 0.03)}[folder.name]  # ±0.8 h; 1-3 cm below the top face
    assert lo == pytest.approx([0, 0, want[0]]) and hi == pytest.approx([0, 0, want[1]])
    named = ca.Function("named", [prog.x], [prog.curved])
    jac = ca.Function("jacobian", [prog.x], [ca.jacobian(prog.curved, prog.x)])
    x = np.random.default_rng(5).uniform(prog.lbx, prog.ubx)
    j, fd = np.array(jac(x)), central_jacobian(named, x)
    for b in blocks:
        blk = prog.block(f"{name}.{b}")
        rows = slice(blk.start, blk.start + blk.size)
        assert np.abs(j[rows] - fd[rows]).max() < 1e-6, b
        assert np.abs(j[rows]).max() > 0.05, b  # the rows do depend on the joints
