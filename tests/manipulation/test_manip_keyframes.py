"""Grasp and placement constraints of one keyframe on tiny cases, without solving anything.

`grasp_residuals` takes the gripper pose in the object's frame (r_rel = R_bᵀ R_g, p_rel =
R_bᵀ (p_g − p_b)); here the box sits at the origin, so r_rel, p_rel are the gripper's pose.
The gripper closes its fingers along its y axis and approaches along its z axis. A row
`(name, value, lb, ub)` holds when lb ≤ value ≤ ub (to 1e-9 here: the cases are exact).
`placement_rows` take numpy poses too (they return casadi DM values).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from manipulation_helpers import MODELS

from lgp.geometry.scene import Body, Scene
from lgp.modes.tolerances import Tolerances
from lgp.refinement.keyframes import Hand, Surface, grasp_residuals, grip_width, placement_rows, surface
from lgp.verify.supports import rests_on

BOX = Body("b1", "box", (0.05, 0.05, 0.05), np.eye(4))
LONG = Body("long", "box", (0.04, 0.08, 0.05), np.eye(4))  # narrower along x
WIDE = Body("wide", "box", (0.1, 0.1, 0.05), np.eye(4))  # wider than the Panda opens (0.08)
PANDA = Hand(None, 0.08)  # the Panda: frame at the object's centre, fingers open to 8 cm
TOL = 1e-9


def rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def ry(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def down(yaw: float = 0.0) -> np.ndarray:
    """Gripper pointing down (z_g = −z), turned by `yaw` about the vertical."""
    return rz(yaw) @ rx(np.pi)


def side(approach: np.ndarray, x_up: bool = True) -> np.ndarray:
    """Gripper approaching horizontally along `approach` (its z), x_g vertical (up or down)."""
    z = np.asarray(approach, float) / np.linalg.norm(approach)
    x = np.array([0, 0, 1.0 if x_up else -1.0])
    return np.column_stack([x, np.cross(z, x), z])


def violated(rows, tol: float = TOL) -> list[str]:  # type: ignore[no-untyped-def]
    """Names of the rows outside their bounds."""
    bad = []
    for name, value, lo, hi in rows:
        v = np.array(value, dtype=float).ravel()
        if (v < np.asarray(lo, float) - tol).any() or (v > np.asarray(hi, float) + tol).any():
            bad.append(name.rsplit(".", 1)[-1])
    return bad


def names(rows) -> list[str]:  # type: ignore[no-untyped-def]
    return [r[0].rsplit(".", 1)[-1] for r in rows]


# --- top grasp ---------------------------------------------------------------------------------


@pytest.mark.parametrize("yaw", [0.0, np.pi / 2, np.pi, -np.pi / 2])
@pytest.mark.parametrize("hand", [Hand(), PANDA], ids=["any-hand", "panda"])
def test_top_grasp_holds_pointing_down_at_the_centre(yaw: float, hand: Hand) -> None:
    rows = grasp_residuals("top", down(yaw), np.zeros(3), BOX, hand)
    assert names(rows) == ["grasp_down", "grasp_at", "grasp_faces"]
    assert violated(rows) == []


def test_top_grasp_fails_with_fingers_across_no_face_pair() -> None:
    assert violated(grasp_residuals("top", down(np.pi / 4), np.zeros(3), BOX, PANDA)) == ["grasp_faces"]
    assert violated(grasp_residuals("top", down(0.1), np.zeros(3), BOX, PANDA)) == ["grasp_faces"]


def test_top_grasp_fails_pointing_up_or_tilted() -> None:
    assert violated(grasp_residuals("top", np.eye(3), np.zeros(3), BOX, PANDA)) == ["grasp_down"]
    assert violated(grasp_residuals("top", rz(np.pi / 2), np.zeros(3), BOX, PANDA)) == ["grasp_down"]
    # pointing down but tilted by 5°: the approach axis leaves the vertical
    tilted = rx(np.deg2rad(5)) @ down()
    assert "grasp_down" in violated(grasp_residuals("top", tilted, np.zeros(3), BOX, PANDA))


@pytest.mark.parametrize("offset", [[0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01], [0, 0, -0.01]])
def test_top_grasp_fails_one_centimetre_off(offset: list[float]) -> None:
    assert violated(grasp_residuals("top", down(), np.array(offset), BOX, PANDA)) == ["grasp_at"]


def test_top_grasp_with_zero_depth_sits_on_the_top_face() -> None:
    """Hand(depth=0): the gripper frame on the top face (the UR5's suction cup), not at the centre."""
    hand = Hand(depth=0.0)
    assert violated(grasp_residuals("top", down(), np.array([0, 0, 0.025]), BOX, hand)) == []
    assert violated(grasp_residuals("top", down(np.pi / 2), np.array([0, 0, 0.025]), BOX, hand)) == []
    assert violated(grasp_residuals("top", down(), np.zeros(3), BOX, hand)) == ["grasp_at"]
    assert violated(grasp_residuals("top", down(), np.array([0, 0, 0.024]), BOX, hand)) == ["grasp_at"]
    # a positive depth: that far below the top face
    assert violated(grasp_residuals("top", down(), np.array([0, 0, 0.015]), BOX, Hand(depth=0.01))) == []


def test_top_grasp_of_a_long_box_closes_across_its_narrow_side() -> None:
    # y_g along x_b (yaw π/2): fingers across the 4 cm; y_g along y_b (yaw 0): across the 8 cm
    assert violated(grasp_residuals("top", down(np.pi / 2), np.zeros(3), LONG, PANDA)) == []
    assert violated(grasp_residuals("top", down(-np.pi / 2), np.zeros(3), LONG, PANDA)) == []
    assert violated(grasp_residuals("top", down(0.0), np.zeros(3), LONG, PANDA)) == ["grasp_faces"]
    assert grip_width(LONG) == pytest.approx(0.04) and grip_width(BOX) == pytest.approx(0.05)


def test_point_grasp_is_on_the_vertical_axis_inside_the_box() -> None:
    assert violated(grasp_residuals("point", np.eye(3), np.array([0, 0, 0.02]), BOX, Hand())) == []
    for offset in ([0, 0, 0.03], [0.001, 0, 0]):
        assert violated(grasp_residuals("point", np.eye(3), np.array(offset), BOX, Hand())) == ["grasp_point"]


# --- side grasp --------------------------------------------------------------------------------


APPROACHES = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]


