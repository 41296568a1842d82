"""Signed distances between convex coal geometries, with analytic gradients, batched for CasADi.

Conventions (coal's, checked in the tests): for geometries a and b with world witness points
``w_a``, ``w_b`` and unit normal ``n`` pointing from a to b,

    w_b - w_a = d n,     d > 0 apart, d < 0 penetrating (d = -penetration depth) [m].

Gradient (envelope theorem: the witness points are optimal, so only their explicit pose
dependence counts).  With ``w = R l + p`` (l the witness point in the geometry's frame):

    ∂d/∂p_a = -n,   ∂d/∂p_b = n,   ∂d/∂R_a[i, j] = -n_i l_a[j],   ∂d/∂R_b[i, j] = n_i l_b[j].

A pose is the 12-vector ``[vec(R) column-major (9); p (3) [m]]`` (see :mod:`lgp.geometry.pose`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import coal
import numpy as np

from lgp.errors import LgpError

GJK_TOLERANCE = 1e-9
"""GJK and EPA tolerance [m]: coarser tolerances make distances noisy at 1e-7."""

CURVED_GJK_TOLERANCE = 1e-12
"""GJK/EPA tolerance [m] for pairs with a cylinder, cone or ellipsoid.  GJK converges on those
only asymptotically and the witness points (so the gradient) are accurate to ~sqrt(tolerance):
4e-5 at 1e-9, ~1e-6 at 1e-12.  Spheres and capsules are exact (coal treats them as inflated
points/segments), as are boxes and convex polytopes."""

EPA_FALLBACK_TOLERANCES = (1e-6, 1e-4)
"""EPA tolerances [m] retried, in order, when EPA fails: coal then returns -DBL_MAX, which
happens for a few percent of penetrating pairs with a cylinder at tight tolerances."""

_CURVED = (coal.Cylinder, coal.Cone, coal.Ellipsoid)
_FAILED = 1e100  # |d| beyond this is coal's failure value (-DBL_MAX), not a distance


@dataclass(frozen=True)
class Witnesses:
    """Per pair m: signed distance ``d[m]`` [m], world witness points ``w_a[m]``, ``w_b[m]``
    (3,) and unit normal ``n[m]`` (3,) from a to b (zero where the distance is capped)."""

    d: np.ndarray
    w_a: np.ndarray
    w_b: np.ndarray
    n: np.ndarray


@dataclass(frozen=True)
class DistanceSample:
    """Signed distance ``d`` [m], world witness points ``p_a``, ``p_b`` (3,) [m], unit normal
    ``n`` (3,) from a to b, with ``p_b - p_a = d n``."""

    d: float
    p_a: np.ndarray
    p_b: np.ndarray
    n: np.ndarray


def distance_request(
    tolerance: float = GJK_TOLERANCE, epa_tolerance: float | None = None
) -> coal.DistanceRequest:
    """A signed-distance request with the given GJK and EPA tolerances [m]."""
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    req.gjk_tolerance = tolerance
    req.epa_tolerance = tolerance if epa_tolerance is None else epa_tolerance
    return req


def request_chain(
    geom_a: coal.CollisionGeometry, geom_b: coal.CollisionGeometry
) -> tuple[coal.DistanceRequest, ...]:
    """Requests to try in order for a pair: the tight one, then looser EPA fallbacks."""
    curved = isinstance(geom_a, _CURVED) or isinstance(geom_b, _CURVED)
    tolerance = CURVED_GJK_TOLERANCE if curved else GJK_TOLERANCE
    return (distance_request(tolerance),) + tuple(
        distance_request(tolerance, e) for e in EPA_FALLBACK_TOLERANCES
    )


def _coal_distance(
    solver: coal.ComputeDistance,
    t1: coal.Transform3s,
    t2: coal.Transform3s,
    requests: tuple[coal.DistanceRequest, ...],
    res: coal.DistanceResult,
    pair: int = 0,
) -> float:
    """coal's signed distance [m] of pair ``pair``, retrying the fallback requests while EPA fails."""
    for req in requests:
        res.clear()  # GJK/EPA pairs keep the min over calls unless cleared
        d = float(solver(t1, t2, req, res))
        if abs(d) < _FAILED:
            return d
    raise LgpError(f"signed distance: coal failed on pair {pair} at every tolerance (last value {d})")


