"""The smoothed distance of two boxes whose faces face each other (lgp.geometry.distance.facing_faces):
its value lies between the exact (coal's) distance and that plus FACING_TAU·log 4, equals it when
the faces are parallel, does not depend on which box is first, and its gradient from the weighted
witnesses is the derivative of that value (central differences in the turn about an axis in the
faces' plane, where the exact distance has its kink, and in translation)."""

from __future__ import annotations

import coal
import numpy as np
import pytest

from lgp.geometry.distance import FACING, FACING_TAU, Narrowphase, signed_distance

LIP = coal.Box(0.01, 0.36, 0.03)
BOX = coal.Box(0.05, 0.05, 0.05)


def _rz(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _column(r: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.concatenate([r.ravel(order="F"), p])[:, None]


def _smoothed(yaw: float, x: float = 0.04, facing: bool = True) -> tuple[float, np.ndarray]:
    """(d, ∂d/∂P_box) of the 5 cm box at x, turned by yaw about z, against the lip at the origin."""
    phase = Narrowphase([LIP], [BOX], None, [facing])
    d, _, grad_b = phase.evaluate(_column(np.eye(3), np.zeros(3)), _column(_rz(yaw), np.array([x, 0.0, 0.0])))
    return float(d[0]), grad_b[0]


@pytest.mark.parametrize("yaw", [0.0, 0.01, -0.03, 0.08])
def test_the_smoothed_distance_lies_just_above_the_exact_one(yaw: float) -> None:
    exact = signed_distance(LIP, (np.eye(3), np.zeros(3)), BOX, (_rz(yaw), np.array([0.04, 0.0, 0.0]))).d
    d, _ = _smoothed(yaw)
    assert exact - 1e-9 <= d <= exact + FACING_TAU * np.log(4) + 1e-9
    if yaw == 0.0:
        assert d == pytest.approx(exact, abs=1e-9)


def test_outside_the_cone_and_when_not_asked_it_is_coal_s() -> None:
    for yaw, facing in ((FACING * 1.5, True), (0.03, False)):
        exact = signed_distance(LIP, (np.eye(3), np.zeros(3)), BOX, (_rz(yaw), np.array([0.04, 0.0, 0.0]))).d
        assert _smoothed(yaw, facing=facing)[0] == pytest.approx(exact, abs=1e-9)


def test_the_order_of_the_boxes_does_not_matter() -> None:
    r, p = _rz(0.02), np.array([0.04, 0.0, 0.0])
    phase_ab = Narrowphase([LIP], [BOX], None, [True])
    phase_ba = Narrowphase([BOX], [LIP], None, [True])
    d_ab = phase_ab.evaluate(_column(np.eye(3), np.zeros(3)), _column(r, p))[0]
    d_ba = phase_ba.evaluate(_column(r, p), _column(np.eye(3), np.zeros(3)))[0]
    assert float(d_ab[0]) == pytest.approx(float(d_ba[0]), abs=1e-12)


@pytest.mark.parametrize("yaw", [0.0, 0.004, -0.02, 0.06])
def test_the_gradient_is_the_derivative_of_the_smoothed_value(yaw: float) -> None:
    """In the turn about z (the kink of the exact distance at yaw 0) and along x."""
    h = 1e-6
    _, grad = _smoothed(yaw)
    d_rot = grad[:9].reshape(3, 3, order="F")  # ∂d/∂R of the box
    turn = np.sum(d_rot * (_rz(yaw + h) - _rz(yaw - h)) / (2 * h))
    fd_turn = (_smoothed(yaw + h)[0] - _smoothed(yaw - h)[0]) / (2 * h)
    assert turn == pytest.approx(fd_turn, abs=1e-6)
    fd_x = (_smoothed(yaw, 0.04 + h)[0] - _smoothed(yaw, 0.04 - h)[0]) / (2 * h)
    assert grad[9] == pytest.approx(fd_x, abs=1e-6)


def test_no_kink_at_facing() -> None:
    """The exact distance's derivative in the turn jumps by ~0.05 m/rad across yaw 0 (the half
    width of the box, on either side); the smoothed one does not."""
    h = 1e-4
    left = (_smoothed(0.0)[0] - _smoothed(-h)[0]) / h
    right = (_smoothed(h)[0] - _smoothed(0.0)[0]) / h
    assert abs(right - left) < 5e-3
    exact = [signed_distance(LIP, (np.eye(3), np.zeros(3)), BOX, (_rz(t), np.array([0.04, 0.0, 0.0]))).d
             for t in (-h, 0.0, h)]
    assert abs((exact[2] - exact[1]) / h - (exact[1] - exact[0]) / h) > 0.04
