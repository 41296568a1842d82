"""Solving a built `Program` with IPOPT (through CasADi) into an inspectable `NlpResult`."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from lgp.option_checks import choice, number
from lgp.refinement.callbacks import MatrixFunction
from lgp.refinement.program import Program
from lgp.resources import Limits, checkpoint

#: IPOPT stops short of optimality whose last iterate is still a solution if it is feasible
#: (a restoration phase that fails from a feasible point: seen on the seed lab, 2e-12 from feasible)
FEASIBLE_STOPS = ("Maximum_Iterations_Exceeded", "Solved_To_Acceptable_Level", "Restoration_Failed")
#: the status of a run stopped by the memory cap (lgp.resources), like IPOPT's own time-out statuses
MEMORY_CAP = "Memory_Cap_Exceeded"
#: the violation [m or rad] up to which such a stop still counts as a solution: far below the
#: certificate's tolerances (0.5 mm), which judge the result anyway; measured, the handover's
#: paths stop at their iteration limit 2-3e-5 from feasible
STOP_VIOLATION = 1e-4


#: the Hessian modes of NlpOptions.hessian
HESSIANS = ("exact", "linear-distances", "flat-distances", "limited-memory")


@dataclass(frozen=True)
class NlpOptions:
    """IPOPT settings; `tol` is the optimality tolerance, `constr_tol` the feasibility one [m]."""

    max_iter: int = 300
    tol: float = 1e-6
    constr_tol: float = 1e-6
    # linear-distances (distances linear in the poses of their bodies, the poses' curvature
    # kept; "exact" is the same: coal's witnesses give no second derivative) |
    # flat-distances (distance rows linear in q: no curvature at all) | limited-memory
    hessian: str = "exact"
    print_level: int = 0
    # IPOPT's step for the constraint multipliers: measured over 5 seeds, "min-dual-infeas"
    # takes 2-3x fewer keyframe iterations than IPOPT's default "primal" (tower-3: 15-42
    # instead of 41-122; non-monotonic: 13-20 instead of 32-54), paths about as many
    alpha_for_y: str = "min-dual-infeas"
    # IPOPT's "acceptable" stop: `acceptable_iter` iterations in a row within `acceptable_violation`
    # [m or rad] of feasible whose cost changes by less than `acceptable_change` (relative) and whose
    # overall error is within `acceptable_tol`. Measured on panda_tower4_blocked's path (seed 1):
    # feasible and flat in cost from iteration ~220 while the dual infeasibility stalls near 1e-3
    # (coal's distance gradients jump between faces), so it ran to the 300-iteration limit and a
    # polish of 300 more; with the stop, 212 iterations
    acceptable_tol: float = 1e-2
    acceptable_iter: int = 10
    acceptable_violation: float = 1e-5
    acceptable_change: float = 1e-5
    deadline: float | None = None  # time.perf_counter() at which IPOPT stops (Maximum_WallTime_Exceeded)
    max_memory_bytes: int | None = None  # resident memory at which IPOPT stops (MEMORY_CAP)

    def __post_init__(self) -> None:
        number("max_iter", self.max_iter, 0, 10**6, integer=True)
        number("tol", self.tol, 1e-14, 1.0)
        number("constr_tol", self.constr_tol, 1e-14, 1.0)
        number("acceptable_tol", self.acceptable_tol, 1e-14, 1e20)
        number("acceptable_iter", self.acceptable_iter, 0, 10**6, integer=True)
        number("acceptable_violation", self.acceptable_violation, 1e-14, 1.0)
        number("acceptable_change", self.acceptable_change, 0.0, 1e20)
        choice("hessian", self.hessian, HESSIANS)
        number("print_level", self.print_level, 0, 12, integer=True)
        choice("alpha_for_y", self.alpha_for_y, ("primal", "bound-mult", "min", "max", "full",
                                                 "min-dual-infeas", "safer-min-dual-infeas",
                                                 "primal-and-full", "dual-and-full", "acceptor"))


@dataclass
class NlpResult:
    """Outcome of one IPOPT run: `success` means IPOPT converged (or stopped at its iteration
    limit, FEASIBLE_STOPS) and the worst violation is within tolerance; `worst` names the
    block of the worst violated row; `history`: IPOPT's cost `obj`, primal and dual
    infeasibilities `inf_pr`, `inf_du` per iteration (0 = the warm start), to plot convergence."""

    success: bool
    status: str
    iterations: int
    cost: float
    violation: float
    worst: str
    time_s: float
    x: np.ndarray = field(repr=False)
    history: dict[str, list[float]] = field(default_factory=dict, repr=False)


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
    if options.hessian != "limited-memory":
        opts["hess_lag"] = hessian_of_lagrangian(program, options.hessian != "flat-distances")
    stop = None
    if options.deadline is not None or options.max_memory_bytes is not None:
        limits = Limits(options.deadline, options.max_memory_bytes)
        stop = _Stop(limits, program.x.shape[0], program.g.shape[0])
        opts["iteration_callback"] = stop
    solver = ca.nlpsol("refine", "ipopt", nlp_problem(program), opts)
    out = solver(x0=program.x0, lbx=program.lbx, ubx=program.ubx, lbg=program.lbg, ubg=program.ubg)
    stats = solver.stats()
    if stats["return_status"] == "User_Requested_Stop" and stop is not None:
        stats["return_status"] = MEMORY_CAP if stop.hit == "memory" else "Maximum_WallTime_Exceeded"
    x = np.array(out["x"]).ravel()
    viol, worst = violation(program, np.array(out["g"]).ravel())
    ok = (bool(stats["success"]) and viol <= 10 * options.constr_tol) or \
        (stats["return_status"] in FEASIBLE_STOPS and viol <= max(STOP_VIOLATION, 10 * options.constr_tol))
    history = {k: list(stats.get("iterations", {}).get(k, [])) for k in ("obj", "inf_pr", "inf_du")}
    return NlpResult(ok, str(stats["return_status"]), int(stats["iter_count"]), float(out["f"]),
                     viol, worst, time.perf_counter() - t0, x, history)


def nlp_problem(program: Program) -> dict[str, ca.MX]:
    """{x, f, g} with g = (named rows, distances(x) − margins), in the program's row order."""
    x = program.x
    g = ca.vertcat(*[part.function()(x[cols]) for part, cols in program.row_parts()])
    if program.distances is not None:
        assert program.margins is not None  # set with the distance rows
        g = ca.vertcat(g, program.keep[0](x) - ca.DM(program.margins))
    return {"x": x, "f": ca.Function("cost", [x], [program.f]).expand()(x), "g": g}