@pytest.mark.parametrize("approach", APPROACHES)
@pytest.mark.parametrize("x_up", [True, False])
def test_side_grasp_holds_along_a_face_normal_at_centre_height(approach: list[int], x_up: bool) -> None:
    r = side(np.array(approach, float), x_up)
    rows = grasp_residuals("side", r, np.zeros(3), BOX, PANDA)
    assert names(rows) == ["grasp_level", "grasp_face", "grasp_at"]
    assert violated(rows) == []
    # with a depth the frame sits that far inside the face it approaches
    p = -(0.025 - 0.01) * r[:, 2]
    assert violated(grasp_residuals("side", r, p, BOX, Hand(0.01, 0.08))) == []
    assert violated(grasp_residuals("side", r, np.zeros(3), BOX, Hand(0.01, 0.08))) == ["grasp_at"]


def test_side_grasp_fails_tilted_rolled_or_off_the_face_normal() -> None:
    r = side(np.array([1.0, 0, 0]))
    pitched = r @ ry(np.deg2rad(10))
    assert violated(grasp_residuals("side", pitched, np.zeros(3), BOX, PANDA)) == ["grasp_level"]
    yawed = r @ rz(np.pi / 2)  # x_g level
    assert violated(grasp_residuals("side", yawed, np.zeros(3), BOX, PANDA)) == ["grasp_level"]
    assert violated(grasp_residuals("side", rz(np.pi / 4) @ r, np.zeros(3), BOX, PANDA)) == ["grasp_face"]
    assert violated(grasp_residuals("side", r, np.array([0, 0, 0.01]), BOX, PANDA)) == ["grasp_at"]


