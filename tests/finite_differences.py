"""Central finite differences shared by the tests (importable: tests/ holds the root conftest)."""

from __future__ import annotations

import casadi as ca
import numpy as np


def central_jacobian(fn: ca.Function, x: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """d fn(x) / dx by central differences, one column per entry of x (fn: one output)."""
    cols = []
    for i in range(x.size):
        e = np.zeros(x.size)
        e[i] = h
        cols.append((np.array(fn(x + e)).ravel() - np.array(fn(x - e)).ravel()) / (2 * h))
    return np.stack(cols, axis=1)
