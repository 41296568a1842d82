"""The path of a long skeleton solved segment by segment with its keyframes held
(lgp.refinement.segments, lgp.refinement.stage): which points and rows each segment's program
takes, that the keyframes come out exactly as the keyframe program left them, that a stage
restricted to a part moves nothing else, and that short skeletons are still one joint program.

The parts, stages and segments are taken apart on panda_tower3's 6-action skeleton (6 segments
of 10 steps); the driver is run on panda_tower4_blocked's 10 actions (segmented) and
panda_pick_place's 2 (one program). Real IPOPT, kinematics and distances; the one monkeypatch
only records the calls of solve_segments."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import pytest

import lgp
from lgp.refinement import driver
from lgp.refinement.driver import approach_checks, keyframe_bound
from lgp.refinement.layout import Layout
from lgp.refinement.named_rows import no_rows
from lgp.refinement.nlp import NlpOptions
from lgp.refinement.options import RefineOptions
from lgp.refinement.program import Candidates, Program, build_program, candidates
from lgp.refinement.segments import (
    SEGMENTED_ACTIONS,
    segment_approaches,
    segment_parts,
    segmented,
    solve_segments,
)
from lgp.refinement.stage import Part, held_outside, solve_stage

TOWER = "panda_tower3"
LONG = "panda_tower4_blocked"
SHORT = "panda_pick_place"
WINDOW = RefineOptions().path_window
HESSIAN = "flat-distances"  # what path_hessian("auto", ...) picks for a segment of tower-3


class Tower:
    """panda_tower3's skeleton with the driver's path layout, its candidate rows and parts."""

    def __init__(self, problem: Any) -> None:
        self.problem, self.world = problem, problem.world
        self.skeleton = lgp.read_skeleton(f"skeletons/{TOWER}.yaml", problem)
        self.switches, self.modes = problem.modes(self.skeleton)
        steps, substeps = problem.scene.options.steps, problem.scene.options.substeps
        n = len(self.skeleton)
        self.layout = Layout(n, steps, substeps, approach_checks(n, steps))
        self.cands = candidates(self.world, self.layout, self.modes, self.switches, WINDOW)
        self.parts = segment_parts(self.layout, self.cands)

    def program_args(self, layout: Layout | None = None) -> tuple:
        return self.world, layout or self.layout, self.modes, self.switches

    def approaches(self) -> list:
        refinement = self.problem.refinement
        return segment_approaches(*self.program_args(), dict(refinement.approach),
                                  dict(refinement.approach_axis))

    def bare_program(self) -> Program:
        """The path program without distance or named rows: its variable bounds, cheaply."""
        none = np.zeros(self.cands.margins.size, dtype=bool)
        return build_program(*self.program_args(), active=none, cands=self.cands, named=no_rows())


@pytest.fixture(scope="module")
def tower(loaded) -> Tower:  # type: ignore[no-untyped-def]
    return Tower(loaded(TOWER))


def _bound(problem: Any, skeleton: Any) -> driver.KeyframeBound:
    """The keyframe program's solution with lgp.solve's default options (the same seed)."""
    out = keyframe_bound(problem, skeleton, lgp.SolveOptions())
    assert out.feasible, out.reason()
    return out


@pytest.fixture(scope="module")
def warm(tower: Tower) -> np.ndarray:
    """Straight lines between the keyframes, seeded noise on the inner points, within the path
    program's bounds (so that a held value is its warm-start value, not a clipped one)."""
    steps, nq = tower.layout.steps, tower.world.nq
    bound = _bound(tower.problem, tower.skeleton)
    points = [bound.q[0]] + [a + (b - a) * s / steps for a, b in zip(bound.q[:-1], bound.q[1:])
                             for s in range(1, steps + 1)]
    x = np.concatenate(points)
    inner = np.repeat(~np.isin(np.arange(tower.layout.points), tower.layout.keyframes()), nq)
    x = x + np.random.default_rng(0).normal(scale=0.02, size=x.size) * inner
    prog = tower.bare_program()
    return np.clip(x, prog.lbx, prog.ubx)


