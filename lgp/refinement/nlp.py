"""Solving a built `Program` with IPOPT (through CasADi) into an inspectable `NlpResult`."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from lgp.refinement.program import Program

#: IPOPT stops short of optimality whose last iterate is still a solution if it is feasible
FEASIBLE_STOPS = ("Maximum_Iterations_Exceeded", "Solved_To_Acceptable_Level")


@dataclass(frozen=True)
class NlpOptions:
    """IPOPT settings; `tol` is the optimality tolerance, `constr_tol` the feasibility one [m]."""

    max_iter: int = 300
    tol: float = 1e-6
    constr_tol: float = 1e-6
    # exact | linear-distances (distances linear in the poses, pose curvature kept) |
    # flat-distances (distance rows linear in q: no curvature at all) | limited-memory
    hessian: str = "exact"
    print_level: int = 0
    deadline: float | None = None  # time.perf_counter() at which IPOPT stops (Maximum_WallTime_Exceeded)


@dataclass
class NlpResult:
    """Outcome of one IPOPT run: `success` means IPOPT converged (or stopped at its iteration
    limit, FEASIBLE_STOPS) and the worst violation is within tolerance; `worst` names the
    block of the worst violated row."""

    success: bool
    status: str
    iterations: int
    cost: float
    violation: float
    worst: str
    time_s: float
    x: np.ndarray = field(repr=False)


def violation(program: Program, g: np.ndarray) -> tuple[float, str]:
    """Largest bound violation of g and the block it lies in."""
    over = np.maximum(program.lbg - g, g - program.ubg)
    if over.size == 0:
        return 0.0, ""
    i = int(np.argmax(over))
    block = next((b.name for b in program.blocks if b.start <= i < b.start + b.size), "")
    return max(float(over[i]), 0.0), block


def solve_program(program: Program, options: NlpOptions = NlpOptions()) -> NlpResult:
    """Run IPOPT from `program.x0`; a structurally infeasible program returns at once."""
    t0 = time.perf_counter()
    if program.infeasible:
        return NlpResult(False, "structurally infeasible: " + program.infeasible[0], 0, float("nan"),
                         float("inf"), program.infeasible[0].split(":")[0], 0.0, program.x0)
    opts = _ipopt_opts(options)
    rows = expanded(program)
    if options.hessian in ("linear-distances", "flat-distances"):
        opts["hess_lag"] = hessian_of_lagrangian(program, rows, options.hessian == "linear-distances")
    if options.deadline is not None:
        deadline = _Deadline(options.deadline, program.x.shape[0], program.g.shape[0])
        opts["iteration_callback"] = deadline
    solver = ca.nlpsol("refine", "ipopt", nlp_problem(program, rows), opts)
    out = solver(x0=program.x0, lbx=program.lbx, ubx=program.ubx, lbg=program.lbg, ubg=program.ubg)
    stats = solver.stats()
    if stats["return_status"] == "User_Requested_Stop":
        stats["return_status"] = "Maximum_WallTime_Exceeded"
    x = np.array(out["x"]).ravel()
    viol, worst = violation(program, np.array(out["g"]).ravel())
    ok = (bool(stats["success"]) or stats["return_status"] in FEASIBLE_STOPS) and viol <= 10 * options.constr_tol
    return NlpResult(ok, str(stats["return_status"]), int(stats["iter_count"]), float(out["f"]),
                     viol, worst, time.perf_counter() - t0, x)


def expanded(program: Program) -> ca.Function:
    """x -> (f, named rows) as an SX function: evaluated and differentiated far faster than
    the MX graph, and small enough to build in milliseconds (the pose columns of the distance
    rows stay MX: expanded, they take seconds to differentiate)."""
    curved = program.curved if program.curved is not None else ca.MX(0, 1)
    return ca.Function("rows", [program.x], [program.f, curved]).expand()


def nlp_problem(program: Program, rows: ca.Function) -> dict[str, ca.MX]:
    """{x, f, g} with g = (named rows, dist(Pa, Pb) − margins), in the program's row order."""
    x = program.x
    f, g = rows(x)
    if program.poses is not None:
        pa, pb = program.poses
        g = ca.vertcat(g, program.keep[0](pa, pb).T - ca.DM(program.margins))
    return {"x": x, "f": f, "g": g}


