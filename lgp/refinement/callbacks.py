"""CasADi functions computed in Python (numpy) on casadi's buffers: a vector function with its
sparse Jacobian, and a sparse matrix function (for IPOPT's Hessian).

Python callbacks: keep these objects alive while any casadi expression uses them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np


def _vector(buffer: memoryview, size: int) -> np.ndarray:
    vector: np.ndarray = np.frombuffer(buffer, dtype=np.float64, count=size)
    return vector


class _Buffered(ca.Callback):
    """Dense vector inputs of `sizes`, one output; evaluated copy-free on casadi's buffers."""

    def __init__(self, name: str, sizes: tuple[int, ...], opts: Mapping[str, Any] | None = None) -> None:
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

    def eval_buffer(self, arg: tuple[memoryview, ...], res: tuple[memoryview, ...]) -> int:
        inputs = [_vector(a, n) for a, n in zip(arg, self.sizes)]
        np.frombuffer(res[0], dtype=np.float64)[:] = self.compute(*inputs)
        return 0

    def compute(self, *args: np.ndarray) -> np.ndarray:
        raise NotImplementedError


class VectorFunction(_Buffered):
    """``x (n) -> value(x) (m)`` with the Jacobian ``jacobian_nonzeros(x)``: the nonzeros of an
    m × n matrix of pattern ``sparsity()`` (asked for once, when casadi first needs it).

    Not named ``jacobian``: that is ca.Function's own method (which casadi calls), not a hook."""

    def __init__(self, name: str, n: int, m: int, value: Callable[[np.ndarray], np.ndarray],
                 jacobian_nonzeros: Callable[[np.ndarray], np.ndarray],
                 sparsity: Callable[[], ca.Sparsity]) -> None:
        self.m, self.value, self.sparsity = m, value, sparsity
        self.jacobian_nonzeros = jacobian_nonzeros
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

    def get_jacobian(self, name: str, inames: Sequence[str], onames: Sequence[str],
                     opts: Mapping[str, Any]) -> ca.Function:
        jacobian = _Jacobian(name, self, inames, onames, opts)
        self._jacobians.append(jacobian)
        return jacobian


class _Jacobian(_Buffered):
    """``(x, y) -> ∂y/∂x`` of a VectorFunction."""

    def __init__(self, name: str, parent: VectorFunction, inames: Sequence[str], onames: Sequence[str],
                 opts: Mapping[str, Any]) -> None:
        self.parent, self.names = parent, (list(inames), list(onames))
        super().__init__(name, (parent.sizes[0], parent.m), opts)

    def get_name_in(self, i: int) -> str:
        return self.names[0][i]

    def get_name_out(self, i: int) -> str:
        return self.names[1][i]

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.parent.sparsity()

    def compute(self, *args: np.ndarray) -> np.ndarray:
        return self.parent.jacobian_nonzeros(args[0])


class MatrixFunction(_Buffered):
    """``(x, λ) -> value(x, λ)``: the nonzeros of a matrix of pattern `sparsity` (no derivatives)."""

    def __init__(self, name: str, sizes: tuple[int, int],
                 value: Callable[[np.ndarray, np.ndarray], np.ndarray], sparsity: ca.Sparsity) -> None:
        self.value, self.sparsity = value, sparsity
        super().__init__(name, sizes)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.sparsity

    def compute(self, *args: np.ndarray) -> np.ndarray:
        return self.value(*args)
