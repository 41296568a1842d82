"""The distance rows of a trajectory program, evaluated with Pinocchio and coal, with their
Jacobian and curvature in closed form (no CasADi graph through the kinematics).

Row m is the signed distance of two bodies at check point c_m. Each body is placed as

    P = A(q_c) · B(x),    q_c = (1 − α) q_i + α q_{i+1},

A the world placement of the robot joint carrying it (the identity off the robots) and B an
*offset*, a pose column: a constant (a link's geometry in its joint frame, an obstacle, an
object where it starts) or an expression of the keyframe values (a held object in the frame
of the joint carrying the gripper, a placed object's pose), see `Offsets`.

Gradient (envelope theorem, as in lgp.geometry.distance): with the unit normal n from a to b
and the witness points w fixed in their bodies (w = A u, u = B l),

    ∂d/∂x = n · (∂w_b/∂x − ∂w_a/∂x),
    ∂w/∂q_c,k = v_k + ω_k × w     (k a coordinate of A's support, lgp.geometry.joint_frames),
    ∂w/∂x |_B = R_A ∂u/∂x.

Curvature with n and l frozen (each distance linear in the poses of its bodies, the poses'
curvature kept: "linear distances"), for the weight ν = λ n on side b, −λ n on side a:

    ∂²(ν·w)/∂q_k ∂q_j = ν · (ω_k × ∂w/∂q_j)     for k ≤ j (k nearer the root), symmetric,
    ∂²(ν·w)/∂q_k ∂x_B = ν · (ω_k × R_A ∂u/∂x),
    ∂²(ν·w)/∂x_B²     = ∇²⟨V, B(x)⟩,  V = [vec(μ lᵀ); μ],  μ = R_Aᵀ ν.

(Exact for 1-dof joints. A continuous joint's (cos θ, sin θ) pair moves as the rotation by
θ = atan2(s, c), lgp.geometry.joint_frames, and the second derivative of θ is left out.)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.distance import Narrowphase
from lgp.geometry.joint_frames import NumericFunction
from lgp.geometry.world import World
from lgp.refinement.layout import Layout


def _add_grouped(out: np.ndarray, keys: np.ndarray, values: np.ndarray) -> None:
    """out[k] += Σ values[keys == k] (as np.add.at, without its per-element cost)."""
    order = np.argsort(keys, kind="stable")
    unique, starts = np.unique(keys[order], return_index=True)
    out[unique] += np.add.reduceat(values[order], starts, axis=0)


@dataclass(frozen=True)
class Placement:
    """Where a body is at check point `check`: on joint `joint` of `robot` (robot None: not on
    a robot), at offset column `offset` of the program's `Offsets`."""

    robot: str | None
    joint: int
    check: int
    offset: int