def _shared_chains(geoms_a: list, geoms_b: list) -> list[tuple[coal.DistanceRequest, ...]]:
    """The request chain of every pair; pairs of the same tolerance class share one."""
    shared: dict[bool, tuple[coal.DistanceRequest, ...]] = {}
    chains = []
    for a, b in zip(geoms_a, geoms_b):
        curved = isinstance(a, _CURVED) or isinstance(b, _CURVED)
        if curved not in shared:
            shared[curved] = request_chain(a, b)
        chains.append(shared[curved])
    return chains


def _transform(r: np.ndarray, p: np.ndarray) -> coal.Transform3s:
    """coal transform of a pose (R 3x3, p 3)."""
    return coal.Transform3s(np.ascontiguousarray(r, dtype=float), np.asarray(p, dtype=float).reshape(3))


class PairDistance:
    """Signed distance of one pair of convex geometries at world poses ``(R, p)`` (numpy), its
    coal solver, requests and result kept between calls."""

    def __init__(self, geom_a: coal.CollisionGeometry, geom_b: coal.CollisionGeometry) -> None:
        self.geoms = (geom_a, geom_b)  # keep the geometries alive for coal
        self.solver = coal.ComputeDistance(geom_a, geom_b)
        self.chain = request_chain(geom_a, geom_b)
        self.result = coal.DistanceResult()

    def distance(self, pose_a: tuple[np.ndarray, np.ndarray], pose_b: tuple[np.ndarray, np.ndarray]) -> float:
        """The signed distance [m] alone."""
        t1, t2 = _transform(*pose_a), _transform(*pose_b)
        return float(_coal_distance(self.solver, t1, t2, self.chain, self.result))

    def __call__(
        self, pose_a: tuple[np.ndarray, np.ndarray], pose_b: tuple[np.ndarray, np.ndarray]
    ) -> DistanceSample:
        """The signed distance with its witness points and normal."""
        d, res = self.distance(pose_a, pose_b), self.result
        witness_a, witness_b = np.array(res.getNearestPoint1()), np.array(res.getNearestPoint2())
        return DistanceSample(d, witness_a, witness_b, np.array(res.normal))


def signed_distance(
    geom_a: coal.CollisionGeometry,
    pose_a: tuple[np.ndarray, np.ndarray],
    geom_b: coal.CollisionGeometry,
    pose_b: tuple[np.ndarray, np.ndarray],
) -> DistanceSample:
    """Signed distance between two convex geometries at world poses ``(R, p)`` (numpy)."""
    return PairDistance(geom_a, geom_b)(pose_a, pose_b)


def _rotations(columns: np.ndarray) -> np.ndarray:
    """(M, 3, 3) C-contiguous rotations from a (12, M) pose array (vec(R) column-major)."""
    rotations: np.ndarray = np.ascontiguousarray(columns[:9].T.reshape(-1, 3, 3).transpose(0, 2, 1))
    return rotations


def _vec_outer(n: np.ndarray, l: np.ndarray) -> np.ndarray:
    """(M, 9) rows ``vec(n_m l_m^T)`` column-major: entry ``i + 3 j`` is ``n_i l_j``."""
    rows: np.ndarray = np.einsum("mi,mj->mji", n, l).reshape(-1, 9)
    return rows


