"""CasADi functions computed in Python (numpy) on casadi's buffers: a vector function with its
sparse Jacobian, and a sparse matrix function (for IPOPT's Hessian).

Python callbacks: keep these objects alive while any casadi expression uses them.
"""

from __future__ import annotations

from collections.abc import Callable

import casadi as ca
import numpy as np


def _vector(buffer: object, size: int) -> np.ndarray:
    return np.frombuffer(buffer, dtype=np.float64, count=size)  # type: ignore[call-overload]


class _Buffered(ca.Callback):
    """Dense vector inputs of `sizes`, one output; evaluated copy-free on casadi's buffers."""

    def __init__(self, name: str, sizes: tuple[int, ...], opts: dict | None = None) -> None:
        ca.Callback.__init__(self)
        self.sizes = sizes
        self.construct(name, dict(opts or {}))

    def get_n_in(self) -> int:
        return len(self.sizes)

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.sizes[i], 1)

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        np.frombuffer(res[0], dtype=np.float64)[:] = self.compute(*[_vector(a, n) for a, n in zip(arg, self.sizes)])
        return 0

    def compute(self, *args: np.ndarray) -> np.ndarray:
        raise NotImplementedError


class VectorFunction(_Buffered):
    """``x (n) -> value(x) (m)`` with the Jacobian ``jacobian(x)``: the nonzeros of an m × n
    matrix of pattern ``sparsity()`` (asked for once, when casadi first needs it)."""

    def __init__(self, name: str, n: int, m: int, value: Callable[[np.ndarray], np.ndarray],
                 jacobian: Callable[[np.ndarray], np.ndarray], sparsity: Callable[[], ca.Sparsity]) -> None:
        self.m, self.value, self.jacobian, self.sparsity = m, value, jacobian, sparsity
        self._jacobians: list[_Jacobian] = []  # casadi does not own Python callbacks
        super().__init__(name, (n,))

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.m, 1)

    def compute(self, *args: np.ndarray) -> np.ndarray:
        return self.value(args[0])

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return True

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> ca.Sparsity:
        return self.sparsity()

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: list, onames: list, opts: dict) -> ca.Function:
        jacobian = _Jacobian(name, self, inames, onames, opts)
        self._jacobians.append(jacobian)
        return jacobian


class _Jacobian(_Buffered):
    """``(x, y) -> ∂y/∂x`` of a VectorFunction."""

    def __init__(self, name: str, parent: VectorFunction, inames: list, onames: list, opts: dict) -> None:
        self.parent, self.names = parent, (list(inames), list(onames))
        super().__init__(name, (parent.sizes[0], parent.m), opts)

    def get_name_in(self, i: int) -> str:
        return self.names[0][i]

    def get_name_out(self, i: int) -> str:
        return self.names[1][i]

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.parent.sparsity()

    def compute(self, *args: np.ndarray) -> np.ndarray:
        return self.parent.jacobian(args[0])


class MatrixFunction(_Buffered):
    """``(x, λ) -> value(x, λ)``: the nonzeros of a matrix of pattern `sparsity` (no derivatives)."""

    def __init__(self, name: str, sizes: tuple[int, int], value: Callable[[np.ndarray, np.ndarray], np.ndarray],
                 sparsity: ca.Sparsity) -> None:
        self.value, self.sparsity = value, sparsity
        super().__init__(name, sizes)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.sparsity

    def compute(self, *args: np.ndarray) -> np.ndarray:
        return self.value(*args)