class _Deadline(ca.Callback):
    """IPOPT's iteration callback: stop once time.perf_counter() passes the deadline (the
    solver's own max_wall_time would start counting only after its construction)."""

    def __init__(self, deadline: float, nx: int, ng: int) -> None:
        ca.Callback.__init__(self)
        self.deadline, self.sizes = deadline, (nx, 1, ng, nx, ng, 0)
        self.construct("deadline", {})

    def get_n_in(self) -> int:
        return 6

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return ("x", "f", "g", "lam_x", "lam_g", "lam_p")[i]

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.sizes[i], 1)

    def eval(self, arg: list) -> list:
        return [1.0 if time.perf_counter() >= self.deadline else 0.0]


def hessian_of_lagrangian(program: Program, rows: ca.Function, pose_curvature: bool = True) -> ca.Function:
    """triu ∇²(σ f + Σ λ_i g_i), with each signed distance taken as linear in the poses of its
    two bodies (d ≈ d₀ + ∂d/∂P ΔP, the envelope theorem's gradient) but the curvature of the
    poses in q kept: ∇² λ_d d(P(x)) ≈ ∇²_x (W · P(x)), W = (∂d/∂P)ᵀ λ_d held fixed. Each part
    is differentiated on its own graph: the named rows as SX, the poses as MX."""
    x = program.x
    nx, n = x.shape[0], rows.size1_out(1)
    xs, lam_fs, lam_cs = ca.SX.sym("x", nx), ca.SX.sym("lam_f"), ca.SX.sym("lam_c", n)
    f_s, c_s = rows(xs)
    h_rows = ca.Function("h_rows", [xs, lam_fs, lam_cs], [ca.hessian(lam_fs * f_s + ca.dot(lam_cs, c_s), xs)[0]])
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", program.g.shape[0])
    h = h_rows(x, lam_f, lam_g[:n])
    if program.poses is not None and pose_curvature:
        h += _distance_curvature(program, x, lam_g[n:])
    return ca.Function("hess_lag", [x, ca.MX.sym("p", 0), lam_f, lam_g], [ca.triu(h)],
                       ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])


def _distance_curvature(program: Program, x: ca.MX, lam_d: ca.MX) -> ca.MX:
    pa, pb = program.poses  # type: ignore[misc]
    m = pa.shape[1]
    wa, wb = ca.MX.sym("wa", 12, m), ca.MX.sym("wb", 12, m)
    h_phi = ca.Function("h_phi", [x, wa, wb], [ca.hessian(ca.dot(wa, pa) + ca.dot(wb, pb), x)[0]])
    sa, sb, lam = ca.MX.sym("sa", 12, m), ca.MX.sym("sb", 12, m), ca.MX.sym("lam", m)
    dist = program.keep[0]
    weighted = ca.dot(lam, dist(sa, sb).T)
    weights = ca.Function("weights", [sa, sb, lam], [ca.gradient(weighted, sa), ca.gradient(weighted, sb)])
    poses = ca.Function("poses", [x], [pa, pb])
    xa, xb = poses(x)
    w_a, w_b = weights(xa, xb, lam_d)
    return h_phi(x, w_a, w_b)


def _ipopt_opts(options: NlpOptions) -> dict:
    return {
        "ipopt.print_level": options.print_level,
        "print_time": False,
        "ipopt.sb": "yes",
        "ipopt.max_iter": options.max_iter,
        "ipopt.tol": options.tol,
        "ipopt.constr_viol_tol": options.constr_tol,
        "ipopt.hessian_approximation": "limited-memory" if options.hessian == "limited-memory" else "exact",
        "ipopt.mu_strategy": "adaptive",
    }