class Narrowphase:
    """Batched signed distances of M pairs at pose arrays Pa, Pb (12, M): the witnesses
    (d, w_a, w_b, n) and the gradients in the poses; caches the last evaluation."""

    def __init__(
        self,
        geoms_a: Sequence[coal.CollisionGeometry],
        geoms_b: Sequence[coal.CollisionGeometry],
        cap: float | None,
        facing: Sequence[bool] | None = None,
    ) -> None:
        self.geoms = (list(geoms_a), list(geoms_b))  # keep the geometries alive for coal
        self.cap = cap
        shared: dict[tuple[int, int], coal.ComputeDistance] = {}  # one solver per pair of geometries
        for a, b in zip(*self.geoms):
            if (id(a), id(b)) not in shared:
                shared[(id(a), id(b))] = coal.ComputeDistance(a, b)
        self.solvers = [shared[(id(a), id(b))] for a, b in zip(*self.geoms)]
        self.requests = _shared_chains(*self.geoms)
        #: per pair, both boxes' half sides (2, 3) if the pair's facing faces are smoothed (both
        #: boxes, and `facing` asks for it: facing_faces), else None
        facing = facing if facing is not None else [False] * len(self.solvers)
        self.boxes = [np.array([a.halfSide, b.halfSide], dtype=float)
                      if f and isinstance(a, coal.Box) and isinstance(b, coal.Box) else None
                      for a, b, f in zip(*self.geoms, facing)]
        self.bounds = (self._bounding_spheres(self.geoms[0]), self._bounding_spheres(self.geoms[1]))
        self.result = coal.DistanceResult()
        self.transforms = (coal.Transform3s(), coal.Transform3s())
        self._last: tuple[np.ndarray, np.ndarray, Witnesses] | None = None
        self.calls = 0

    @staticmethod
    def _bounding_spheres(geoms: list[coal.CollisionGeometry]) -> tuple[np.ndarray, np.ndarray]:
        """Local centres (M, 3) and radii (M,) [m] of spheres bounding each geometry."""
        unique = {id(g): g for g in geoms}
        spheres = {}
        for key, g in unique.items():
            g.computeLocalAABB()
            spheres[key] = (np.array(g.aabb_center, dtype=float), float(g.aabb_radius))
        centres = np.array([spheres[id(g)][0] for g in geoms]).reshape(-1, 3)
        return centres, np.array([spheres[id(g)][1] for g in geoms])

    def witnesses(self, pa: np.ndarray, pb: np.ndarray) -> Witnesses:
        """Distances and world witness points of every pair at poses Pa, Pb (12, M)."""
        last = self._last
        if last is not None and np.array_equal(last[0], pa) and np.array_equal(last[1], pb):
            return last[2]
        out = self._compute(pa, pb)
        self._last = (pa.copy(), pb.copy(), out)
        return out

    def evaluate(self, pa: np.ndarray, pb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(d (M,), ∂d/∂Pa (M, 12), ∂d/∂Pb (M, 12))`` for pose arrays Pa, Pb (12, M)."""
        w = self.witnesses(pa, pb)
        la = np.einsum("mji,mj->mi", _rotations(pa), w.w_a - pa[9:].T)
        lb = np.einsum("mji,mj->mi", _rotations(pb), w.w_b - pb[9:].T)
        return w.d, np.hstack([-_vec_outer(w.n, la), -w.n]), np.hstack([_vec_outer(w.n, lb), w.n])

    def _lower_bounds(self, ra: np.ndarray, pa: np.ndarray, rb: np.ndarray, pb: np.ndarray) -> np.ndarray:
        """Bounding-sphere lower bounds ``|c_a - c_b| - r_a - r_b`` [m] on the distances."""
        (ca_, ra_), (cb_, rb_) = self.bounds
        wa = np.einsum("mij,mj->mi", ra, ca_) + pa[9:].T
        wb = np.einsum("mij,mj->mi", rb, cb_) + pb[9:].T
        bounds: np.ndarray = np.linalg.norm(wb - wa, axis=1) - ra_ - rb_
        return bounds

    def _compute(self, pa: np.ndarray, pb: np.ndarray) -> Witnesses:
        """One narrow-phase pass over all pairs; pairs at or beyond the cap get d = cap, n = 0."""
        self.calls += 1
        m = len(self.solvers)
        ra, rb = _rotations(pa), _rotations(pb)
        ta, tb = pa[9:].T.copy(), pb[9:].T.copy()
        d, wa, wb, n = np.zeros(m), ta.copy(), tb.copy(), np.zeros((m, 3))
        active = np.arange(m)
        if self.cap is not None:
            active = np.flatnonzero(self._lower_bounds(ra, pa, rb, pb) < self.cap)
            d[:] = self.cap
        if active.size:
            d[active], witness = self._narrow(ra, ta, rb, tb, active.tolist())
            wa[active], wb[active], n[active] = witness[:, 0:3], witness[:, 3:6], witness[:, 6:9]
        if self.cap is not None:
            above = d >= self.cap
            d[above], n[above] = self.cap, 0.0
        return Witnesses(d, wa, wb, n)

    def _narrow(
        self, ra: np.ndarray, ta: np.ndarray, rb: np.ndarray, tb: np.ndarray, pairs: list[int]
    ) -> tuple[np.ndarray, np.ndarray]:
        """coal distances of the listed pairs, and rows ``[w_a, w_b, n]`` (len, 9) [m]."""
        t1, t2, res, solvers, requests = *self.transforms, self.result, self.solvers, self.requests
        distances, witness = [], []
        for k in pairs:
            t1.setRotation(ra[k])
            t1.setTranslation(ta[k])
            t2.setRotation(rb[k])
            t2.setTranslation(tb[k])
            distances.append(_coal_distance(solvers[k], t1, t2, requests[k], res, k))
            # the getters return copies, but ``res.normal`` is a live view into res: copy it
            witness.append((res.getNearestPoint1(), res.getNearestPoint2(), res.normal.copy()))
        d, w = np.array(distances), np.array(witness).reshape(len(pairs), 9)
        boxes = [i for i, k in enumerate(pairs) if self.boxes[k] is not None and d[i] < FACING_NEAR]
        if boxes:
            ks = [pairs[i] for i in boxes]
            half = np.array([self.boxes[k] for k in ks])  # (B, 2, 3)
            d[boxes], w[boxes] = facing_faces((ra[ks], ta[ks], half[:, 0]), (rb[ks], tb[ks], half[:, 1]),
                                              d[boxes], w[boxes])
        return d, w


#: how far [rad] two box faces may be from facing each other squarely and still count as facing
FACING = 0.1
#: facing faces farther apart than this [m] keep coal's distance: only near its bound does a
#: row's kink matter (measured: smoothing every box pair against a wall cost panda_wall ~15 %)
FACING_NEAR = 0.05
#: the soft minimum's temperature [m] over the gaps at the corners of two facing faces' overlap
FACING_TAU = 3e-4

def facing_faces(a: Boxes, b: Boxes, d: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances (B,) and witness rows [w_a, w_b, n] (B, 9) of B box pairs (rotations (B, 3, 3),
    centres (B, 3), half sides (B, 3) per side); where a pair's nearest faces face each other
    (within FACING) and overlap across the normal, the distance is the soft minimum of the gaps
    at the corners of the smaller face clamped into the larger, and the witnesses are those
    corners weighted as the soft minimum weighs them. Facing faces are nearest over a patch, and
    as a box turns the nearest corner jumps to the other side of it: the exact distance has a
    kink there, where IPOPT cycled (two iterates 0.14 rad apart for 300 iterations, a box set
    down against a shelf's lip). The soft minimum is smooth, equals the exact distance when the
    faces are parallel and exceeds it by at most FACING_TAU·log 4."""
    n = w[:, 6:9]
    small_b = _face_area(b, -n) <= _face_area(a, n)
    flip = ~small_b[:, None]
    big = tuple(np.where(flip[..., None] if x.ndim == 3 else flip, y, x) for x, y in zip(a, b))
    small = tuple(np.where(flip[..., None] if x.ndim == 3 else flip, x, y) for x, y in zip(a, b))
    gap, w_big, w_small, n_big, valid = _facing(big, small, np.where(flip, -n, n))  # type: ignore[arg-type]
    out_d, out_w = d.copy(), w.copy()
    out_d[valid] = gap[valid]
    w_a, w_b = np.where(flip, w_small, w_big), np.where(flip, w_big, w_small)
    out_w[valid] = np.hstack([w_a, w_b, np.where(flip, -n_big, n_big)])[valid]
    return out_d, out_w


Boxes = tuple[np.ndarray, np.ndarray, np.ndarray]  # rotations (B, 3, 3), centres (B, 3), half sides (B, 3)
_OTHERS = np.array([[1, 2], [0, 2], [0, 1]])  # the other two axes of each box axis
_CORNERS = np.array([[-1.0, -1.0], [-1.0, 1.0], [1.0, -1.0], [1.0, 1.0]])


def _face_area(box: Boxes, toward: np.ndarray) -> np.ndarray:
    """The area (B,) of each box's face whose normal is nearest to ±`toward` (B, 3)."""
    r, _, h = box
    i = np.argmax(np.abs(np.einsum("mji,mj->mi", r, toward)), axis=1)
    area: np.ndarray = np.prod(h, axis=1) / h[np.arange(len(h)), i]
    return area


def _facing(big: Boxes, small: Boxes, n: np.ndarray) -> tuple[np.ndarray, ...]:
    """Soft-minimum gaps (B,), witnesses on the big and the small face (B, 3), the big face's
    normal toward the small box (B, 3), and which pairs face each other and overlap (B,)."""
    (r_a, p_a, h_a), (r_b, p_b, h_b) = big, small
    rows = np.arange(len(n))
    dot_a, dot_b = np.einsum("mji,mj->mi", r_a, n), np.einsum("mji,mj->mi", r_b, n)
    ia, ib = np.argmax(np.abs(dot_a), axis=1), np.argmax(np.abs(dot_b), axis=1)
    cos = np.cos(FACING)
    facing = (np.abs(dot_a[rows, ia]) >= cos) & (np.abs(dot_b[rows, ib]) >= cos)
    n_a = np.sign(dot_a[rows, ia])[:, None] * r_a[rows, :, ia]
    n_b = -np.sign(dot_b[rows, ib])[:, None] * r_b[rows, :, ib]
    f_a = p_a + h_a[rows, ia][:, None] * n_a
    f_b = p_b + h_b[rows, ib][:, None] * n_b
    ja, jb = _OTHERS[ia], _OTHERS[ib]  # (B, 2)
    u_a = np.take_along_axis(r_a, ja[:, None, :], axis=2)  # (B, 3, 2): the big face's axes
    u_b = np.take_along_axis(r_b, jb[:, None, :], axis=2)
    h2_a, h2_b = np.take_along_axis(h_a, ja, axis=1), np.take_along_axis(h_b, jb, axis=1)
    corners = f_b[:, None, :] + np.einsum("kc,mc,mic->mki", _CORNERS, h2_b, u_b)  # (B, 4, 3)
    inplane = np.einsum("mki,mic->mkc", corners - f_a[:, None, :], u_a)  # (B, 4, 2)
    overlap = ~((inplane.max(axis=1) < -h2_a).any(axis=1) | (inplane.min(axis=1) > h2_a).any(axis=1))
    clamped = np.clip(inplane, -h2_a[:, None, :], h2_a[:, None, :])
    on_a = f_a[:, None, :] + np.einsum("mkc,mic->mki", clamped, u_a)  # (B, 4, 3)
    across = np.einsum("mi,mi->m", n_b, n_a)
    gaps = np.einsum("mki,mi->mk", f_b[:, None, :] - on_a, n_b) / np.where(across == 0, -1.0, across)[:, None]
    low = gaps.min(axis=1)
    weights = np.exp(-(gaps - low[:, None]) / FACING_TAU)
    gap = low - FACING_TAU * np.log(weights.mean(axis=1))
    sigma = weights / weights.sum(axis=1, keepdims=True)
    w_a = np.einsum("mk,mki->mi", sigma, on_a)
    w_b = w_a + np.einsum("mk,mk->m", sigma, gaps)[:, None] * n_a
    return gap, w_a, w_b, n_a, facing & overlap


def _block_sparsity(m: int) -> ca.Sparsity:
    """Sparsity (M x 12M) of ∂d/∂P: row k depends on columns 12k .. 12k+11 only."""
    return ca.Sparsity(m, 12 * m, list(range(12 * m + 1)), [c // 12 for c in range(12 * m)])


def _poses(buffer: Any, m: int) -> np.ndarray:
    """(12, M) view of a dense 12 x M input buffer (column-major nonzeros); None means zeros."""
    if buffer is None:
        return np.zeros((12, m))
    poses: np.ndarray = np.frombuffer(buffer, dtype=np.float64).reshape(m, 12).T
    return poses


def _output(buffer: Any) -> np.ndarray:
    """Writable float view of an output buffer."""
    return np.frombuffer(buffer, dtype=np.float64)


class PairDistances(ca.Callback):
    """CasADi function ``(Pa (12 x M), Pb (12 x M)) -> d (1 x M)`` of signed distances [m].

    Column m of Pa/Pb is the world pose ``[vec(R) column-major; p]`` of ``geoms_a[m]`` /
    ``geoms_b[m]``; ``d[m]`` is their signed distance.  The Jacobian is analytic and
    block-sparse (24 nonzeros per pair); its own Jacobian is structurally zero, so an
    exact-Hessian solver treats d as locally linear in the poses (the curvature of the
    kinematics still enters through the chain rule).  All M pairs are computed in one
    Python call; the last evaluation is cached, so d and its Jacobian at the same point
    cost one narrow phase.

    ``cap`` [m] (optional): return ``min(d, cap)`` (gradient 0 above ``cap``), skipping the
    narrow phase for pairs whose bounding spheres are more than ``cap`` apart.  The value
    stays continuous and the gradient exact wherever d != cap.

    Keep this object alive while any casadi expression uses it.
    """

    def __init__(
        self,
        geoms_a: Sequence[coal.CollisionGeometry],
        geoms_b: Sequence[coal.CollisionGeometry],
        *,
        cap: float | None = None,
        name: str = "pair_distances",
        opts: dict | None = None,
    ) -> None:
        ca.Callback.__init__(self)
        if len(geoms_a) != len(geoms_b) or len(geoms_a) == 0:
            raise LgpError(
                f"PairDistances: need two equal, non-empty lists, got {len(geoms_a)} and {len(geoms_b)}"
            )
        if cap is not None and not np.isfinite(cap):
            raise LgpError(f"PairDistances: cap must be finite or None, got {cap}")
        self.size = len(geoms_a)
        self.narrowphase = Narrowphase(geoms_a, geoms_b, cap)
        self._jacobians: list[_PairDistancesJacobian] = []  # casadi does not own Python callbacks
        self.construct(name, dict(opts or {}))

    def get_n_in(self) -> int:
        return 2

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return ("Pa", "Pb")[i]

    def get_name_out(self, i: int) -> str:
        return "d"

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(12, self.size)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(1, self.size)

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        """Distances d (1 x M) at poses Pa, Pb, copy-free on casadi's buffers."""
        d, _, _ = self.narrowphase.evaluate(_poses(arg[0], self.size), _poses(arg[1], self.size))
        if res[0] is not None:
            _output(res[0])[:] = d
        return 0

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return True

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> ca.Sparsity:
        return _block_sparsity(self.size)

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: Sequence[str], onames: Sequence[str],
                     opts: Mapping[str, Any]) -> ca.Function:
        """The analytic, block-sparse Jacobian callback (kept alive on self)."""
        jacobian = _PairDistancesJacobian(name, self, inames, onames, opts)
        self._jacobians.append(jacobian)
        return jacobian


class _PairDistancesJacobian(ca.Callback):
    """``(Pa, Pb, d) -> (∂d/∂Pa, ∂d/∂Pb)``, each M x 12M block-sparse; its Jacobian is zero."""

    def __init__(self, name: str, parent: PairDistances, inames: Sequence[str], onames: Sequence[str],
                 opts: Mapping[str, Any]) -> None:
        ca.Callback.__init__(self)
        self.parent = parent
        self.size = parent.size
        self.names = (list(inames), list(onames))
        self.sparsity = _block_sparsity(self.size)
        self._zero: ca.Function | None = None
        self.construct(name, dict(opts or {}))

    def get_n_in(self) -> int:
        return 3

    def get_n_out(self) -> int:
        return 2

    def get_name_in(self, i: int) -> str:
        return self.names[0][i]

    def get_name_out(self, i: int) -> str:
        return self.names[1][i]

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(12, self.size) if i < 2 else ca.Sparsity.dense(1, self.size)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:
        return self.sparsity

    def has_eval_buffer(self) -> bool:
        return True

    def eval_buffer(self, arg: tuple, res: tuple) -> int:
        """Jacobian nonzeros; nonzero k of block a is ∂d[k // 12]/∂Pa[k % 12, k // 12]."""
        poses = (_poses(arg[0], self.size), _poses(arg[1], self.size))
        _, grad_a, grad_b = self.parent.narrowphase.evaluate(*poses)
        for buffer, grad in zip(res, (grad_a, grad_b)):
            if buffer is not None:
                _output(buffer)[:] = grad.reshape(-1)
        return 0

    def has_jac_sparsity(self, oind: int, iind: int) -> bool:
        return True

    def get_jac_sparsity(self, oind: int, iind: int, symmetric: bool) -> ca.Sparsity:
        return ca.Sparsity(self.sparsity_out(oind).nnz(), self.sparsity_in(iind).nnz())

    def has_jacobian(self) -> bool:
        return True

    def get_jacobian(self, name: str, inames: Sequence[str], onames: Sequence[str],
                     opts: Mapping[str, Any]) -> ca.Function:
        """A structurally zero Jacobian: d is treated as linear in the poses."""
        ins = [ca.MX.sym(n, self.sparsity_in(i)) for i, n in enumerate(inames[:3])]
        ins += [ca.MX.sym(n, self.sparsity_out(i)) for i, n in enumerate(inames[3:])]
        outs = [
            ca.MX(ca.Sparsity(self.sparsity_out(i).numel(), self.sparsity_in(j).numel()))
            for i in range(2)
            for j in range(3)
        ]
        self._zero = ca.Function(name, ins, outs, inames, onames, opts)
        return self._zero