def test_side_grasp_of_a_long_box_approaches_along_its_long_axis() -> None:
    """The fingers close across the narrow extent (x, 4 cm): the approach is along y."""
    along_y, along_x = side(np.array([0, 1.0, 0])), side(np.array([1.0, 0, 0]))
    assert violated(grasp_residuals("side", along_y, np.zeros(3), LONG, PANDA)) == []
    assert violated(grasp_residuals("side", along_x, np.zeros(3), LONG, PANDA)) == ["grasp_face"]
    p = -(0.04 - 0.01) * along_y[:, 2]  # 1 cm inside the face at y = −4 cm
    assert violated(grasp_residuals("side", along_y, p, LONG, Hand(0.01, 0.08))) == []


# --- a box wider than the hand opens -----------------------------------------------------------


@pytest.mark.parametrize("kind, r", [("top", down()), ("side", side(np.array([1.0, 0, 0])))])
def test_box_wider_than_max_open_fails_on_a_row_nothing_can_change(kind: str, r: np.ndarray) -> None:
    rows = grasp_residuals(kind, r, np.zeros(3), WIDE, PANDA)
    fit = next(row for row in rows if row[0].startswith("fingers_fit"))
    assert fit[0] == "fingers_fit (the object is 100 mm wide, the gripper opens 80 mm)"  # both widths named
    assert violated(rows) == [fit[0]]  # the pose itself is a fine grasp
    assert float(np.array(fit[1]).ravel()[0]) == pytest.approx(0.1)
    assert float(fit[3][-1]) == pytest.approx(0.08)
    # symbolically: the row depends on no entry of the gripper pose
    rs, ps = ca.SX.sym("r", 3, 3), ca.SX.sym("p", 3)
    sym = next(row for row in grasp_residuals(kind, rs, ps, WIDE, PANDA) if row[0].startswith("fingers_fit"))
    assert ca.jacobian(sym[1], ca.vertcat(ca.vec(rs), ps)).nnz() == 0
    # boxes the hand can close on have no such row
    for body in (BOX, LONG, Body("flat", "box", (0.06, 0.12, 0.05), np.eye(4))):
        row_names = names(grasp_residuals(kind, r, np.zeros(3), body, PANDA))
        assert not any(n.startswith("fingers_fit") for n in row_names)
    row_names = names(grasp_residuals(kind, r, np.zeros(3), WIDE, Hand()))
    assert not any(n.startswith("fingers_fit") for n in row_names)


# --- placement -----------------------------------------------------------------------------------


GOAL = Surface((0.45, 0.15, 0.55, 0.25), 0.0, None)  # the goal region of panda_pick_place
WORLD = (np.eye(3), np.zeros(3))


def place(surf: Surface, r: np.ndarray, p: list[float], kind: str = "region", body: Body = BOX,
          frame: tuple = WORLD) -> list[str]:
    return violated(placement_rows("k2.place", kind, body, (r, np.array(p, float)), frame, surf))


def test_placement_rows_are_named_per_keyframe() -> None:
    rows = placement_rows("k2.place(panda,b1,goal)", "region", BOX, (np.eye(3), np.array([0.5, 0.2, 0.025])),
                          WORLD, GOAL)
    assert [r[0] for r in rows] == [f"k2.place(panda,b1,goal).{n}"
                                    for n in ("on_surface", "upright", "inside")]
    rows = placement_rows("k4.stack", "stack", BOX, WORLD, WORLD, GOAL)
    assert names(rows) == ["on_surface", "upright", "centred"]


def test_box_resting_centred_in_the_region_holds() -> None:
    assert place(GOAL, np.eye(3), [0.5, 0.2, 0.025]) == []
    assert place(GOAL, rz(np.pi / 4), [0.5, 0.2, 0.025]) == []  # turned, its corners still inside
    assert place(GOAL, rz(2.0), [0.515, 0.185, 0.025]) == []  # its x, y extents: ±3.3 cm


