"""The named rows of a skeleton (grasps and placements at its keyframes, lgp.refinement.keyframes)
as SX functions of the keyframe values they depend on, z = Z[cols] with Z = (q_0, .., q_T):
the keyframe program and the path program of one skeleton share them, so their derivatives
(the costliest part of building a program) are built once."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.joint_frames import NumericFunction
from lgp.refinement.callbacks import VectorFunction
from lgp.resources import reserve

#: what the exact Hessian and the Jacobian of named rows take to build, in multiples of the rows'
#: own build (measured on panda_tower5's skeleton: rows 0.12-0.14 s, Hessian 0.19-0.33 s)
HESSIAN_COST, JACOBIAN_COST = 2.5, 1.0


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
    build_s: float = 0.0  # what building them took [s]: their derivatives take a multiple (HESSIAN_COST)
    _hessian: ca.Function | None = field(default=None, repr=False)
    _callback: VectorFunction | None = field(default=None, repr=False)

    @property
    def size(self) -> int:
        return int(self.rows.size1_out(0))

    def hessian(self) -> ca.Function:
        """(z, λ) -> ∇²_z (λ · c(z)), built on first use."""
        if self._hessian is None:
            reserve("the Hessian of the named rows", HESSIAN_COST * self.build_s)
            z, lam = ca.SX.sym("z", self.cols.size), ca.SX.sym("lam", self.size)
            self._hessian = ca.Function("h_rows", [z, lam], [ca.hessian(ca.dot(lam, self.rows(z)), z)[0]])
        return self._hessian

    def function(self) -> ca.Function:
        """z -> c as a callback with the Jacobian built once (an MX graph calling the SX
        function directly would have nlpsol derive its Jacobian anew for every program)."""
        if self._callback is None:
            reserve("the Jacobian of the named rows", JACOBIAN_COST * self.build_s)
            z = ca.SX.sym("z", self.cols.size)
            jac = ca.jacobian(self.rows(z), z)
            values = NumericFunction(self.rows)
            jacobian = NumericFunction(ca.Function("named_rows_jacobian", [z], [jac]))
            self._callback = VectorFunction("named_rows", self.cols.size, self.size, lambda v: values(v)[0],
                                            lambda v: jacobian(v)[0], jac.sparsity)
        return self._callback

    def x_cols(self, steps: int, nq: int) -> np.ndarray:
        """Indices in x of z, in a program with `steps` path steps per action."""
        if self.direct:
            return self.cols
        cols: np.ndarray = (self.cols // nq) * steps * nq + self.cols % nq
        return cols


def named_rows(x: ca.MX, rows: Any, lbg: np.ndarray, ubg: np.ndarray, blocks: list[Block],
               infeasible: list[str], direct: bool = False) -> NamedRows:
    """NamedRows of the MX rows of the keyframe values x (size (T+1)·nq), made SX on the
    variables they depend on; `direct`: x is a path program's own x (cols index it)."""
    t0 = time.perf_counter()
    xs = ca.SX.sym("x", x.shape[0])
    c = ca.Function("rows", [x], [rows]).expand()(xs)
    cols = np.unique(np.array(ca.jacobian_sparsity(c, xs).get_triplet()[1], dtype=int))
    z = ca.SX.sym("z", cols.size)
    full = ca.SX.zeros(x.shape[0])
    for k, col in enumerate(cols.tolist()):
        full[col] = z[k]
    c_z = ca.Function("rows", [xs], [c])(full)
    keep, lost = identities(c_z, z, lbg, ubg)
    if not keep.all():
        infeasible = infeasible + [f"{_block_of(blocks, i)}: {why}" for i, why in lost]
        c_z, lbg, ubg = c_z[np.flatnonzero(keep).tolist()], lbg[keep], ubg[keep]
        blocks = _reblocked(blocks, keep)
    return NamedRows(ca.Function("named_rows", [z], [c_z]), cols, lbg, ubg, blocks, infeasible, direct=direct,
                     build_s=time.perf_counter() - t0)


def no_rows() -> NamedRows:
    """NamedRows without a row (a program part whose keyframes are held fixed)."""
    z = ca.SX.sym("z", 0)
    return NamedRows(ca.Function("named_rows", [z], [ca.SX(0, 1)]), np.zeros(0, dtype=int), np.zeros(0),
                     np.zeros(0), [], [], direct=True)


#: random points at which a row's gradient must vanish to count as constant
IDENTITY_SAMPLES = 3


def identities(
    c: ca.SX, z: ca.SX, lbg: np.ndarray, ubg: np.ndarray
) -> tuple[np.ndarray, list[tuple[int, str]]]:
    """Rows that depend on z in form only (a planar arm's out-of-plane row: its gradient
    vanishes at every point, e.g. sin² + cos² − 1): which rows to keep, and for the constant
    ones outside their bounds, (row, why). IPOPT would count a constant equality as a degree of
    freedom taken (Not_Enough_Degrees_Of_Freedom)."""
    if c.shape[0] == 0 or z.shape[0] == 0:
        return np.ones(c.shape[0], dtype=bool), []
    fn = ca.Function("rows_and_jacobian", [z], [c, ca.jacobian(c, z)])
    rng = np.random.default_rng(0)
    samples = [fn(rng.uniform(-2.0, 2.0, z.shape[0])) for _ in range(IDENTITY_SAMPLES)]
    flat = np.logical_and.reduce([np.abs(np.array(ca.DM(j))).max(axis=1, initial=0.0) < 1e-10
                                  for _, j in samples])
    value = np.array(samples[0][0]).ravel()  # a constant row's value: any sample's
    lost = [(int(i), f"row is {value[i]:.4g} at every configuration, must be in [{lbg[i]:.4g}, {ubg[i]:.4g}]")
            for i in np.flatnonzero(flat & ((value < lbg - 1e-6) | (value > ubg + 1e-6)))]
    return ~flat, lost



def _block_of(blocks: list[Block], row: int) -> str:
    return next((b.name for b in blocks if b.start <= row < b.start + b.size), "row")


def _reblocked(blocks: list[Block], keep: np.ndarray) -> list[Block]:
    """The blocks of the rows kept, in order, without gaps."""
    out, start = [], 0
    for b in blocks:
        n = int(keep[b.start:b.start + b.size].sum())
        if n:
            out.append(Block(b.name, start, n))
            start += n
    return out
