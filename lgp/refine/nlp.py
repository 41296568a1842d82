"""Solving a built `Program` with IPOPT (through CasADi) into an inspectable `NlpResult`."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from lgp.refine.program import Program


@dataclass(frozen=True)
class NlpOptions:
    """IPOPT settings; `tol` is the optimality tolerance, `constr_tol` the feasibility one [m]."""

    max_iter: int = 300
    tol: float = 1e-6
    constr_tol: float = 1e-6
    hessian: str = "exact"  # or "limited-memory"
    print_level: int = 0


@dataclass
class NlpResult:
    """Outcome of one IPOPT run: `success` means IPOPT converged and the worst violation is
    within tolerance; `worst` names the block of the worst violated row."""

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
    solver = ca.nlpsol("refine", "ipopt", {"x": program.x, "f": program.f, "g": program.g}, _ipopt_opts(options))
    out = solver(x0=program.x0, lbx=program.lbx, ubx=program.ubx, lbg=program.lbg, ubg=program.ubg)
    stats = solver.stats()
    x = np.array(out["x"]).ravel()
    viol, worst = violation(program, np.array(out["g"]).ravel())
    ok = bool(stats["success"]) and viol <= 10 * options.constr_tol
    return NlpResult(ok, str(stats["return_status"]), int(stats["iter_count"]), float(out["f"]),
                     viol, worst, time.perf_counter() - t0, x)


def _ipopt_opts(options: NlpOptions) -> dict:
    return {
        "ipopt.print_level": options.print_level,
        "print_time": False,
        "ipopt.sb": "yes",
        "ipopt.max_iter": options.max_iter,
        "ipopt.tol": options.tol,
        "ipopt.constr_viol_tol": options.constr_tol,
        "ipopt.hessian_approximation": options.hessian,
        "ipopt.mu_strategy": "adaptive",
    }
