"""CasADi functions over `DistanceRows`: x -> d with its sparse analytic Jacobian, and
(x, λ) -> the upper triangle of Σ λ_m ∇²d_m (witnesses frozen), for IPOPT's Hessian.

Python callbacks: keep these objects alive while any casadi expression uses them.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from lgp.refinement.distance_rows import DistanceRows


def _vector(buffer: object, size: int) -> np.ndarray:
    return np.frombuffer(buffer, dtype=np.float64, count=size)  # type: ignore[call-overload]


class DistanceFunction(ca.Callback):
    """``x (nx) -> d (M)``: the signed distances of the rows [m]; its Jacobian is analytic."""

    def __init__(self, rows: DistanceRows, name: str = "distances") -> None:
        ca.Callback.__init__(self)
        self.rows = rows
        self._jacobians: list[_DistanceJacobian] = []
        self.construct(name, {})

    def get_n_in(self) -> int:
        return 1

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.rows.nx, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.rows.size, 1)

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        x = _vector(arg[0], self.rows.nx)
        np.frombuffer(res[0], dtype=np.float64)[:] = self.rows.distances(x)
        return 0

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return True

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> ca.Sparsity:
        return self.rows.jacobian_sparsity

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: list, onames: list, opts: dict) -> ca.Function:
        jacobian = _DistanceJacobian(name, self.rows, inames, onames, opts)
        self._jacobians.append(jacobian)
        return jacobian


class _DistanceJacobian(ca.Callback):
    """``(x, d) -> ∂d/∂x`` (M × nx, `DistanceRows.jacobian_sparsity`)."""

    def __init__(self, name: str, rows: DistanceRows, inames: list, onames: list, opts: dict) -> None:
        ca.Callback.__init__(self)
        self.rows, self.names = rows, (list(inames), list(onames))
        self.construct(name, dict(opts or {}))

    def get_n_in(self) -> int:
        return 2

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return self.names[0][i]

    def get_name_out(self, i: int) -> str:
        return self.names[1][i]

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.rows.nx, 1) if i == 0 else ca.Sparsity.dense(self.rows.size, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.rows.jacobian_sparsity

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        np.frombuffer(res[0], dtype=np.float64)[:] = self.rows.jacobian(_vector(arg[0], self.rows.nx))
        return 0


class CurvatureFunction(ca.Callback):
    """``(x, λ) -> triu(Σ λ_m ∇²d_m)`` (nx × nx, `DistanceRows.curvature_sparsity`)."""

    def __init__(self, rows: DistanceRows, name: str = "distance_curvature") -> None:
        ca.Callback.__init__(self)
        self.rows = rows
        self.construct(name, {})

    def get_n_in(self) -> int:
        return 2

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.rows.nx if i == 0 else self.rows.size, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.rows.curvature_sparsity

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        x, lam = _vector(arg[0], self.rows.nx), _vector(arg[1], self.rows.size)
        np.frombuffer(res[0], dtype=np.float64)[:] = self.rows.curvature(x, lam)
        return 0