def test_box_one_millimetre_above_the_surface_fails() -> None:
    assert place(GOAL, np.eye(3), [0.5, 0.2, 0.026]) == ["on_surface"]
    assert place(GOAL, np.eye(3), [0.5, 0.2, 0.024]) == ["on_surface"]


def test_tilted_box_fails() -> None:
    assert "upright" in place(GOAL, rx(np.deg2rad(5)), [0.5, 0.2, 0.025])
    assert "upright" in place(GOAL, ry(np.deg2rad(-5)), [0.5, 0.2, 0.025])
    assert "upright" in place(GOAL, rx(np.pi), [0.5, 0.2, 0.025])  # upside down


def test_box_with_a_corner_outside_the_region_fails() -> None:
    assert place(GOAL, np.eye(3), [0.526, 0.2, 0.025]) == ["inside"]  # x up to 0.551 > 0.55
    assert place(GOAL, np.eye(3), [0.5, 0.174, 0.025]) == ["inside"]
    assert place(GOAL, rz(np.pi / 4), [0.52, 0.2, 0.025]) == ["inside"]  # centre fits, a corner does not
    assert place(GOAL, np.eye(3), [0.525, 0.225, 0.025]) == []  # flush with two edges


@pytest.fixture(scope="module")
def scenes():  # type: ignore[no-untyped-def]
    """The scenes of the Panda pick-place and tower problems (parsed only; no robot is loaded)."""
    import lgp

    return lgp.load(MODELS / "panda_pick_place").scene, lgp.load(MODELS / "panda_tower3").scene


def test_placement_on_the_table_uses_the_table_frame(scenes) -> None:  # type: ignore[no-untyped-def]
    scene = scenes[0]
    surf = surface(scene, "table")
    table = scene.body("table").pose
    frame = (table[:3, :3], table[:3, 3])
    assert surf.body == "table" and surf.height == pytest.approx(0.02)
    assert surf.region == pytest.approx((-0.3, -0.5, 0.3, 0.5))
    assert place(surf, np.eye(3), [0.5, -0.2, 0.025], frame=frame) == []
    assert place(surf, np.eye(3), [0.5, -0.2, 0.026], frame=frame) == ["on_surface"]
    assert place(surf, np.eye(3), [0.84, -0.2, 0.025], frame=frame) == ["inside"]  # over the far edge (0.85)


def _on(
    lower: Body, r_low: np.ndarray, p_low: np.ndarray, local: list[float]
) -> tuple[np.ndarray, np.ndarray]:
    """A 5 cm box on top of `lower`, at `local` (x, y) in the lower body's frame, same yaw."""
    h = lower.half_height() + 0.025
    return r_low, r_low @ np.array([local[0], local[1], h]) + p_low


R_LOW, P_LOW = rz(0.3), np.array([0.5, 0.1, 0.025])


def stack(lower: Body, local: list[float]) -> list[str]:
    scene = Scene("s", (), (), (lower, BOX), ())
    surf = surface(scene, lower.name)
    on_top = _on(lower, R_LOW, P_LOW, local)
    return violated(placement_rows("k4.stack", "stack", BOX, on_top, (R_LOW, P_LOW), surf))


LOWER = Body("b0", "box", (0.05, 0.05, 0.05), np.eye(4))  # the tower's boxes: equal sizes
BIG = Body("b0", "box", (0.1, 0.1, 0.05), np.eye(4))


def test_stack_surface_is_the_lower_box_top() -> None:
    surf = surface(Scene("s", (), (), (LOWER, BOX), ()), "b0")
    assert surf == Surface((-0.025, -0.025, 0.025, 0.025), 0.025, "b0")


@pytest.mark.parametrize("lower", [LOWER, BIG], ids=["equal-box", "bigger-box"])
def test_stack_holds_centred_and_fails_6mm_off_centre(lower: Body) -> None:
    assert stack(lower, [0.0, 0.0]) == []
    assert "centred" in stack(lower, [0.006, 0.0])
    assert "centred" in stack(lower, [0.0, -0.006])


