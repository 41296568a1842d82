"""The handover skeleton's trajectory program, built but not solved: its keyframe blocks, the
object's pose through the handover (continuous, rigid with the giver before and the receiver
after) against Pinocchio at random configurations, the finger bounds, and the Jacobians of the
keyframe rows and object frames against central finite differences."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from finite_differences import central_jacobian

from lgp.refinement.layout import Layout
from lgp.refinement.program import build_program

#: (steps, substeps): the keyframe program and a short path
LAYOUTS = {"keyframes": (1, 0), "path": (2, 1)}


@pytest.fixture(scope="module")
def programs(handover):  # type: ignore[no-untyped-def]
    problem, skeleton, switches, modes = handover
    return {k: build_program(problem.world, Layout(len(skeleton), s, ss), modes, switches)
            for k, (s, ss) in LAYOUTS.items()}


def _random_x(prog, rng: np.random.Generator) -> np.ndarray:  # type: ignore[no-untyped-def]
    return rng.uniform(prog.lbx, prog.ubx)


def _gripper(world, robot: str, q: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    r = world.robots[robot]
    data = r.model.createData()
    pin.framesForwardKinematics(r.model, data, q[world.q_slices[robot]])
    return np.array(data.oMf[r.gripper_frame].homogeneous)


def _frames(prog, x: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    cols = np.array(prog.frames(x))
    h = np.tile(np.eye(4), (cols.shape[1], 1, 1))
    h[:, :3, :3] = cols[:9].T.reshape(-1, 3, 3).transpose(0, 2, 1)
    h[:, :3, 3] = cols[9:].T
    return h


def test_keyframe_blocks(programs) -> None:  # type: ignore[no-untyped-def]
    """a's top grasp at k1, b's side grasp at k2 (a's holds by construction), placement at k3."""
    names = [b.name for b in programs["keyframes"].blocks]
    assert names == ["k1.pick(a,b1,table_a).grasp_down", "k1.pick(a,b1,table_a).grasp_at",
                     "k1.pick(a,b1,table_a).grasp_faces", "k2.handover(a,b,b1).grasp_level",
                     "k2.handover(a,b,b1).grasp_face", "k2.handover(a,b,b1).grasp_at",
                     "k3.place(b,b1,goal).on_surface", "k3.place(b,b1,goal).upright",
                     "k3.place(b,b1,goal).inside", "collisions"]


@pytest.mark.parametrize("seed", [0, 1])
def test_object_changes_hands_without_moving(handover, programs, seed: int) -> None:  # type: ignore[no-untyped-def]
    """At any x: F = P0 until k1; F = G_a(q) G_a(q_k1)⁻¹ P0 until k2; then G_b(q) G_b(q_k2)⁻¹ F(k2)
    until k3; then it stays. The pose at k2 is the same on both sides of the handover."""
    problem, _, _, _ = handover
    world = problem.world
    prog = programs["path"]
    x = _random_x(prog, np.random.default_rng(seed))
    q, f = prog.q_of(x), _frames(prog, x)
    k1, k2, k3 = prog.layout.keyframes()[1:]
    p0 = world.scene.body("b1").pose
    rel_a = np.linalg.inv(_gripper(world, "a", q[k1])) @ p0
    at_k2 = _gripper(world, "a", q[k2]) @ rel_a
    rel_b = np.linalg.inv(_gripper(world, "b", q[k2])) @ at_k2
    for i in range(len(q)):
        want = (p0 if i <= k1 else _gripper(world, "a", q[i]) @ rel_a if i <= k2
                else _gripper(world, "b", q[i]) @ rel_b if i <= k3 else None)
        assert np.abs(f[i] - want).max() < 1e-9, i


def test_fingers_in_the_bounds(programs) -> None:  # type: ignore[no-untyped-def]
    """a closed (0.025 each) from the pick keyframe through the handover keyframe, b closed from
    the handover keyframe through the place keyframe; open (0.04) otherwise."""
    prog = programs["path"]
    lo, hi = prog.lbx.reshape(prog.layout.points, -1), prog.ubx.reshape(prog.layout.points, -1)
    k1, k2, k3 = prog.layout.keyframes()[1:]
    for fingers, closed in (((7, 8), range(k1, k2 + 1)), ((16, 17), range(k2, k3 + 1))):
        for i in range(1, prog.layout.points):
            want = 0.025 if i in closed else 0.04
            assert np.allclose(lo[i, list(fingers)], want) and np.allclose(hi[i, list(fingers)], want), i


@pytest.mark.parametrize("kind", list(LAYOUTS))
def test_keyframe_rows_and_frames_match_finite_differences(handover, programs, kind: str) -> None:  # type: ignore
    """The rows without distances (grasps of both robots, placement) and the object's frames,
    which pass through the handover composition G_b⁻¹ G_a T."""
    prog = programs[kind]
    x = _random_x(prog, np.random.default_rng(7))
    frames = ca.vertcat(*[ca.reshape(o, -1, 1) for o in prog.frames.call([prog.x])])
    for expr in (prog.curved, frames):
        fn = ca.Function("v", [prog.x], [expr])
        jac = np.array(ca.Function("j", [prog.x], [ca.jacobian(expr, prog.x)])(x))
        fd = central_jacobian(fn, x)
        assert np.abs(jac - fd).max() < 1e-6 * max(1.0, np.abs(jac).max()), np.abs(jac - fd).max()
    ho = prog.block("k2.handover(a,b,b1).grasp_at")
    jac = np.array(ca.Function("j", [prog.x], [ca.jacobian(prog.curved, prog.x)])(x))
    cols = prog.q_of(np.arange(x.size))[prog.layout.keyframe(2)].astype(int)
    rows = jac[ho.start:ho.start + ho.size][:, cols]
    assert np.abs(rows[:, :7]).max() > 0.05 and np.abs(rows[:, 9:16]).max() > 0.05  # both arms move it