def cost_hessian(program: Program) -> ca.DM:
    """∇² Σ_i ‖q_{i+1} − q_i‖² (constant): 2 on the diagonal at q_0 and q_N, 4 between, −2
    between consecutive points, per coordinate."""
    n, nq = program.layout.points, program.nq
    rows, cols, vals = [], [], []
    for i in range(n):
        for j in range(nq):
            k = i * nq + j
            rows.append(k)
            cols.append(k)
            vals.append(2.0 if i in (0, n - 1) else 4.0)
            if i + 1 < n:
                rows += [k, k + nq]
                cols += [k + nq, k]
                vals += [-2.0, -2.0]
    sp, mapping = ca.Sparsity.triplet(n * nq, n * nq, rows, cols, True)
    nz = np.zeros(sp.nnz())
    np.add.at(nz, np.array(mapping, dtype=int), 0.0 if n == 1 else np.array(vals))
    return ca.DM(sp, nz)


class _Stop(ca.Callback):
    """IPOPT's iteration callback: stop once a limit is hit, the deadline or the memory cap
    (the solver's own max_wall_time would start counting only after its construction)."""

    def __init__(self, limits: Limits, nx: int, ng: int) -> None:
        ca.Callback.__init__(self)
        self.limits, self.sizes = limits, (nx, 1, ng, nx, ng, 0)
        self.hit: str | None = None
        self.construct("stop", {})

    def get_n_in(self) -> int:
        return 6

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return ("x", "f", "g", "lam_x", "lam_g", "lam_p")[i]

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        return ca.Sparsity.dense(self.sizes[i], 1)

    def eval(self, arg: Sequence[ca.DM]) -> list[float]:
        self.hit = self.limits.hit()
        return [0.0 if self.hit is None else 1.0]


def hessian_of_lagrangian(program: Program, pose_curvature: bool = True) -> ca.Function:
    """triu ∇²(σ f + Σ λ_i g_i), with each signed distance taken as linear in the poses of its
    two bodies (d ≈ d₀ + ∂d/∂P ΔP, the envelope theorem's gradient) but the curvature of the
    poses in q kept (`pose_curvature`, lgp.refinement.distance_rows), or left out. The named
    rows' Hessian is the skeleton's (lgp.refinement.named_rows), built once for all layouts."""
    x, nx, n = program.x, program.x.shape[0], 0
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", program.g.shape[0])
    h = lam_f * ca.triu(cost_hessian(program))
    for part, cols in program.row_parts():
        checkpoint("the Hessian of the Lagrangian")
        if part.size:
            pick = ca.DM(ca.Sparsity.triplet(nx, len(cols), cols, list(range(len(cols)))), 1.0)
            h += ca.triu(ca.mtimes([pick, part.hessian()(x[cols], lam_g[n:n + part.size]), pick.T]))
        n += part.size
    if program.distances is not None and pose_curvature:
        rows = program.distances
        curvature = MatrixFunction("distance_curvature", (rows.nx, rows.size), rows.curvature,
                                   rows.curvature_sparsity)
        program.keep.append(curvature)
        h += curvature(x, lam_g[n:])
    return ca.Function("hess_lag", [x, ca.MX.sym("p", 0), lam_f, lam_g], [h],
                       ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])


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
        "ipopt.alpha_for_y": options.alpha_for_y,
        "ipopt.acceptable_tol": options.acceptable_tol,
        "ipopt.acceptable_iter": options.acceptable_iter,
        "ipopt.acceptable_constr_viol_tol": options.acceptable_violation,
        "ipopt.acceptable_obj_change_tol": options.acceptable_change,
    }