@pytest.mark.parametrize("lower", [LOWER, BIG], ids=["equal-box", "bigger-box"])
def test_stack_rows_aim_at_the_centre(lower: Body) -> None:
    """The program aims at the lower box's axis exactly: 4 mm off violates `centred` (the stack
    tolerance is the certificate's limit, not the program's target)."""
    assert stack(lower, [0.0, 0.0]) == []
    assert "centred" in stack(lower, [0.004, 0.0])
    assert "centred" in stack(lower, [-0.0028, 0.0028])


def _frames(lower: Body, local: list[float]) -> tuple[Scene, dict[str, np.ndarray]]:
    r, p = _on(lower, R_LOW, P_LOW, local)
    low, up = np.eye(4), np.eye(4)
    low[:3, :3], low[:3, 3] = R_LOW, P_LOW
    up[:3, :3], up[:3, 3] = r, p
    return Scene("s", (), (), (lower, BOX), ()), {"b0": low, "b1": up}


TOL = Tolerances(stack=0.005)


def test_certificate_rests_on_for_stacks() -> None:
    """The certificate's `on(b1, b0)`: on the lower box's top face, its centre within 5 mm of its axis."""
    for lower in (LOWER, BIG):
        scene, frames = _frames(lower, [0.0, 0.0])
        assert rests_on(scene, frames, "b1", "b0", TOL) is None
    for lower in (LOWER, BIG):
        scene, frames = _frames(lower, [0.004, 0.0])
        assert rests_on(scene, frames, "b1", "b0", TOL) is None
    scene, frames = _frames(BIG, [0.006, 0.0])
    assert "off the axis of b0" in str(rests_on(scene, frames, "b1", "b0", TOL))
    scene, frames = _frames(BIG, [0.0, 0.0])
    frames["b1"][2, 3] += 0.003  # 3 mm above the lower box: it floats
    assert "does not rest on b0" in str(rests_on(scene, frames, "b1", "b0", TOL))


def test_certificate_rests_on_in_a_region(scenes) -> None:  # type: ignore[no-untyped-def]
    """The tower's `spot` (±5 mm for a 5 cm box) lies on the table, found under it."""
    scene = scenes[1]
    frames = {o.name: o.pose for o in scene.obstacles}
    for xy, ok in [((0.5, 0.1), True), ((0.504, 0.096), True), ((0.507, 0.1), False)]:
        h = np.eye(4)
        h[:3, 3] = [*xy, 0.025]
        assert (rests_on(scene, frames | {"b1": h}, "b1", "spot", TOL) is None) is ok, xy
    h = np.eye(4)
    h[:3, 3] = [0.5, 0.1, 0.0275]  # 2.5 mm above: beyond the 1 mm a contact may be open
    assert "floats" in str(rests_on(scene, frames | {"b1": h}, "b1", "spot", TOL))


CYLINDER = Body("token", "cylinder", (0.02, 0.06), np.eye(4))  # radius 2 cm, 6 cm tall


@pytest.mark.parametrize("azimuth", [0.0, 0.3, np.pi / 4, 2.0])
def test_a_cylinder_is_grasped_at_any_angle_about_its_axis(azimuth: float) -> None:
    """Side: approached along any horizontal direction, the frame on the axis at centre height
    (depth 2 cm = the radius); top: closing at any yaw. A box keeps its faces."""
    approach = np.array([np.cos(azimuth), np.sin(azimuth), 0.0])
    p = np.zeros(3)  # on the axis at centre height: `depth` (the radius) inside the face
    assert violated(grasp_residuals("side", side(approach), p, CYLINDER, Hand(0.02, 0.08))) == []
    assert violated(grasp_residuals("top", down(azimuth), np.zeros(3), CYLINDER, PANDA)) == []
    if azimuth in (0.3, 2.0):
        assert "grasp_face" in violated(grasp_residuals("side", side(approach), p, BOX, Hand(0.025, 0.08)))
