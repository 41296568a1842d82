"""Poses as rows ``[x, y, z [m], qx, qy, qz, qw]`` (unit quaternion, scalar last), as in the result JSON."""

from __future__ import annotations

from typing import Any

import numpy as np

from lgp.viz.errors import VizError


def xyzquat_rows(poses: Any, what: str) -> np.ndarray:
    """``(T, 7)`` float array of `poses` with each quaternion normalised; `what` names it in errors."""
    rows = np.asarray(poses, dtype=float)
    if rows.ndim != 2 or rows.shape[1] != 7 or not np.all(np.isfinite(rows)):
        raise VizError(f"{what}: expected rows [x, y, z, qx, qy, qz, qw], got shape {rows.shape}")
    norms = np.linalg.norm(rows[:, 3:], axis=1)
    if np.any(norms < 1e-12):
        raise VizError(f"{what}: a quaternion is zero")
    out: np.ndarray = rows.copy()
    out[:, 3:] /= norms[:, None]
    return out


def xyzquat_matrix(pose: np.ndarray) -> np.ndarray:
    """Homogeneous 4x4 ``[[R, p], [0, 1]]`` of one unit-quaternion pose row."""
    x, y, z, w = pose[3:]
    rot = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = rot, pose[:3]
    return out


def is_constant(poses: np.ndarray, tol: float = 1e-9) -> bool:
    """True when every row of `poses` (T, 7) equals the first one (up to the quaternion's sign)."""
    dp = np.abs(poses[:, :3] - poses[0, :3]).max(initial=0.0)
    dots = np.abs(poses[:, 3:] @ poses[0, 3:])
    return bool(dp <= tol and np.all(dots >= 1.0 - tol))