def _solve_spied(problem: Any, skeleton: Any) -> tuple[Any, list[tuple[Layout, Any]]]:
    """lgp.solve of one skeleton, with the (layout, which) of every solve_segments call."""
    calls: list[tuple[Layout, Any]] = []
    real = driver.solve_segments

    def spy(*args: Any, **kwargs: Any) -> Any:
        calls.append((args[1], args[10] if len(args) > 10 else kwargs.get("which")))
        return real(*args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(driver, "solve_segments", spy)
        result = lgp.solve(problem, lgp.SolveOptions(), skeleton=skeleton)
    return result, calls


# ---- which skeletons are segmented ---------------------------------------------------------


def test_long_skeletons_are_segmented_and_short_ones_not() -> None:
    assert segmented(SEGMENTED_ACTIONS, 10) and not segmented(SEGMENTED_ACTIONS - 1, 10)
    assert segmented(SEGMENTED_ACTIONS + 4, 2)
    assert not segmented(SEGMENTED_ACTIONS, 1)  # a one-step segment has no inner point


# ---- segment_parts ---------------------------------------------------------------------------


def test_each_segment_frees_exactly_its_inner_points(tower: Tower) -> None:
    layout, parts = tower.layout, tower.parts
    assert len(parts) == layout.actions
    for j, part in enumerate(parts):
        assert part.free.shape == (layout.points,)
        inner = range(layout.keyframe(j) + 1, layout.keyframe(j + 1))
        assert np.flatnonzero(part.free).tolist() == list(inner)
    count = np.sum([p.free for p in parts], axis=0)
    keys = layout.keyframes()
    assert (count[keys] == 0).all()  # keyframes are held by every segment
    assert (np.delete(count, keys) == 1).all()  # every other point is free in exactly one


def _rows_by_check_point(layout: Layout, cands: Candidates, parts: list[Part]) -> tuple[int, int]:
    """Assert each candidate row is in the part of the segment its check point lies inside
    (CheckPoint.segments, not the index arithmetic of segment_parts) and in no other; rows at
    keyframes in none. Returns (rows at keyframes, rows at extra check points)."""
    checks = layout.check_points()
    uniform = layout.points + layout.substeps * (layout.points - 1)
    membership = np.array([p.rows for p in parts])  # (segments, candidates)
    at_keyframes = at_extra = 0
    for m, key in enumerate(cands.keys):
        c = checks[key[2]]
        if c.is_point and c.index % layout.steps == 0:
            assert not membership[:, m].any(), f"row {key} at a keyframe is in a part"
            at_keyframes += 1
            continue
        assert len(c.segments) == 1
        assert np.flatnonzero(membership[:, m]).tolist() == [c.segments[0]], key
        at_extra += key[2] >= uniform
    return at_keyframes, at_extra


def test_every_row_between_keyframes_is_in_exactly_one_part(tower: Tower) -> None:
    at_keyframes, at_extra = _rows_by_check_point(tower.layout, tower.cands, tower.parts)
    assert at_keyframes > 0 and at_extra > 0  # both kinds were there to be sorted
    assert all(p.rows.any() for p in tower.parts)


def test_a_densified_layout_is_split_the_same_way(tower: Tower) -> None:
    """The repair rounds' layouts: more substeps, extra check points where a cut was found."""
    layout = replace(tower.layout, substeps=3, extra=tower.layout.extra + (15.5, 29.95, 40.05))
    cands = candidates(*tower.program_args(layout), WINDOW)
    at_keyframes, at_extra = _rows_by_check_point(layout, cands, segment_parts(layout, cands))
    assert at_keyframes > 0 and at_extra > 0


def test_a_parts_rows_alone_are_evaluated_as_among_all_the_rows(tower: Tower, warm: np.ndarray) -> None:
    """Candidates.distances(x, among): the part's rows exactly as in the full evaluation, the
    others +inf (so no test on them can pass), from a cached evaluator per mask."""
    cands, full = tower.cands, tower.cands.distances(warm)
    for part in tower.parts[:3]:
        d = cands.distances(warm, part.rows)
        np.testing.assert_array_equal(d[part.rows], full[part.rows])
        assert np.isinf(d[~part.rows]).all()
        near = cands.near(warm, WINDOW, part.rows)
        np.testing.assert_array_equal(near, cands.near(warm, WINDOW) & part.rows)
    assert len(cands._subsets) == 3
    np.testing.assert_array_equal(cands.distances(warm, np.ones(full.size, dtype=bool)), full)


# ---- held_outside and solve_stage with a Part ------------------------------------------------


def test_held_points_get_equal_bounds_and_free_points_keep_theirs(tower: Tower) -> None:
    prog = tower.bare_program()
    lbx0, ubx0 = prog.lbx.copy(), prog.ubx.copy()
    rng = np.random.default_rng(3)
    lo, hi = np.nan_to_num(prog.lbx, neginf=-3.0), np.nan_to_num(prog.ubx, posinf=3.0)
    x = lo + (hi - lo) * rng.uniform(size=lo.size)
    free = tower.parts[2].free
    held = np.repeat(~free, prog.nq)
    out = held_outside(prog, x, free)
    np.testing.assert_array_equal(out.lbx[held], x[held])
    np.testing.assert_array_equal(out.ubx[held], x[held])
    np.testing.assert_array_equal(out.lbx[~held], prog.lbx[~held])
    np.testing.assert_array_equal(out.ubx[~held], prog.ubx[~held])
    assert (out.lbx[~held] < out.ubx[~held]).any()  # the free points are free
    np.testing.assert_array_equal(out.x0, x)
    np.testing.assert_array_equal(prog.lbx, lbx0)  # the program itself is not edited
    np.testing.assert_array_equal(prog.ubx, ubx0)
    # a held value beyond a joint limit is held at the limit (IPOPT refuses lbx > ubx)
    j = int(np.flatnonzero(held & np.isfinite(prog.ubx) & (prog.lbx < prog.ubx))[0])
    x[j] = prog.ubx[j] + 1.0
    assert held_outside(prog, x, free).lbx[j] == prog.ubx[j]


def test_a_stage_restricted_to_a_part_moves_nothing_else(tower: Tower, warm: np.ndarray) -> None:
    j = 2
    part = tower.parts[j]
    prog, res = solve_stage(*tower.program_args(), warm, RefineOptions(), HESSIAN, None, no_rows(), WINDOW,
                            tower.approaches()[j], tower.cands, part)
    assert res.success, (res.status, res.worst, res.violation)
    held = np.repeat(~part.free, tower.world.nq)
    np.testing.assert_array_equal(res.x[held], warm[held])  # bitwise: equal bounds, not a penalty
    assert np.abs(res.x[~held] - warm[~held]).max() > 1e-3  # while the free points did move
    assert prog.active is not None and not (prog.active & ~part.rows).any()  # only the part's rows
    d = tower.cands.distances(res.x)
    assert (d[part.rows] >= tower.cands.margins[part.rows] - 1e-6).all()  # every row of the part holds


def test_rows_left_out_that_end_violated_are_added_and_solved_again(tower: Tower, warm: np.ndarray) -> None:
    """Window 0: the program starts with the rows violated at the warm start only; the rows its
    solution then violates join it (measured on segment 4: 40 rows, then 45)."""
    j = 4
    part = tower.parts[j]
    first = tower.cands.near(warm, 0.0) & part.rows
    prog, res = solve_stage(*tower.program_args(), warm, RefineOptions(), HESSIAN, None, no_rows(), 0.0,
                            tower.approaches()[j], tower.cands, part)
    assert res.success and prog.active is not None
    assert prog.active.sum() > first.sum() and (prog.active >= first).all()  # rows added, none dropped
    d = tower.cands.distances(res.x)
    assert (d[part.rows] >= tower.cands.margins[part.rows] - 1e-6).all()


def test_solve_segments_solves_only_the_segments_asked(tower: Tower, warm: np.ndarray) -> None:
    """The repair rounds re-solve the segments a cut was found in, the others stay as they are."""
    _, res, failed = solve_segments(*tower.program_args(), warm, RefineOptions(), HESSIAN, None,
                                    tower.approaches(), WINDOW, [3])
    assert failed is None and res.success
    moved = np.repeat(tower.parts[3].free, tower.world.nq)
    np.testing.assert_array_equal(res.x[~moved], warm[~moved])
    assert np.abs(res.x[moved] - warm[moved]).max() > 1e-3


def test_a_failed_segment_stops_the_ones_after_it(tower: Tower, warm: np.ndarray) -> None:
    options = RefineOptions(nlp=NlpOptions(max_iter=0))  # no iteration: the noisy warm start fails
    _, res, failed = solve_segments(*tower.program_args(), warm, options, HESSIAN, None, tower.approaches(),
                                    WINDOW, [1, 4])
    assert failed == 1 and not res.success
    later = np.repeat(tower.parts[4].free, tower.world.nq)
    np.testing.assert_array_equal(res.x[later], warm[later])  # segment 4 was never solved


# ---- the driver: segmented for tower-4-blocked, one program for pick-and-place -------------------


def test_a_segmented_path_keeps_the_keyframe_programs_keyframes(loaded) -> None:  # type: ignore[no-untyped-def]
    problem = loaded(LONG)
    skeleton = lgp.read_skeleton(f"skeletons/{LONG}.yaml", problem)
    assert segmented(len(skeleton), problem.scene.options.steps), "no longer a long skeleton: pick another"
    result, calls = _solve_spied(problem, skeleton)
    assert result.status == "solved"
    best = result.best
    assert best.certificate is not None and best.certificate.ok, best.certificate.summary()
    assert calls and calls[0][1] is None  # the path stage solved every segment
    traj = best.trajectory
    np.testing.assert_array_equal(traj.q[traj.keyframes], _bound(problem, skeleton).q)  # exactly: held
    history = best.stages["path"].history  # the segments' IPOPT records, one after the other
    assert len(history["inf_pr"]) == len(history["obj"]) >= best.stages["path"].iterations


def test_a_short_skeleton_is_one_program_that_may_move_its_keyframes(loaded) -> None:  # type: ignore[no-untyped-def]
    problem = loaded(SHORT)
    skeleton = lgp.read_skeleton(f"skeletons/{SHORT}.yaml", problem)
    assert not segmented(len(skeleton), problem.scene.options.steps)
    result, calls = _solve_spied(problem, skeleton)
    assert result.status == "solved" and calls == []
    traj = result.best.trajectory
    first = _bound(problem, skeleton)
    assert np.abs(traj.q[traj.keyframes] - first.q).max() > 1e-4  # the joint program shortened the path


def test_a_joint_path_that_fails_is_solved_again_with_its_keyframes_held(
        loaded, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    """When the joint program of a short skeleton ends infeasible (here made to: its result is
    replaced by IPOPT's local-infeasibility verdict), the path is solved again segment by segment
    with the keyframes held at the keyframe program's solution, and that is certified."""
    problem = loaded(SHORT)
    skeleton = lgp.read_skeleton(f"skeletons/{SHORT}.yaml", problem)
    real = driver.solve_stage

    def failing(*args: Any, **kw: Any) -> Any:  # the joint path program only (keyframes: 1 step)
        prog, res = real(*args, **kw)
        if args[1].steps == 1:
            return prog, res
        return prog, replace(res, success=False, status="Infeasible_Problem_Detected", violation=0.03)

    monkeypatch.setattr(driver, "solve_stage", failing)
    result, calls = _solve_spied(problem, skeleton)
    assert result.status == "solved", result.reason
    best = result.best
    assert best.stages["path"].status == "Infeasible_Problem_Detected" and best.stages["path_held"].success
    assert best.certificate is not None and best.certificate.ok, best.certificate.summary()
    assert calls and calls[0][1] is None  # every segment
    traj = best.trajectory
    np.testing.assert_array_equal(traj.q[traj.keyframes], _bound(problem, skeleton).q)  # exactly: held


def _counted_runs(monkeypatch: pytest.MonkeyPatch) -> list[tuple[Any, Any]]:
    """Every (result, NlpOptions) of solve_program from now on."""
    from lgp.refinement import stage

    runs: list[tuple[Any, Any]] = []
    real = stage.solve_program

    def counted(prog: Any, options: Any) -> Any:
        res = real(prog, options)
        runs.append((res, options))
        return res

    monkeypatch.setattr(stage, "solve_program", counted)
    return runs


def test_a_run_stopped_unconverged_is_solved_once_more_with_the_fallback_hessian_when_recovering(
        tower: Tower, warm: np.ndarray, monkeypatch: pytest.MonkeyPatch) -> None:
    """A path stage that stops at IPOPT's iteration limit short of feasible is solved once more
    from where it stopped, with the limited-memory Hessian (recover=True, as the driver asks for
    paths); a keyframe-style stage (recover=False) gives up at once. Segment 1 of tower-3 at 6
    iterations (measured: 0.36 mm from feasible there); segment 2 at 3 (48 mm from feasible)."""
    from lgp.refinement import stage

    runs = _counted_runs(monkeypatch)
    options = RefineOptions(nlp=NlpOptions(max_iter=6))
    part = tower.parts[1]
    args = (*tower.program_args(), warm, options, HESSIAN, None, no_rows(), WINDOW, tower.approaches()[1],
            tower.cands, part)
    _, res = solve_stage(*args)
    assert len(runs) == 1 and not res.success and res.status == "Maximum_Iterations_Exceeded"
    runs.clear()
    _, again = solve_stage(*args, recover=True)
    # once more from where it stopped (then, if that is feasible but unconverged, its polish)
    assert runs[0][0].x.tolist() == res.x.tolist() and 2 <= len(runs) <= 3
    assert runs[0][1].hessian == HESSIAN and all(o.hessian == stage.FALLBACK_HESSIAN for _, o in runs[1:])
    assert runs[1][0].violation < runs[0][0].violation and again.violation < res.violation
    held = np.repeat(~part.free, tower.world.nq)
    np.testing.assert_array_equal(again.x[held], warm[held])
    runs.clear()
    far = RefineOptions(nlp=NlpOptions(max_iter=3))
    _, res = solve_stage(*tower.program_args(), warm, far, HESSIAN, None, no_rows(), WINDOW,
                         tower.approaches()[2], tower.cands, tower.parts[2], recover=True)
    assert runs[0][0].violation > 0.01 and len(runs) >= 2 and runs[1][1].hessian == stage.FALLBACK_HESSIAN


def test_a_feasible_unconverged_run_is_polished_with_the_fallback_hessian(
        tower: Tower, warm: np.ndarray, monkeypatch: pytest.MonkeyPatch) -> None:
    """A run stopped at its iteration limit but feasible is solved once more from itself with
    the limited-memory Hessian; the result is feasible either way (the polish, or what it
    started from). Segment 1 of tower-3 at 10 iterations (measured: feasible there, unconverged)."""
    from lgp.refinement import stage

    runs = _counted_runs(monkeypatch)
    options = RefineOptions(nlp=NlpOptions(max_iter=10))
    _, res = solve_stage(*tower.program_args(), warm, options, HESSIAN, None, no_rows(), WINDOW,
                         tower.approaches()[1], tower.cands, tower.parts[1])
    first = runs[0][0]
    assert first.status == "Maximum_Iterations_Exceeded" and first.success  # (a precondition of this test)
    assert len(runs) == 2 and runs[0][1].hessian == HESSIAN and runs[1][1].hessian == stage.FALLBACK_HESSIAN
    assert runs[1][0].x.tolist() != first.x.tolist()
    assert res.success


def _no_rows_near(self: Any, x: np.ndarray, window: float, among: np.ndarray | None = None) -> np.ndarray:
    """Candidates.near with no row near: an empty active set at first."""
    return np.zeros(self.margins.size, dtype=bool)


def test_a_solution_that_still_leaves_out_violated_rows_after_the_last_round_is_none(
        tower: Tower, warm: np.ndarray, monkeypatch: pytest.MonkeyPatch) -> None:
    """Segment 2 of tower-3 solved with no distance row at first (the active set made empty)
    ends with rows left out violated by centimetres. With no round left to add them, that is no
    solution, and its violation and worst block are theirs (they used to come back as a
    solution when the last round had found them); with the rounds, it is solved."""
    from lgp.refinement import stage
    from lgp.refinement.program import Candidates

    monkeypatch.setattr(Candidates, "near", _no_rows_near)
    args = (*tower.program_args(), warm, RefineOptions(), HESSIAN, None, no_rows(), WINDOW,
            tower.approaches()[2], tower.cands, tower.parts[2])
    monkeypatch.setattr(stage, "ROUNDS", 0)
    prog, res = solve_stage(*args)
    cands = prog.candidates
    assert cands is not None and prog.active is not None and not prog.active.any()
    short = (cands.margins - cands.distances(res.x))[tower.parts[2].rows].max()
    assert not res.success and res.worst == "collisions" and res.violation == pytest.approx(short)
    assert short > 0.005
    monkeypatch.setattr(stage, "ROUNDS", 2)
    prog, res = solve_stage(*args)
    assert res.success and prog.active is not None and prog.active.any()


def test_a_fresh_stage_that_went_through_bodies_is_solved_again_from_its_warm_start_with_their_rows(
        tower: Tower, warm: np.ndarray, monkeypatch: pytest.MonkeyPatch) -> None:
    """Segment 2 of tower-3 with no distance row at first and no round to add the missed ones
    ends more than THROUGH inside bodies whose rows were left out. Solved from a warm start
    (`fresh`), the stage is solved once more from it with every row of those pairs of bodies,
    and succeeds; from a solution (not fresh) it is not, and fails."""
    from lgp.refinement import stage
    from lgp.refinement.program import Candidates

    monkeypatch.setattr(Candidates, "near", _no_rows_near)
    monkeypatch.setattr(stage, "ROUNDS", 0)
    runs = _counted_runs(monkeypatch)
    args = (*tower.program_args(), warm, RefineOptions(), HESSIAN, None, no_rows(), WINDOW,
            tower.approaches()[2], tower.cands, tower.parts[2])
    _, res = solve_stage(*args, recover=True)
    assert not res.success and res.violation > stage.THROUGH and len(runs) == 1
    runs.clear()
    prog, res = solve_stage(*args, recover=True, fresh=True)
    assert res.success and len(runs) == 2 and prog.active is not None
    first = runs[0][0]
    cands = prog.candidates
    assert cands is not None
    deep = (cands.margins - cands.distances(first.x) > stage.THROUGH) & tower.parts[2].rows
    pairs = {cands.keys[i][:2] for i in np.flatnonzero(deep)}
    assert pairs and all(prog.active[i] for i, key in enumerate(cands.keys)
                         if key[:2] in pairs and tower.parts[2].rows[i])  # every row of those pairs
    np.testing.assert_array_equal(runs[1][0].x[np.repeat(~tower.parts[2].free, tower.world.nq)],
                                  warm[np.repeat(~tower.parts[2].free, tower.world.nq)])


def test_a_joint_path_cut_between_check_points_is_repaired_in_its_cut_segments_alone(loaded) -> None:  # type: ignore[no-untyped-def]
    """gantry_dual's joint path cuts a corner between its check points (the certificate finds
    it); the repair solves, with the keyframes held where the joint program put them, only the
    segments that were cut, densified: the keyframes and the other segments stay bitwise."""
    problem = loaded("gantry_dual")
    skeleton = lgp.read_skeleton("skeletons/gantry_dual.yaml", problem)
    assert not segmented(len(skeleton), problem.scene.options.steps)
    result, calls = _solve_spied(problem, skeleton)
    best = result.best
    assert result.status == "solved" and "path_dense" in best.stages, list(best.stages)
    assert best.certificate is not None and best.certificate.ok
    assert calls and all(which is not None for _, which in calls)  # only the cut segments
    cut = set(calls[0][1])
    steps, nq = problem.scene.options.steps, problem.world.nq
    joint = best.stages["path"].x.reshape(-1, nq)
    repaired = best.trajectory.q
    np.testing.assert_array_equal(repaired[::steps], joint[::steps])  # the keyframes: held
    for j in set(range(len(skeleton))) - cut:
        span = slice(j * steps, (j + 1) * steps + 1)
        np.testing.assert_array_equal(repaired[span], joint[span])
    assert np.abs(repaired - joint).max() > 1e-6  # the cut segments moved


def test_a_segmented_path_that_fails_is_solved_again_as_one_program(
        loaded, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    """panda_tower3 (6 actions) is segmented; when its held keyframes leave the path no way
    (here made to: the segments' result replaced by IPOPT's local-infeasibility verdict), a
    skeleton shorter than JOINT_AGAIN is solved again as one program, its keyframes free."""
    problem = loaded("panda_tower3")
    skeleton = lgp.read_skeleton("skeletons/panda_tower3.yaml", problem)
    assert segmented(len(skeleton), problem.scene.options.steps) and len(skeleton) < driver.JOINT_AGAIN
    real, failed = driver.solve_segments, []

    def failing(*args: Any, **kw: Any) -> Any:  # the first segmented run only
        prog, res, j = real(*args, **kw)
        if failed:
            return prog, res, j
        failed.append(True)
        return prog, replace(res, success=False, status="Infeasible_Problem_Detected", violation=0.03), 0

    monkeypatch.setattr(driver, "solve_segments", failing)
    result = lgp.solve(problem, lgp.SolveOptions(), skeleton=skeleton)
    assert result.status == "solved", result.reason
    best = result.best
    assert best.stages["path"].status == "Infeasible_Problem_Detected" and best.stages["path_joint"].success
    assert best.certificate is not None and best.certificate.ok, best.certificate.summary()
