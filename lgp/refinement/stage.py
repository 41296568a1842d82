"""One stage of a refinement solved by IPOPT with an active set of distance rows: the program
holds only the rows near their margin at the warm start, and rows left out that end up
violated are added and the program solved again (`solve_stage`). A stage may be restricted
to a part of the path (`Part`: some path points free, the others held at their warm-start
values, and only the rows of check points among them), which is how the path program is
solved segment by segment (lgp.refinement.segments)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from lgp.geometry.world import World
from lgp.modes.modes import Mode, Switch
from lgp.refinement.layout import Layout
from lgp.refinement.named_rows import NamedRows
from lgp.refinement.nlp import NlpResult, solve_program
from lgp.refinement.options import RefineOptions
from lgp.refinement.program import Candidates, Program, build_program, candidates, skeleton_rows
from lgp.resources import GB, Limits, check

#: IPOPT stops of a feasible iterate short of any convergence test, which a polish solves once
#: more from itself (an "acceptable" stop has passed IPOPT's acceptable-level tests: no polish)
UNCONVERGED = ("Maximum_Iterations_Exceeded", "Restoration_Failed")
#: rounds of adding violated rows left out (after the first run; the polish and the recovery run
#: are not counted)
ROUNDS = 2
#: the depth [m] beyond which a row left out that a solution violates means the iterates passed
#: through a body rather than cut its corner (`solve_stage(fresh=True)`). Measured on
#: panda_shelf_lip: from OMPL's path over the lip, the path shortened straight through the 1 cm
#: lip and the 2 cm board, whose rows were left out (near nothing at the warm start), and the
#: rounds after, from 20-63 mm inside, never got out. Solved again from the warm start with
#: every row of those pairs, seeds 0-9 were all certified (4 of seeds 0-5 before). Doing so at
#: once instead of as a fallback cost panda_ceiling 7 -> 45 s (its links went through the
#: ceiling by up to 80 mm and the rounds from there recovered; 1,398 rows instead of 273).
THROUGH = 0.01
#: the Hessian a path run that stopped unconverged and infeasible is solved once more with, from
#: where it stopped (`solve_stage(recover=True)`), and a failed keyframe program's retry
#: (lgp.refinement.keyframe_stage.keyframe_bound). The exact-pose Hessians (lgp.refinement.nlp)
#: take each distance as linear in its bodies' poses; where the nearest points jump between corners
#: of facing faces (a box set down behind a lip) IPOPT's full steps cycle between two iterates 0.14
#: rad apart to the iteration limit. L-BFGS learns the curvature from the iterates instead.
#: Measured: ur5_gripper_shelf's path, seeds 1, 2, 4, 5, stopped 0.5-4 cm from feasible at 300
#: iterations; once more with limited-memory from there, all four were feasible in 46-190
#: iterations (from the warm start instead: three); its keyframe program, seeds 0-3, cycled
#: likewise to 300 iterations, and with limited-memory was feasible in 11. As the default Hessian
#: it costs 1.3-2.5x on the other bundled problems (3 seeds each), so it is the fallback only.
FALLBACK_HESSIAN = "limited-memory"


@dataclass(frozen=True)
class Part:
    """The part of a program a stage solves: `free` (N+1,) the path points that are decision
    variables (the rest keep their warm-start values), `rows` which candidates it may hold."""

    free: np.ndarray
    rows: np.ndarray


def limits_of(options: RefineOptions, deadline: float | None) -> Limits:
    cap = None if options.max_memory_gb is None else int(options.max_memory_gb * GB)
    return Limits(deadline, cap)


def solve_stage(world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                x0: np.ndarray, options: RefineOptions, hessian: str,
                deadline: float | None, named: NamedRows | None, window: float,
                approach: NamedRows | None = None, initial: Candidates | None = None,
                part: Part | None = None, recover: bool = False,
                fresh: bool = False) -> tuple[Program, NlpResult]:
    """Solve with the distance rows within `window` [m] of their margin at the warm start; if
    a row left out ends up violated, add the rows near the solution and solve again from it
    (at most ROUNDS times; a solution that still leaves out a violated row then is none). A
    solution IPOPT stopped short of convergence (UNCONVERGED) that
    violates no row left out is solved once more from itself, so that it converges; if that
    polish fails, the solution it started from stands. IPOPT stops at the deadline.
    `initial`: the candidates if already built; `part`: only that part is solved. `recover`
    (paths): a run that stops unconverged (UNCONVERGED) short of feasible is solved once more
    from where it stopped, with the rows near it added and IPOPT's limited-memory Hessian
    (FALLBACK_HESSIAN), which the rest of the stage keeps. `fresh`: x0 is a warm start (not a
    solution that may lie inside bodies already), and a stage that fails after its iterates
    went through bodies whose rows were left out (violated by more than THROUGH) is solved once
    more from it, with every row of those pairs of bodies."""
    initial = initial if initial is not None else candidates(world, layout, modes, switches, window)
    named = named if named is not None else skeleton_rows(world, modes, switches)
    allowed = part.rows if part is not None else np.ones(initial.margins.size, dtype=bool)
    stage = _Stage(world, layout, modes, switches, options, deadline, named, window, approach, initial, part,
                   allowed)
    active = initial.near(x0, window, allowed) & allowed
    through = np.zeros(initial.margins.size, dtype=bool)
    prog, res = stage.rounds(x0, hessian, active, recover, through if fresh else None)
    if fresh and not res.success and through.any() and limits_of(options, deadline).hit() is None:
        again = stage.rounds(x0, hessian, active | (through & allowed), recover, None)
        if again[1].success or again[1].violation < res.violation:
            return again
    return prog, res


@dataclass(frozen=True)
class _Stage:
    """What the rounds of one stage share."""

    world: World
    layout: Layout
    modes: list[Mode]
    switches: list[Switch | None]
    options: RefineOptions
    deadline: float | None
    named: NamedRows
    window: float
    approach: NamedRows | None
    initial: Candidates
    part: Part | None
    allowed: np.ndarray

    def rounds(self, x0: np.ndarray, hessian: str, active: np.ndarray, recover: bool,
               through: np.ndarray | None) -> tuple[Program, NlpResult]:
        """The active-set rounds from x0 (solve_stage); `through`, if given, collects the rows of
        the pairs whose rows left out a solution violated by more than THROUGH."""
        allowed, window = self.allowed, self.window
        polished: tuple[Program, NlpResult] | None = None
        limits = limits_of(self.options, self.deadline)
        cands: Candidates | None = self.initial
        added = 0
        while True:  # each branch that continues runs once (recover, polish) or ROUNDS times (missed rows)
            if _stop(limits, polished):
                return polished  # type: ignore[return-value]
            prog = build_program(self.world, self.layout, self.modes, self.switches, x0=x0, active=active,
                                 cands=cands, named=self.named, approach=self.approach)
            prog = prog if self.part is None else held_outside(prog, x0, self.part.free)
            if _stop(limits, polished):
                return polished  # type: ignore[return-value]
            res = solve_program(prog, replace(self.options.nlp, hessian=hessian, deadline=self.deadline,
                                              max_memory_bytes=limits.max_memory_bytes))
            cands = prog.candidates
            if polished is not None and not res.success:
                return polished  # the polish lost feasibility: keep what it started from (all rows checked)
            if not res.success:
                if not (recover and res.status in UNCONVERGED and polished is None):
                    return prog, res
                recover, hessian = False, FALLBACK_HESSIAN
                active, x0 = active | (_near(prog, res.x, window, among=allowed) & allowed), res.x
                continue
            left = _missed(prog, res.x, allowed, window)
            if left is not None and through is not None:
                through |= _passed_through(prog, left[1], allowed)
            if left is not None and added == ROUNDS:
                return polished if polished is not None else (prog, _left_out(prog, res, allowed, left[1]))
            if left is not None:
                added += 1
                active, x0 = active | (left[0] & allowed), res.x
                continue
            if res.status in UNCONVERGED and polished is None:
                polished, x0, hessian = (prog, res), res.x, FALLBACK_HESSIAN  # unconverged: once more
                continue
            return prog, res


def _passed_through(prog: Program, d: np.ndarray, allowed: np.ndarray) -> np.ndarray:
    """Every row of each pair of bodies with a row left out (among `allowed`) violated by more
    than THROUGH [m] at the distances `d` of the candidate rows."""
    cands = prog.candidates
    assert cands is not None and prog.active is not None
    deep = ~prog.active & allowed & (cands.margins - d > THROUGH)
    pairs = {cands.keys[i][:2] for i in np.flatnonzero(deep)}
    return np.array([key[:2] in pairs for key in cands.keys], dtype=bool)


def _left_out(prog: Program, res: NlpResult, allowed: np.ndarray, d: np.ndarray) -> NlpResult:
    """A result that violates rows the program left out, after the last round that adds them:
    not a solution, and its worst violation is theirs (measured: a held box 34 mm into a shelf
    board, row left out, came back as a solution before the rounds were counted apart from the
    polish and recovery runs). `d`: the candidate rows' distances at res.x."""
    cands = prog.candidates
    assert cands is not None and prog.active is not None
    short = np.where(~prog.active & allowed, cands.margins - d, -np.inf)
    return replace(res, success=False, violation=max(res.violation, float(short.max())), worst="collisions")


