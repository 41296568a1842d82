"""The named rows of a skeleton (grasps and placements at its keyframes, lgp.refinement.keyframes)
as SX functions of the keyframe values they depend on, z = Z[cols] with Z = (q_0, .., q_T):
the keyframe program and the path program of one skeleton share them, so their derivatives
(the costliest part of building a program) are built once."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np


@dataclass
class Block:
    """Rows `start .. start+size` of g are the constraint block `name`."""

    name: str
    start: int
    size: int


@dataclass
class NamedRows:
    """c(z) with bounds lbg ≤ c ≤ ubg, its blocks, and the messages of rows no variable can
    change that fail (`infeasible`). `cols` index Z.ravel() (keyframe-major, nq per keyframe)."""

    rows: ca.Function
    cols: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    blocks: list[Block]
    infeasible: list[str]
    _hessian: ca.Function | None = field(default=None, repr=False)
    _callback: Any = field(default=None, repr=False)

    @property
    def size(self) -> int:
        return int(self.rows.size1_out(0))

    def hessian(self) -> ca.Function:
        """(z, λ) -> ∇²_z (λ · c(z)), built on first use."""
        if self._hessian is None:
            z, lam = ca.SX.sym("z", self.cols.size), ca.SX.sym("lam", self.size)
            self._hessian = ca.Function("h_rows", [z, lam], [ca.hessian(ca.dot(lam, self.rows(z)), z)[0]])
        return self._hessian

    def function(self) -> ca.Function:
        """z -> c as a callback with the Jacobian built once (an MX graph calling the SX
        function directly would have nlpsol derive its Jacobian anew for every program)."""
        if self._callback is None:
            self._callback = _RowsFunction(self.rows)
        return self._callback

    def x_cols(self, steps: int, nq: int) -> np.ndarray:
        """Indices in x of z, in a program with `steps` path steps per action."""
        return (self.cols // nq) * steps * nq + self.cols % nq


def named_rows(x: ca.MX, rows: Any, lbg: np.ndarray, ubg: np.ndarray, blocks: list[Block],
               infeasible: list[str]) -> NamedRows:
    """NamedRows of the MX rows of the keyframe values x (size (T+1)·nq), made SX on the
    variables they depend on."""
    xs = ca.SX.sym("x", x.shape[0])
    c = ca.Function("rows", [x], [rows]).expand()(xs)
    cols = np.unique(np.array(ca.jacobian_sparsity(c, xs).get_triplet()[1], dtype=int))
    z = ca.SX.sym("z", cols.size)
    full = ca.SX.zeros(x.shape[0])
    for k, col in enumerate(cols.tolist()):
        full[col] = z[k]
    c_z = ca.Function("rows", [xs], [c])(full)
    return NamedRows(ca.Function("named_rows", [z], [c_z]), cols, lbg, ubg, blocks, infeasible)


class _RowsFunction(ca.Callback):
    """``z -> c`` evaluated on numpy buffers, with its sparse Jacobian (`_RowsJacobian`)."""

    def __init__(self, rows: ca.Function) -> None:
        from lgp.geometry.joint_frames import NumericFunction

        ca.Callback.__init__(self)
        z = ca.SX.sym("z", rows.size1_in(0))
        jac = ca.jacobian(rows(z), z)
        self.sparsity = jac.sparsity()
        self.values = NumericFunction(rows)
        self.jac = NumericFunction(ca.Function("named_rows_jac", [z], [jac]))
        self._jacobians: list[Any] = []
        self.construct("named_rows", {})

    def get_n_in(self) -> int:
        return 1

    def get_n_out(self) -> int:
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.sparsity.size2(), 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.sparsity.size1(), 1)

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        z = np.frombuffer(arg[0], dtype=np.float64, count=self.sparsity.size2())
        np.frombuffer(res[0], dtype=np.float64)[:] = self.values(z)[0]
        return 0

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return True

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> ca.Sparsity:
        return self.sparsity

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: list, onames: list, opts: dict) -> ca.Function:
        jacobian = _RowsJacobian(name, self, inames, onames, opts)
        self._jacobians.append(jacobian)
        return jacobian


class _RowsJacobian(ca.Callback):
    """``(z, c) -> ∂c/∂z`` (sparse)."""

    def __init__(self, name: str, parent: _RowsFunction, inames: list, onames: list, opts: dict) -> None:
        ca.Callback.__init__(self)
        self.parent, self.names = parent, (list(inames), list(onames))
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
        sp = self.parent.sparsity
        return ca.Sparsity.dense(sp.size2() if i == 0 else sp.size1(), 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.parent.sparsity

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        z = np.frombuffer(arg[0], dtype=np.float64, count=self.parent.sparsity.size2())
        np.frombuffer(res[0], dtype=np.float64)[:] = self.parent.jac(z)[0]
        return 0
