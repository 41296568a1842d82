"""The named rows of a skeleton (grasps and placements at its keyframes, lgp.refinement.keyframes)
as SX functions of the keyframe values they depend on, z = Z[cols] with Z = (q_0, .., q_T):
the keyframe program and the path program of one skeleton share them, so their derivatives
(the costliest part of building a program) are built once."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.joint_frames import NumericFunction
from lgp.refinement.callbacks import VectorFunction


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
    direct: bool = False  # cols index a path program's x, not the keyframe values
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
            z = ca.SX.sym("z", self.cols.size)
            jac = ca.jacobian(self.rows(z), z)
            values, jacobian = NumericFunction(self.rows), NumericFunction(ca.Function("named_rows_jacobian", [z], [jac]))
            self._callback = VectorFunction("named_rows", self.cols.size, self.size, lambda v: values(v)[0],
                                            lambda v: jacobian(v)[0], jac.sparsity)
        return self._callback

    def x_cols(self, steps: int, nq: int) -> np.ndarray:
        """Indices in x of z, in a program with `steps` path steps per action."""
        if self.direct:
            return self.cols
        return (self.cols // nq) * steps * nq + self.cols % nq


def named_rows(x: ca.MX, rows: Any, lbg: np.ndarray, ubg: np.ndarray, blocks: list[Block],
               infeasible: list[str], direct: bool = False) -> NamedRows:
    """NamedRows of the MX rows of the keyframe values x (size (T+1)·nq), made SX on the
    variables they depend on; `direct`: x is a path program's own x (cols index it)."""
    xs = ca.SX.sym("x", x.shape[0])
    c = ca.Function("rows", [x], [rows]).expand()(xs)
    cols = np.unique(np.array(ca.jacobian_sparsity(c, xs).get_triplet()[1], dtype=int))
    z = ca.SX.sym("z", cols.size)
    full = ca.SX.zeros(x.shape[0])
    for k, col in enumerate(cols.tolist()):
        full[col] = z[k]
    c_z = ca.Function("rows", [xs], [c])(full)
    return NamedRows(ca.Function("named_rows", [z], [c_z]), cols, lbg, ubg, blocks, infeasible, direct=direct)