def _near(prog: Program, x: np.ndarray, window: float, d: np.ndarray | None = None,
          among: np.ndarray | None = None) -> np.ndarray:
    """The candidate rows within `window` [m] of their margin at x (`d`: their distances there,
    if already evaluated; `among`: of those rows only)."""
    cands = prog.candidates
    if cands is None:
        return np.zeros(0, dtype=bool)
    out: np.ndarray = (cands.distances(x, among) if d is None else d) < cands.margins + window
    return out


def _missed(prog: Program, x: np.ndarray, allowed: np.ndarray,
            window: float) -> tuple[np.ndarray, np.ndarray] | None:
    """If a row the program left out (among `allowed`) is violated at x: the rows within
    `window` [m] of their margin there, to add, and the candidate rows' distances at x; else None."""
    cands = prog.candidates
    if cands is None or prog.active is None or prog.active[allowed].all():
        return None
    d = cands.distances(x, allowed)  # the other rows (+inf) are not this stage's
    if not (~prog.active & allowed & (d < cands.margins - 1e-6)).any():
        return None
    return _near(prog, x, window, d), d


def held_outside(prog: Program, x: np.ndarray, free: np.ndarray) -> Program:
    """The program with every path point but the `free` ones held at its value in x (equal
    bounds: IPOPT takes them as parameters)."""
    held = np.repeat(~free, prog.nq)
    lbx, ubx = prog.lbx.copy(), prog.ubx.copy()
    lbx[held] = ubx[held] = np.clip(np.asarray(x, dtype=float)[held], prog.lbx[held], prog.ubx[held])
    return replace(prog, lbx=lbx, ubx=ubx, x0=np.asarray(x, dtype=float))


def _stop(limits: Limits, polished: tuple[Program, NlpResult] | None) -> bool:
    """Once a limit is hit: True if a solution is in hand (`polished`, kept instead of its
    polish), else raise LimitHit."""
    if limits.hit() is None:
        return False
    if polished is None:
        check(limits, "program construction")
    return True
