"""Signed distances: conventions, analytic gradients vs finite differences, sparsity, IPOPT."""

from __future__ import annotations

import time

import casadi as ca
import coal
import numpy as np
import pinocchio as pin
import pytest

from lgp.errors import LgpError
from lgp.geometry.distance import CURVED_GJK_TOLERANCE, PairDistances, distance_request, signed_distance
from lgp.geometry.kinematics import Kinematics
from lgp.geometry.pose import pose_column, rot_z
from lgp.geometry.shapes import convex_hull, make_shape

FD_STEP = 1e-6
FD_TOL = 1e-6
I3 = np.eye(3)


def at(x: float, y: float, z: float, r: np.ndarray = I3) -> tuple[np.ndarray, np.ndarray]:
    """Numpy pose (R, p)."""
    return r, np.array([x, y, z], dtype=float)


def columns(poses: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """(12, M) pose array."""
    return np.stack([pose_column(p) for p in poses], axis=1)


def relative_error(fd: np.ndarray, analytic: np.ndarray) -> float:
    """``max |fd - analytic| / max(1, max |analytic|)``."""
    return float(np.abs(fd - analytic).max() / max(1.0, np.abs(analytic).max()))


# (a) conventions on known cases -------------------------------------------------------------

# fmt: off
KNOWN = [
    # geom a, pose a, geom b, pose b, d, p_a, p_b, n
    ("sphere", [0.5], at(0, 0, 0), "sphere", [0.3], at(2, 0, 0), 1.2, [0.5, 0, 0], [1.7, 0, 0], [1, 0, 0]),
    ("sphere", [0.5], at(0, 0, 0), "sphere", [0.3], at(0.6, 0, 0), -0.2, [0.5, 0, 0], [0.3, 0, 0], [1, 0, 0]),
    ("box", [1, 1, 1], at(0, 0, 0), "sphere", [0.3], at(0, 0, 1.0), 0.2, [0, 0, 0.5], [0, 0, 0.7], [0, 0, 1]),
    ("box", [1, 1, 1], at(0, 0, 0), "sphere", [0.3], at(0, 0.7, 0),
     -0.1, [0, 0.5, 0], [0, 0.4, 0], [0, 1, 0]),
    (
        "box", [1, 1, 1], at(0, 0, 0), "sphere", [0.3], at(0.6, 0.6, 0),
        np.sqrt(0.02) - 0.3, [0.5, 0.5, 0], [0.6 - 0.3 / np.sqrt(2), 0.6 - 0.3 / np.sqrt(2), 0],
        [1 / np.sqrt(2), 1 / np.sqrt(2), 0],
    ),
    ("box", [1, 1, 1], at(0, 0, 0), "box", [1, 1, 1], at(0, 1.5, 0), 0.5, None, None, [0, 1, 0]),
    ("box", [1, 1, 1], at(0, 0, 0), "box", [1, 1, 1], at(0, 0.8, 0.1), -0.2, None, None, [0, 1, 0]),
    (
        "box", [1, 1, 1], at(0, 0, 0, rot_z(np.pi / 4)), "sphere", [0.1], at(1, 0, 0),
        1 - np.sqrt(0.5) - 0.1, [np.sqrt(0.5), 0, 0], [0.9, 0, 0], [1, 0, 0],
    ),
    ("cylinder", [0.2, 1], at(0, 0, 0), "sphere", [0.1], at(0.6, 0, 0.1),
     0.3, [0.2, 0, 0.1], [0.5, 0, 0.1], [1, 0, 0]),
    ("cylinder", [0.2, 1], at(0, 0, 0), "sphere", [0.1], at(0, 0.25, 0.1),
     -0.05, [0, 0.2, 0.1], [0, 0.15, 0.1], [0, 1, 0]),
    ("cylinder", [0.2, 1], at(0, 0, 0), "sphere", [0.1], at(0, 0, 0.7),
     0.1, [0, 0, 0.5], [0, 0, 0.6], [0, 0, 1]),
    ("capsule", [0.1, 0.5], at(0, 0, 0), "sphere", [0.3], at(0, 0, 1),
     0.35, [0, 0, 0.35], [0, 0, 0.7], [0, 0, 1]),
]
# fmt: on


@pytest.mark.parametrize("case", KNOWN, ids=lambda c: f"{c[0]}-{c[3]}-d{c[6]:+.3f}")
def test_signed_distance_known_cases(case):
    kind_a, size_a, pose_a, kind_b, size_b, pose_b, d, p_a, p_b, n = case
    a, b = make_shape(kind_a, size_a), make_shape(kind_b, size_b)
    s = signed_distance(a, pose_a, b, pose_b)
    assert s.d == pytest.approx(d, abs=1e-9)
    assert np.allclose(s.n, n, atol=1e-9) and np.isclose(np.linalg.norm(s.n), 1.0)
    assert np.allclose(s.p_b - s.p_a, s.d * s.n, atol=1e-9)
    if p_a is not None:
        assert np.allclose(s.p_a, p_a, atol=1e-9) and np.allclose(s.p_b, p_b, atol=1e-9)
    swapped = signed_distance(b, pose_b, a, pose_a)
    assert swapped.d == pytest.approx(d, abs=1e-9) and np.allclose(swapped.n, -s.n, atol=1e-9)
    batched = PairDistances([a], [b])(columns([pose_a]), columns([pose_b]))
    assert float(batched) == pytest.approx(s.d, abs=1e-12)


# (b) finite differences through the kinematics --------------------------------------------


def distance_of_q(kin: Kinematics, geometry_objects, shapes, obstacles) -> tuple[ca.Function, PairDistances]:
    """``q -> (d, ∂d/∂q)`` for every (robot shape, obstacle) pair, and the callback (keep alive)."""
    attached = [kin.geometry_frame(g) for g in geometry_objects]
    fk = kin.function([f for f, _ in attached], [o for _, o in attached])
    k = len(shapes)
    dist = PairDistances(shapes * len(obstacles), [geom for geom, _ in obstacles for _ in range(k)])
    q = ca.MX.sym("q", kin.nq)
    poses = fk(q)
    pb = ca.DM(columns([pose for _, pose in obstacles for _ in range(k)]))
    d = dist(ca.repmat(poses, 1, len(obstacles)), pb)
    return ca.Function("d_of_q", [q], [d, ca.jacobian(d, q)]), dist


def central_differences(f: ca.Function, q: np.ndarray) -> np.ndarray:
    """``∂d/∂q`` (M, nq) by central differences with step FD_STEP."""
    steps = FD_STEP * np.eye(q.size)
    return np.stack(
        [(np.array(f(q + e)[0]) - np.array(f(q - e)[0])).ravel() / (2 * FD_STEP) for e in steps], axis=1
    )


def test_fd_panda_hulls_vs_box_and_sphere(panda):
    model, collision = panda
    meshes = [g for g in collision.geometryObjects if isinstance(g.geometry, coal.BVHModelBase)]
    hulls = [convex_hull(g) for g in meshes]
    obstacles = [
        (make_shape("box", [0.3, 0.4, 0.2]), at(0.5, 0.2, 0.4, pin.rpy.rpyToMatrix(0.2, 0.3, 0.4))),
        (make_shape("sphere", [0.1]), at(0.3, -0.4, 0.6)),
    ]
    f, _callback = distance_of_q(Kinematics(model), meshes, hulls, obstacles)
    pin.seed(7)
    worst, checked, penetrating = 0.0, 0, 0
    for _ in range(10):
        q = pin.randomConfiguration(model)
        d, jac = (np.array(v) for v in f(q))
        fd = central_differences(f, q)
        for m in np.flatnonzero(np.abs(d.ravel()) > 1e-3):  # skip near-contact (non-smooth) pairs
            worst = max(worst, relative_error(fd[m], jac[m]))
            checked, penetrating = checked + 1, penetrating + int(d.ravel()[m] < 0)
    print(
        f"panda hulls: {checked} pair gradients ({penetrating} penetrating), worst FD rel error {worst:.1e}"
    )
    assert checked >= 150 and worst <= FD_TOL


def test_fd_point_robot_sphere_vs_cylinder(point_xy):
    model, collision = point_xy
    sphere = collision.geometryObjects[0]
    centre = np.array([0.5, 0.5])
    obstacles = [(make_shape("cylinder", [0.2, 1.0]), at(centre[0], centre[1], 0.0))]
    f, _callback = distance_of_q(Kinematics(model), [sphere], [sphere.geometry], obstacles)
    rng = np.random.default_rng(8)
    worst = 0.0
    for q in rng.uniform(-0.2, 1.2, size=(50, 2)):
        radial = np.linalg.norm(q - centre)
        if radial < 0.05 or abs(radial - 0.21) < 1e-3:  # axis: normal undefined; contact: kink
            continue
        d, jac = (np.array(v) for v in f(q))
        assert d.item() == pytest.approx(radial - 0.21, abs=1e-9)
        assert np.allclose(jac.ravel(), (q - centre) / radial, atol=1e-9)
        worst = max(worst, relative_error(central_differences(f, q), jac))
    print(f"point robot vs cylinder: worst FD rel error {worst:.1e}")
    assert worst <= FD_TOL


# (c) finite differences of the pose Jacobian ----------------------------------------------

PAIRS = [
    (("box", [0.2, 0.3, 0.4]), ("sphere", [0.1])),
    (("box", [0.2, 0.3, 0.4]), ("box", [0.3, 0.1, 0.2])),
    (("capsule", [0.1, 0.4]), ("box", [0.3, 0.1, 0.2])),
    (("capsule", [0.1, 0.4]), ("capsule", [0.05, 0.3])),
    (("sphere", [0.2]), ("cylinder", [0.1, 0.5])),
]
CYLINDER_PAIRS = [
    (("cylinder", [0.1, 0.4]), ("capsule", [0.05, 0.3])),
    (("box", [0.2, 0.3, 0.4]), ("cylinder", [0.1, 0.5])),
    (("cylinder", [0.1, 0.4]), ("cylinder", [0.05, 0.3])),
]
CYLINDER_FD_TOL = 5e-6  # GJK on a cylinder side: witness points good to ~sqrt(1e-12)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    return pin.exp3(rng.normal(size=3))


def pose_jacobian_cases(rng: np.random.Generator, spread: float, pairs=PAIRS):
    """Random poses (12, M) for every pair of ``pairs``, a few per pair, apart or penetrating."""
    a, b, pa, pb = [], [], [], []
    for (kind_a, size_a), (kind_b, size_b) in pairs:
        for _ in range(4):
            a.append(make_shape(kind_a, size_a))
            b.append(make_shape(kind_b, size_b))
            pa.append((random_rotation(rng), rng.normal(scale=0.1, size=3)))
            pb.append((random_rotation(rng), rng.normal(scale=spread, size=3)))
    return a, b, columns(pa), columns(pb)


@pytest.mark.parametrize(
    ("spread", "pairs", "tolerance"),
    [(0.6, PAIRS, FD_TOL), (0.12, PAIRS, FD_TOL), (0.6, CYLINDER_PAIRS, CYLINDER_FD_TOL)],
    ids=["apart", "mixed-penetrating", "cylinders-apart"],
)
def test_fd_of_pose_jacobian(spread, pairs, tolerance):
    """Cylinders (vs non-spheres) are checked apart only: EPA on them is inaccurate (see below)."""
    rng = np.random.default_rng(9)
    geoms_a, geoms_b, pa, pb = pose_jacobian_cases(rng, spread, pairs)
    dist = PairDistances(geoms_a, geoms_b)
    d0 = np.array(dist(pa, pb)).ravel()
    ja, jb = (np.array(j.full()) for j in dist.jacobian()(pa, pb, d0))
    ok = (d0 > 1e-3) if pairs is CYLINDER_PAIRS else (np.abs(d0) > 1e-3)
    worst = 0.0
    for side, (poses, j) in enumerate([(pa, ja), (pb, jb)]):
        for _ in range(3):
            fd_t, analytic_t = translation_check(dist, side, pa, pb, poses, j, rng)
            fd_r, analytic_r = rotation_check(dist, side, pa, pb, poses, j, rng)
            worst = max(
                worst, relative_error(fd_t[ok], analytic_t[ok]), relative_error(fd_r[ok], analytic_r[ok])
            )
    print(f"pose Jacobian ({(d0 < 0).sum()}/{d0.size} penetrating): worst FD rel error {worst:.1e}")
    assert worst <= tolerance


def translation_check(dist, side, pa, pb, poses, j, rng):
    """(FD, analytic) directional derivatives of d along random translations of one side."""
    m = poses.shape[1]
    delta = rng.normal(size=(3, m))
    plus, minus = poses.copy(), poses.copy()
    plus[9:] += FD_STEP * delta
    minus[9:] -= FD_STEP * delta
    analytic = np.array([j[k, 12 * k + 9 : 12 * k + 12] @ delta[:, k] for k in range(m)])
    return directional(dist, side, pa, pb, plus, minus), analytic


def rotation_check(dist, side, pa, pb, poses, j, rng):
    """(FD, analytic) directional derivatives of d for ``R <- exp(h [ω]x) R`` of one side."""
    m = poses.shape[1]
    omega = rng.normal(size=(3, m))
    plus, minus = rotate(poses, omega, FD_STEP), rotate(poses, omega, -FD_STEP)
    dot_r = [(pin.skew(omega[:, k]) @ rot(poses, k)).reshape(9, order="F") for k in range(m)]
    analytic = np.array([j[k, 12 * k : 12 * k + 9] @ dot_r[k] for k in range(m)])
    return directional(dist, side, pa, pb, plus, minus), analytic


def test_penetrating_cylinders_fall_back_when_epa_fails():
    """coal's EPA returns -DBL_MAX for a few penetrating cylinder pairs; the fallback is finite."""
    box, cylinder = make_shape("box", [0.2, 0.3, 0.1]), make_shape("cylinder", [0.1, 0.4])
    strict = distance_request(CURVED_GJK_TOLERANCE)
    rng = np.random.default_rng(0)
    failures = 0
    for _ in range(1500):
        pose_a, pose_b = (
            (random_rotation(rng), np.zeros(3)),
            (random_rotation(rng), rng.normal(scale=0.08, size=3)),
        )
        res = coal.DistanceResult()
        raw = coal.distance(box, coal.Transform3s(*pose_a), cylinder, coal.Transform3s(*pose_b), strict, res)
        failures += abs(raw) > 1e100
        s = signed_distance(box, pose_a, cylinder, pose_b)
        assert np.isfinite(s.d) and abs(s.d) < 1.0
    assert failures > 0  # the coal behaviour this guards against is still there


def rot(poses: np.ndarray, k: int) -> np.ndarray:
    return poses[:9, k].reshape(3, 3, order="F")


def rotate(poses: np.ndarray, omega: np.ndarray, h: float) -> np.ndarray:
    """Poses with ``R_k <- exp(h [ω_k]x) R_k`` (a rotation about the world axes)."""
    out = poses.copy()
    for k in range(poses.shape[1]):
        out[:9, k] = (pin.exp3(h * omega[:, k]) @ rot(poses, k)).reshape(9, order="F")
    return out


def directional(dist, side, pa, pb, plus, minus) -> np.ndarray:
    """Central difference of d when side a (0) or b (1) moves from minus to plus."""
    args_plus = (plus, pb) if side == 0 else (pa, plus)
    args_minus = (minus, pb) if side == 0 else (pa, minus)
    return (np.array(dist(*args_plus)) - np.array(dist(*args_minus))).ravel() / (2 * FD_STEP)


# (d) sparsity ------------------------------------------------------------------------------


def test_jacobian_is_block_sparse_and_its_jacobian_zero():
    m = 7
    dist = PairDistances([make_shape("sphere", [0.1])] * m, [make_shape("box", [0.1, 0.2, 0.3])] * m)
    pa, pb = ca.MX.sym("Pa", 12, m), ca.MX.sym("Pb", 12, m)
    d = dist(pa, pb)
    jac = ca.jacobian(d, ca.vertcat(ca.vec(pa), ca.vec(pb)))
    assert jac.shape == (m, 24 * m) and jac.nnz() == 24 * m
    sparsity = jac.sparsity()
    rows, cols = np.array(sparsity.get_triplet()[0]), np.array(sparsity.get_triplet()[1])
    for k in range(m):
        expected = list(range(12 * k, 12 * k + 12)) + list(range(12 * m + 12 * k, 12 * m + 12 * k + 12))
        assert sorted(cols[rows == k].tolist()) == expected
    assert all(dist.jacobian().sparsity_out(i).nnz() == 12 * m for i in range(2))
    second = dist.jacobian().jacobian()
    assert all(second.sparsity_out(i).nnz() == 0 for i in range(second.n_out()))
    lam = ca.MX.sym("lam", 1, m)
    hessian = ca.hessian(ca.dot(lam, d), ca.vertcat(ca.vec(pa), ca.vec(pb)))[0]
    assert hessian.nnz() == 0


def test_cap_saturates_continuously():
    rng = np.random.default_rng(10)
    geoms_a, geoms_b, pa, pb = pose_jacobian_cases(rng, 0.6)
    cap = 0.3
    full, capped = PairDistances(geoms_a, geoms_b), PairDistances(geoms_a, geoms_b, cap=cap)
    d_full, d_cap = np.array(full(pa, pb)).ravel(), np.array(capped(pa, pb)).ravel()
    assert 0 < (d_full > cap).sum() < d_full.size
    assert np.allclose(d_cap, np.minimum(d_full, cap), atol=1e-12)
    j_full = [np.array(j.full()) for j in full.jacobian()(pa, pb, d_full)]
    j_cap = [np.array(j.full()) for j in capped.jacobian()(pa, pb, d_cap)]
    below = d_full < cap
    for a, b in zip(j_full, j_cap):
        assert np.allclose(a[below], b[below], atol=1e-12) and np.all(b[~below] == 0.0)


def test_pair_distances_rejects_bad_lists():
    with pytest.raises(LgpError, match="equal"):
        PairDistances([make_shape("sphere", [0.1])], [])


# timing (printed; run with -s) -------------------------------------------------------------


@pytest.mark.timing
@pytest.mark.parametrize("m", [100, 1000])
def test_evaluation_time(panda, m):
    model, collision = panda
    meshes = [g for g in collision.geometryObjects if isinstance(g.geometry, coal.BVHModelBase)]
    kin = Kinematics(model)
    attached = [kin.geometry_frame(g) for g in meshes]
    fk = kin.function([f for f, _ in attached], [o for _, o in attached])
    pin.seed(11)
    q = np.stack([pin.randomConfiguration(model) for _ in range(m // len(meshes) + 1)], axis=1)
    pa = ca.DM(np.array(fk.map(q.shape[1])(q))[:, :m])
    hulls = [convex_hull(meshes[k % len(meshes)]) for k in range(m)]
    obstacle = columns([at(0.5, 0.2, 0.4, pin.rpy.rpyToMatrix(0.2, 0.3, 0.4))])
    pb = ca.DM(np.repeat(obstacle, m, axis=1))
    dist = PairDistances(hulls, [make_shape("box", [0.3, 0.4, 0.2])] * m)
    jac = dist.jacobian()
    times = []
    for k in range(10):
        pa[9, 0] = 1e-9 * k  # defeat the cache
        start = time.perf_counter()
        d = dist(pa, pb)
        jac(pa, pb, d)
        times.append(time.perf_counter() - start)
    per_call = float(np.median(times))
    print(f"M={m} hull-vs-box pairs: d + Jacobian {per_call * 1e3:.2f} ms ({per_call / m * 1e6:.1f} us/pair)")
    assert per_call < 1e-4 * m  # generous: ~10 us/pair measured


# (e) IPOPT with exact Hessian ---------------------------------------------------------------


def test_ipopt_point_robot_around_cylinder(point_xy):
    model, collision = point_xy
    kin = Kinematics(model)
    n, margin, centre = 20, 0.02, np.array([0.5, 0.5])
    start, goal = np.array([0.1, 0.1]), np.array([0.9, 0.9])
    sphere = collision.geometryObjects[0]
    frame, offset = kin.geometry_frame(sphere)
    dist = PairDistances([sphere.geometry] * n, [make_shape("cylinder", [0.2, 1.0])] * n)
    q = ca.MX.sym("Q", 2, n)
    pb = ca.DM(np.repeat(columns([at(centre[0], centre[1], 0.0)]), n, axis=1))
    d = dist(kin.function([frame], [offset]).map(n)(q), pb)
    steps = q[:, 1:] - q[:, :-1]
    nlp = {"x": ca.vec(q), "f": ca.sumsqr(steps), "g": d.T}
    solver = ca.nlpsol("path", "ipopt", nlp, {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes"})
    t = np.linspace(0, 1, n)
    guess = start[:, None] + (goal - start)[:, None] * t + 0.3 * np.sin(np.pi * t) * np.array([[-1.0], [1.0]])
    lbx, ubx = np.full((2, n), -0.2), np.full((2, n), 1.2)
    lbx[:, 0] = ubx[:, 0] = start
    lbx[:, -1] = ubx[:, -1] = goal
    clock = time.perf_counter()
    sol = solver(
        x0=guess.reshape(-1, order="F"),
        lbx=lbx.reshape(-1, order="F"),
        ubx=ubx.reshape(-1, order="F"),
        lbg=margin,
        ubg=np.inf,
    )
    elapsed = time.perf_counter() - clock
    stats = solver.stats()
    path = np.array(sol["x"]).reshape(2, n, order="F")
    distances = np.array(sol["g"]).ravel()
    length = np.linalg.norm(np.diff(path, axis=1), axis=0).sum()
    print(
        f"IPOPT {stats['return_status']}: {stats['iter_count']} iterations, {elapsed * 1e3:.0f} ms, "
        f"{dist.narrowphase.calls} narrow-phase passes, path length {length:.4f} m, "
        f"min d {distances.min():.6f} m"
    )
    assert stats["return_status"] == "Solve_Succeeded"
    assert stats["n_call_nlp_hess_l"] > 0  # the exact Hessian was used
    assert distances.min() >= margin - 1e-6
    radial = np.linalg.norm(path - centre[:, None], axis=0) - 0.21
    assert np.allclose(radial, distances, atol=1e-9)
    assert 1.15 < length < 1.23  # tangent-arc-tangent around the inflated cylinder: 1.226 m


def test_exact_hessian_is_the_kinematic_curvature_only(panda):
    """``∇²_q (λ·d(P(q))) = Σ_m λ_m Σ_k (∂d_m/∂P_k) ∇²_q P_k(q)``: d is linear in the poses."""
    model, collision = panda
    meshes = [g for g in collision.geometryObjects if isinstance(g.geometry, coal.BVHModelBase)]
    kin = Kinematics(model)
    obstacles = [(make_shape("sphere", [0.1]), at(0.3, -0.4, 0.6))]
    attached = [kin.geometry_frame(g) for g in meshes]
    fk = kin.function([f for f, _ in attached], [o for _, o in attached])
    dist = PairDistances([convex_hull(g) for g in meshes], [obstacles[0][0]] * len(meshes))
    q, lam = ca.MX.sym("q", model.nq), ca.MX.sym("lam", 1, len(meshes))
    pb = ca.DM(np.repeat(columns([obstacles[0][1]]), len(meshes), axis=1))
    lagrangian = ca.dot(lam, dist(fk(q), pb))
    hessian = ca.Function("H", [q, lam], [ca.hessian(lagrangian, q)[0]])
    pin.seed(12)
    q0, lam0 = pin.randomConfiguration(model), np.random.default_rng(12).normal(size=(1, len(meshes)))
    poses = np.array(fk(q0))
    ja, _ = (np.array(j.full()) for j in dist.jacobian()(poses, pb, dist(poses, pb)))
    weights = (lam0 @ ja).reshape(12, len(meshes), order="F")  # Σ_m λ_m ∂d_m/∂Pa, as a 12 x M array
    qs = ca.SX.sym("q", model.nq)
    expected = ca.Function("E", [qs], [ca.hessian(ca.dot(ca.DM(weights), fk(qs)), qs)[0]])
    actual, reference = np.array(hessian(q0, lam0)), np.array(expected(q0))
    assert np.abs(reference).max() > 1e-3
    assert np.allclose(actual, reference, atol=1e-12) and np.allclose(actual, actual.T, atol=1e-12)