class Offsets:
    """The offsets B_k (12 × 1 pose columns) of a program: constants, or expressions of x.
    `cols` are the decision variables any of them depends on; derivatives are taken on those."""

    def __init__(self, x: ca.MX, columns: list[Any]) -> None:
        self.size = len(columns)
        table = ca.horzcat(*columns) if columns else ca.MX(12, 0)
        sp = ca.jacobian_sparsity(ca.vec(table), x)
        rows, cols = (np.array(v, dtype=int) for v in sp.get_triplet())
        self.cols = np.unique(cols)
        self.depends = np.zeros(self.size, dtype=bool)
        self.depends[np.unique(rows // 12)] = True
        position = {int(c): i for i, c in enumerate(self.cols)}
        self.cols_of = [sorted({position[int(c)] for r, c in zip(rows, cols) if r // 12 == k})
                        for k in range(self.size)]
        self._xs = ca.SX.sym("x", x.shape[0])
        self._table = ca.densify(ca.Function("offsets", [x], [table]).expand()(self._xs))
        if self.cols.size:
            sub = self._xs[self.cols.tolist()]
            jac = ca.densify(ca.jacobian(ca.vec(self._table), sub))
            self._values = NumericFunction(ca.Function("offsets", [self._xs], [self._table, jac]))
        else:
            constant = ca.Function("offsets", [self._xs], [self._table])(0)
            self._constant = np.array(constant).reshape(12, self.size)
        self._hessian: tuple[ca.Sparsity, NumericFunction] | None = None

    def values(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """(12, K) offset columns at x, and (K, 12, len(cols)) their derivatives in the
        variables `cols` (None if nothing depends on x)."""
        if not self.cols.size:
            return self._constant, None
        table, jac = self._values(x)
        jac = jac.reshape(self.cols.size, 12 * self.size).T.reshape(self.size, 12, self.cols.size)
        return table.reshape(self.size, 12).T, jac

    def expression(self, xs: ca.SX) -> ca.SX:
        """The (12, K) table as an expression of the symbol xs."""
        return ca.Function("offsets", [self._xs], [self._table])(xs)

    def _curvature_function(self) -> tuple[ca.Sparsity, NumericFunction]:
        """Built on first use (paths without curvature never need it)."""
        if self._hessian is None:
            weights = ca.SX.sym("v", 12, self.size)
            hess = ca.hessian(ca.dot(weights, self._table), self._xs[self.cols.tolist()])[0]
            fn = ca.Function("offsets_hess", [self._xs, weights], [ca.densify(hess)])
            self._hessian = (hess.sparsity(), NumericFunction(fn))
        return self._hessian

    @property
    def curvature_sparsity(self) -> ca.Sparsity:
        return self._curvature_function()[0]

    def curvature(self, x: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """∇²⟨V, B(x)⟩ (len(cols), len(cols)) on the variables `cols`, V (12, K)."""
        nb = self.cols.size
        hessian: np.ndarray = self._curvature_function()[1](x, weights)[0].reshape(nb, nb).T
        return hessian


@dataclass
class _State:
    """Everything the rows need at one x: per side the world placement of A and of P, the
    witness points, and per robot the joint states."""

    d: np.ndarray
    n: np.ndarray
    joints: dict[str, Any]
    ra: list[np.ndarray]  # per side (M, 3, 3): R_A
    w: list[np.ndarray]  # per side (M, 3): world witness points
    local: list[np.ndarray]  # per side (M, 3): witness l in the body's frame (P)
    jac_offsets: np.ndarray | None = None


class _Side:
    """Index arrays of one side (a or b) of every row."""

    def __init__(self, world: World, layout: Layout, placements: list[Placement],
                 used: dict[str, dict[int, int]], offsets: Offsets) -> None:
        checks = layout.check_points()
        self.robot_rows: dict[str, np.ndarray] = {}
        self.joint: dict[str, np.ndarray] = {}
        self.local_check: dict[str, np.ndarray] = {}
        for r in world.robots:
            rows = [m for m, p in enumerate(placements) if p.robot == r]
            self.robot_rows[r] = np.array(rows, dtype=int)
            self.joint[r] = np.array([placements[m].joint for m in rows], dtype=int)
            self.local_check[r] = np.array([used[r][placements[m].check] for m in rows], dtype=int)
        self.offset = np.array([p.offset for p in placements], dtype=int)
        self.check = np.array([p.check for p in placements], dtype=int)
        self.moving_rows = np.flatnonzero(offsets.depends[self.offset]) if offsets.size else \
            np.zeros(0, dtype=int)
        self.point = np.array([checks[p.check].index for p in placements], dtype=int)
        self.alpha = np.array([checks[p.check].alpha for p in placements])


class DistanceRows:
    """Signed distances [m] of M body pairs at their check points, as functions of x, with
    the Jacobian (sparse, `jacobian_sparsity`) and the frozen-witness curvature (upper
    triangle, `curvature_sparsity`). `cap` as in lgp.geometry.distance.PairDistances; `facing[m]`:
    pair m's facing box faces are smoothed (lgp.geometry.distance.facing_faces)."""

    def __init__(self, world: World, layout: Layout, sides: tuple[list[Placement], list[Placement]],
                 geoms: tuple[list[Any], list[Any]], offsets: Offsets, cap: float | None,
                 facing: list[bool] | None = None) -> None:
        self.world, self.layout, self.offsets = world, layout, offsets
        self.size = len(sides[0])
        self.nx = layout.points * world.nq
        self.narrowphase = Narrowphase(geoms[0], geoms[1], cap, facing)
        checks = layout.check_points()
        self.used: dict[str, dict[int, int]] = {}
        for r in world.robots:
            cs = sorted({p.check for side in sides for p in side if p.robot == r})
            self.used[r] = {c: k for k, c in enumerate(cs)}
        self._checks = {r: [checks[c] for c in cs] for r, cs in self.used.items()}
        self.sides = [_Side(world, layout, s, self.used, offsets) for s in sides]
        self._last: tuple[np.ndarray, _State] | None = None
        self._jac: tuple[ca.Sparsity, np.ndarray, list] | None = None
        self._hess: tuple[ca.Sparsity, np.ndarray, list] | None = None
        self._groups: dict[str, dict[tuple[int, int], int]] = {}  # per robot, its coupling blocks

    # ---- evaluation -------------------------------------------------------------------------
    def distances(self, x: np.ndarray) -> np.ndarray:
        """(M,) distances at x (capped)."""
        return self._state(x).d

    def _state(self, x: np.ndarray) -> _State:
        """Everything at x, kept for the derivatives at the same x."""
        last = self._last
        if last is not None and np.array_equal(last[0], x):
            return last[1]
        state = self._evaluate(np.asarray(x, dtype=float))
        self._last = (np.array(x, dtype=float), state)
        return state

    def _evaluate(self, x: np.ndarray) -> _State:
        q = x.reshape(self.layout.points, self.world.nq)
        joints = {}
        for r, cs in self._checks.items():
            if cs:
                i = np.array([c.index for c in cs])
                a = np.array([c.alpha for c in cs])[:, None]
                sl = self.world.q_slices[r]
                qc = (1 - a) * q[i, sl] + a * q[np.minimum(i + 1, self.layout.points - 1), sl]
                joints[r] = self.world.robots[r].joint_frames.evaluate(qc)
        table, jac_offsets = self.offsets.values(x)
        rb = table[:9].T.reshape(-1, 3, 3).transpose(0, 2, 1)
        pb = table[9:].T
        poses, ras = [], []
        for side in self.sides:
            ra = np.tile(np.eye(3), (self.size, 1, 1))
            pa = np.zeros((self.size, 3))
            for r, rows in side.robot_rows.items():
                if rows.size:
                    st = joints[r]
                    ra[rows] = st.R[side.local_check[r], side.joint[r]]
                    pa[rows] = st.p[side.local_check[r], side.joint[r]]
            rot = ra @ rb[side.offset]
            pos = np.einsum("mij,mj->mi", ra, pb[side.offset]) + pa
            poses.append((rot, pos))
            ras.append(ra)
        cols = [np.vstack([rot.transpose(0, 2, 1).reshape(-1, 9).T, pos.T]) for rot, pos in poses]
        wit = self.narrowphase.witnesses(np.ascontiguousarray(cols[0]), np.ascontiguousarray(cols[1]))
        ws = [wit.w_a, wit.w_b]
        local = [np.einsum("mji,mj->mi", rot, w - pos) for (rot, pos), w in zip(poses, ws)]
        return _State(wit.d, wit.n, joints, ras, ws, local, jac_offsets)

    # ---- first derivatives ------------------------------------------------------------------
    def _side_gradients(
        self, state: _State, s: int, weights: np.ndarray
    ) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """Per robot ∂(ν·w)/∂q_c (rows, nq_r) of the side's rows on it, and ∂(ν·w)/∂x_cols
        (moving rows, len(cols)) through the offsets, ν = weights (M, 3)."""
        side = self.sides[s]
        out = {}
        for r, rows in side.robot_rows.items():
            if rows.size:
                jv, jw = self._masked_jacobians(state, side, r)
                nu = weights[rows]
                turn = np.cross(state.w[s][rows], nu)
                out[r] = np.einsum("mkj,mk->mj", jv, nu) + np.einsum("mkj,mk->mj", jw, turn)
        moving = side.moving_rows
        grad_b = np.zeros((moving.size, self.offsets.cols.size))
        if moving.size:
            coef = self._offset_weights(state, s, weights, moving)
            jac_offsets = state.jac_offsets[side.offset[moving]]  # type: ignore[index]
            grad_b = np.einsum("mk,mkb->mb", coef, jac_offsets)
        return out, grad_b

    def _masked_jacobians(self, state: _State, side: _Side, r: str) -> tuple[np.ndarray, np.ndarray]:
        st, lc, jt = state.joints[r], side.local_check[r], side.joint[r]
        mask = self.world.robots[r].joint_frames.support[jt][:, None, :]
        return st.jv[lc] * mask, st.jw[lc] * mask

    def _offset_weights(self, state: _State, s: int, weights: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """(rows, 12) V rows [vec(μ lᵀ); μ] with μ = R_Aᵀ ν: ν·w = ⟨V, B⟩ + const in B."""
        mu = np.einsum("mji,mj->mi", state.ra[s][rows], weights[rows])
        l = state.local[s][rows]
        return np.hstack([l[:, 0:1] * mu, l[:, 1:2] * mu, l[:, 2:3] * mu, mu])

    @property
    def jacobian_sparsity(self) -> ca.Sparsity:
        if self._jac is None:
            self._jac = self._jacobian_pattern()
        return self._jac[0]

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        """Nonzeros of ∂d/∂x in `jacobian_sparsity` order."""
        sp = self.jacobian_sparsity
        _, mapping, entries = self._jac  # type: ignore[misc]
        state = self._state(x)
        values = []
        for s, sign in ((0, -1.0), (1, 1.0)):
            grads, grad_b = self._side_gradients(state, s, sign * state.n)
            for kind, r, pos, col, coef in entries[s]:
                values.append((grads[r] if kind == "q" else grad_b)[pos, col] * coef)
        weights = np.concatenate(values) if values else np.zeros(0)
        return np.bincount(mapping, weights=weights, minlength=sp.nnz())

    def _jacobian_pattern(self) -> tuple[ca.Sparsity, np.ndarray, list]:
        """The structural nonzeros of ∂d/∂x, and per side the gather (kind, robot, row
        positions, columns, coefficients) that produces their values in triplet order."""
        rows_all, cols_all, entries = [], [], []
        nq = self.world.nq
        for side in self.sides:
            side_entries: list[tuple[str, str | None, np.ndarray, np.ndarray, np.ndarray]] = []
            for r, rows in side.robot_rows.items():
                if not rows.size:
                    continue
                sl = self.world.q_slices[r]
                support = self.world.robots[r].joint_frames.support[side.joint[r]]
                pos, dof = np.nonzero(support)
                for shift, coef in ((0, 1 - side.alpha[rows][pos]), (1, side.alpha[rows][pos])):
                    keep = coef > 0
                    m = rows[pos[keep]]
                    rows_all.append(m)
                    cols_all.append((side.point[m] + shift) * nq + sl.start + dof[keep])
                    side_entries.append(("q", r, pos[keep], dof[keep], coef[keep]))
            pos_list, col_list = [], []
            for p, m in enumerate(side.moving_rows):
                cs = self.offsets.cols_of[side.offset[m]]
                pos_list += [p] * len(cs)
                col_list += cs
            if pos_list:
                pos_b, col_b = np.array(pos_list), np.array(col_list)
                rows_all.append(side.moving_rows[pos_b])
                cols_all.append(self.offsets.cols[col_b])
                side_entries.append(("b", None, pos_b, col_b, np.ones(pos_b.size)))
            entries.append(side_entries)
        rows_cat = np.concatenate(rows_all).astype(int) if rows_all else np.zeros(0, dtype=int)
        cols_cat = np.concatenate(cols_all).astype(int) if cols_all else np.zeros(0, dtype=int)
        sp, mapping = ca.Sparsity.triplet(self.size, self.nx, rows_cat.tolist(), cols_cat.tolist(), True)
        return sp, np.array(mapping, dtype=int), entries

    # ---- curvature --------------------------------------------------------------------------
    @property
    def curvature_sparsity(self) -> ca.Sparsity:
        if self._hess is None:
            self._hess = self._curvature_pattern()
        return self._hess[0]

    def curvature(self, x: np.ndarray, lam: np.ndarray) -> np.ndarray:
        """Nonzeros (upper triangle, `curvature_sparsity` order) of Σ_m λ_m ∇²d_m with the
        witnesses frozen at x."""
        sp = self.curvature_sparsity
        _, mapping, parts = self._hess  # type: ignore[misc]
        state = self._state(x)
        blocks = self._curvature_blocks(x, state, np.asarray(lam, dtype=float).ravel())
        values = [blocks[key].reshape(-1)[flat] * coef for key, flat, coef in parts]
        weights = np.concatenate(values) if values else np.zeros(0)
        return np.bincount(mapping, weights=weights, minlength=sp.nnz())

    def _curvature_blocks(self, x: np.ndarray, state: _State, lam: np.ndarray) -> dict[Any, np.ndarray]:
        """Per robot: Σ over rows at each used check point of the (nq_r, nq_r) joint curvature
        and of the (nq_r, K, len(cols)) joint–offset coupling; the offsets' own curvature."""
        blocks: dict[Any, np.ndarray] = {}
        table_w = np.zeros((12, self.offsets.size))
        for s, sign in ((0, -1.0), (1, 1.0)):
            side, nu = self.sides[s], sign * lam[:, None] * state.n
            for r, rows in side.robot_rows.items():
                if not rows.size:
                    continue
                self._joint_curvature(state, s, r, nu, blocks)
            if side.moving_rows.size:
                coef = self._offset_weights(state, s, nu, side.moving_rows)
                np.add.at(table_w.T, side.offset[side.moving_rows], coef)
        if self.offsets.cols.size:
            blocks["bb"] = self.offsets.curvature(x, table_w)
        return blocks

    def _joint_curvature(self, state: _State, s: int, r: str, nu: np.ndarray, blocks: dict) -> None:
        side = self.sides[s]
        rows = side.robot_rows[r]
        jv, jw = self._masked_jacobians(state, side, r)
        omega = jw.transpose(0, 2, 1)  # (rows, nq, 3)
        point = jv.transpose(0, 2, 1) + np.cross(omega, state.w[s][rows][:, None, :])
        nu_x_omega = np.cross(nu[rows][:, None, :], omega)
        m = nu_x_omega @ point.transpose(0, 2, 1)
        upper = np.triu(m)
        h = upper + upper.transpose(0, 2, 1) - np.einsum("mii->mi", m)[:, :, None] * np.eye(m.shape[1])
        key = ("qq", r)
        if key not in blocks:
            blocks[key] = np.zeros((len(self.used[r]), m.shape[1], m.shape[1]))
        _add_grouped(blocks[key], side.local_check[r], h)
        on_robot = np.isin(side.moving_rows, rows)
        moving = side.moving_rows[on_robot]
        if moving.size and state.jac_offsets is not None:
            where = np.searchsorted(rows, moving)
            jac = state.jac_offsets[side.offset[moving]].reshape(moving.size, 4, 3, -1)
            l1 = np.hstack([state.local[s][moving], np.ones((moving.size, 1))])
            du = np.einsum("mj,mjab->mab", l1, jac)
            coupling = nu_x_omega[where] @ (state.ra[s][moving] @ du)
            groups = self._groups[r]
            key = ("qb", r)
            if key not in blocks:
                blocks[key] = np.zeros((len(set(groups.values())), m.shape[1], self.offsets.cols.size))
            g = np.array([groups[(int(u), int(k))]
                          for u, k in zip(side.local_check[r][where], side.offset[moving])])
            _add_grouped(blocks[key], g, coupling)

    def _curvature_pattern(self) -> tuple[ca.Sparsity, np.ndarray, list]:
        """Upper-triangle pattern of the curvature and the gathers that fill it."""
        nq, rows_all, cols_all, parts = self.world.nq, [], [], []

        def add(key: Any, flat: np.ndarray, rho: np.ndarray, kappa: np.ndarray, coef: np.ndarray) -> None:
            lo, hi = np.minimum(rho, kappa), np.maximum(rho, kappa)
            rows_all.append(lo)
            cols_all.append(hi)
            parts.append((key, flat, coef))

        for r, used in self.used.items():
            if not used:
                continue
            sl, n_r = self.world.q_slices[r], self.world.robots[r].nq
            grid = np.meshgrid(np.arange(n_r), np.arange(n_r), indexing="ij")
            a, b = grid[0].ravel(), grid[1].ravel()
            for u, check in enumerate(self._checks[r]):
                base = u * n_r * n_r + a * n_r + b
                for si, ci in self._shares(check):
                    for sj, cj in self._shares(check):
                        rho = (check.index + si) * nq + sl.start + a
                        kappa = (check.index + sj) * nq + sl.start + b
                        keep = rho <= kappa
                        add(("qq", r), base[keep], rho[keep], kappa[keep], np.full(keep.sum(), ci * cj))
            self._coupling_pattern(r, add)
        if self.offsets.cols.size:
            sp = self.offsets.curvature_sparsity
            i, j = (np.array(v, dtype=int) for v in sp.get_triplet())
            keep = i <= j
            nb = self.offsets.cols.size
            add("bb", i[keep] * nb + j[keep], self.offsets.cols[i[keep]], self.offsets.cols[j[keep]],
                np.ones(keep.sum()))
        rows_cat = np.concatenate(rows_all).astype(int) if rows_all else np.zeros(0, dtype=int)
        cols_cat = np.concatenate(cols_all).astype(int) if cols_all else np.zeros(0, dtype=int)
        sp, mapping = ca.Sparsity.triplet(self.nx, self.nx, rows_cat.tolist(), cols_cat.tolist(), True)
        return sp, np.array(mapping, dtype=int), parts

    def _coupling_pattern(self, r: str, add: Any) -> None:
        """Joint–offset coupling entries of robot r: wherever a moving offset rides on it."""
        pairs = set()
        for side in self.sides:
            rows = side.robot_rows[r]
            for m in np.intersect1d(side.moving_rows, rows):
                pairs.add((self.used[r][int(side.check[m])], int(side.offset[m])))
        self._groups[r] = {pair: g for g, pair in enumerate(sorted(pairs))}  # (check, offset) -> block
        sl, n_r, nq = self.world.q_slices[r], self.world.robots[r].nq, self.world.nq
        nb = self.offsets.cols.size
        for (u, k), g in self._groups[r].items():
            check = self._checks[r][u]
            cs = np.array(self.offsets.cols_of[k], dtype=int)
            a, b = np.meshgrid(np.arange(n_r), cs, indexing="ij")
            a, b = a.ravel(), b.ravel()
            flat = (g * n_r + a) * nb + b
            for si, ci in self._shares(check):
                rho = (check.index + si) * nq + sl.start + a
                kappa = self.offsets.cols[b]
                # both (ρ, κ) and (κ, ρ) of the full matrix land on one upper entry: twice on the diagonal
                add(("qb", r), flat, rho, kappa, np.where(rho == kappa, 2.0, 1.0) * ci)

    @staticmethod
    def _shares(check: Any) -> list[tuple[int, float]]:
        """(point offset, weight) of the path points a check point interpolates."""
        return [(0, 1.0)] if check.alpha == 0.0 else [(0, 1 - check.alpha), (1, check.alpha)]
