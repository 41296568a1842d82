"""`lgp solve`, `lgp verify`, `lgp show`, `lgp check`, `lgp new`, `lgp batch`, `lgp report`,
`lgp bench`. Exit codes: 0 solved (verify: certified), 1 no solution within the limits (verify:
not certified), 2 bad input."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import NoReturn, TextIO

from lgp.bundled import models_dir
from lgp.errors import LgpError
from lgp.output_files import check_writable

DEFAULT_PROBLEM = models_dir() / "seed_lab"


EXIT_CODES = ("exit codes: 0 solved (verify: certified), 1 no solution within the limits (the reason names "
              "the limit), 2 bad input")


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (its default prints the whole usage) and defaults in the help."""

    def __init__(self, *args, **kwargs) -> None:  # type: ignore[no-untyped-def]
        kwargs.setdefault("formatter_class", argparse.ArgumentDefaultsHelpFormatter)
        kwargs.setdefault("epilog", EXIT_CODES)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"lgp: error: {message} (see {self.prog} --help)\n")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("lgp")
    except PackageNotFoundError:  # pragma: no cover - run from a source tree
        return "unknown"


def _parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="lgp", description="Logic-Geometric Programming task-and-motion planner")
    ap.add_argument("--version", action="version", version=f"lgp {_version()}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    s = sub.add_parser("solve", help="solve one problem (default: the bundled seed lab)")
    s.add_argument("problem", nargs="?", default=None, help="problem folder or problem.pddl")
    s.add_argument("--budget", type=float, default=60.0, help="wall-time budget [s]")
    s.add_argument("--top-k", type=int, default=1,
                   help="certified skeletons to find and rank by cost (failed ones listed too)")
    s.add_argument("--skeleton", help="solve this skeleton file instead of searching")
    s.add_argument("--json",
                   help="write the result JSON here (- : to standard output, instead of the report)")
    s.add_argument("--html", help="write a self-contained meshcat animation here (unsolved: best attempt)")
    s.add_argument("--show", action="store_true", help="then show it in a live meshcat viewer until Ctrl-C")
    s.add_argument("--seed", type=int, default=0, help="seed of the warm-start noise (≥ 0)")
    s.add_argument("--action-cost-weight", type=float, default=1.0,
                   help="weight of the domain's action costs (:action-costs) in the ranking cost, beside the "
                        "path cost (so a user can prefer fewer actions)")
    s.add_argument("--save-skeleton", help="write the skeleton found to this skeleton file")
    s.add_argument("--max-length", type=int, help="longest skeleton searched (default: shortest plan + 4)")
    s.add_argument("--max-open", type=int, default=100_000, help="cap on open search nodes (bounds memory)")
    s.add_argument("--max-memory", type=float, default=4.0, metavar="GB",
                   help="resident memory at which the solve stops with status capped [GB]")
    s.add_argument("--max-states", type=int, default=200_000,
                   help="cap on the states of the symbolic search (bounds its memory)")
    s.add_argument("-v", "--verbose", action="store_true",
                   help="one line per search event on standard error "
                        "(on a terminal, a live status line without it)")
    s.add_argument("--ipopt-log", action="store_true", help="show IPOPT's own output of every program solved")
    s.add_argument("--prefix-bounds", choices=("on-failure", "every-node"), default="on-failure",
                   help="solve prefix keyframe programs when a skeleton fails (default) or at every node")
    v = sub.add_parser("verify", help="re-certify a result JSON, whoever wrote it "
                                      "(exit 0 certified, 1 not, 2 bad input)")
    v.add_argument("problem", help="problem folder or problem.pddl the result solves")
    v.add_argument("result", help="result JSON (lgp solve --json)")
    w = sub.add_parser("show", help="show a result JSON in a live meshcat viewer until Ctrl-C")
    w.add_argument("result", help="result JSON (lgp solve --json; it names its robots' files)")
    w.add_argument("--open", action="store_true", help="also open the viewer in a web browser")
    w.add_argument("--speed", type=float, default=1.0, help="playback speed (1: the trajectory's own times)")
    b = sub.add_parser("batch", help="solve many problems, one JSON line each")
    b.add_argument("problems", nargs="+", help="problem folders, or folders searched for them (e.g. models)")
    b.add_argument("--jobs", type=int, default=1, help="problems solved in parallel")
    b.add_argument("--out", default="results.jsonl",
                   help="JSON lines file (appended, locked while the batch runs; "
                        "answered problems are skipped)")
    b.add_argument("--budget", type=float, default=60.0, help="wall-time budget per problem [s]")
    b.add_argument("--seed", type=int, default=0)
    b.add_argument("--seeds", type=int, default=1, help="seeds from --seed: one task per problem and seed")
    b.add_argument("--retry-failed", action="store_true",
                   help="solve again the problems whose newest record is error or budget")
    b.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler (e.g. tcp://host:8786)")
    r = sub.add_parser("report", help="an HTML page of plots of a batch's results file")
    r.add_argument("results", help="JSON lines file of lgp batch")
    r.add_argument("--out", default="report.html", help="HTML file to write")
    m = sub.add_parser("bench", help="median solve times of problems (not a test: compare within one run)")
    m.add_argument("problems", nargs="+", help="problem folders")
    m.add_argument("--repeat", type=int, default=5)
    m.add_argument("--seed", type=int, default=0)
    m.add_argument("--seeds", type=int, default=1,
                   help="seeds from --seed, each solved --repeat times "
                        "(IPOPT's iterations vary with the warm-start noise)")
    m.add_argument("--top-k", type=int, default=1, help="certified skeletons each search finds")
    m.add_argument("--budget", type=float, default=60.0, help="wall-time budget per solve [s]")
    c = sub.add_parser("check", help="load a problem, check its start and whether its goal is reachable "
                                     "symbolically, print its grounded sizes; solves nothing "
                                     "(exit 0 fine, 1 unreachable, 2 bad input)",
                       epilog="exit codes: 0 fine (or reachability undecided within the cap), 1 the goal "
                              "cannot be reached (symbolically, or a goal support floats), 2 bad input")
    c.add_argument("problem", help="problem folder, problem.pddl or a bundled problem's name")
    c.add_argument("--max-states", type=int, default=20_000,
                   help="cap on the symbolic states explored (beyond it: '≥ N (capped)')")
    n = sub.add_parser("new", help="write a working problem folder NAME/ (a Panda pick-place in the "
                                   "bundled blocks domain, every scene key commented) to edit",
                       epilog="exit codes: 0 written, 2 the folder exists already or its parent does not")
    n.add_argument("name", help="the folder to create (it must not exist)")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "solve":
            return _solve(args)
        if args.command == "verify":
            return _verify(args)
        if args.command == "show":
            from lgp.viz.live import serve, show_file

            serve(show_file(args.result, args.open, args.speed))
            return 0
        if args.command == "batch":
            from lgp.batch import run_batch

            return run_batch(args.problems, args.out, args.jobs, args.budget, args.seed, seeds=args.seeds,
                             retry_failed=args.retry_failed, scheduler=args.scheduler)
        if args.command == "report":
            from lgp.batch_report import write_report

            return write_report(args.results, args.out)
        if args.command == "bench":
            from lgp.bench import run_bench

            return run_bench(args.problems, args.repeat, args.seed, args.top_k, args.budget, args.seeds)
        if args.command == "check":
            from lgp.check import run_check

            return run_check(args.problem, args.max_states)
        if args.command == "new":
            from lgp.new_problem import write_problem

            folder = write_problem(args.name)
            print(f"wrote {folder}/problem.pddl and {folder}/scene.yaml; next: lgp check {folder}, "
                  f"lgp solve {folder}")
            return 0
    except LgpError as e:
        print(f"lgp: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lgp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of stdout went away (e.g. `lgp bench ... | head`)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return 2


def _solve(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    import lgp
    from lgp.progress_line import progress_for
    from lgp.refinement.nlp import NlpOptions
    from lgp.report import print_result

    nlp = NlpOptions(print_level=5) if args.ipopt_log else NlpOptions()
    options = lgp.SolveOptions(budget_s=args.budget, top_k=args.top_k, seed=args.seed,
                               max_length=args.max_length, max_open=args.max_open,
                               prefix_bounds=args.prefix_bounds, max_memory_gb=args.max_memory,
                               max_states=args.max_states, nlp=nlp,
                               action_cost_weight=args.action_cost_weight)
    for out in (args.json, args.html, args.save_skeleton):
        check_writable(out)
    problem = lgp.load(args.problem or DEFAULT_PROBLEM)
    skeleton = lgp.read_skeleton(args.skeleton, problem) if args.skeleton else None
    t_load = time.perf_counter() - t0
    progress = progress_for(sys.stderr, args.verbose, args.budget)
    try:
        result = lgp.solve(problem, options, skeleton=skeleton, progress=progress)
    finally:
        getattr(progress, "close", lambda: None)()
    result.times["load_s"] = t_load
    result.times["total_s"] = time.perf_counter() - t0
    report = sys.stderr if args.json == "-" else sys.stdout  # stdout is the JSON's then
    try:
        print_result(problem, result, file=report)
    except BrokenPipeError:  # `lgp solve | head`: still write the outputs and keep the exit code true
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    _write_outputs(args, problem, result, options, report)
    return 0 if result.status == "solved" else 1


def _verify(args: argparse.Namespace) -> int:
    """Certify a result file against its problem: print every check, the first failing one first."""
    import lgp
    from lgp.io.result_read import read_result, result_skeleton, result_trajectory
    from lgp.verify.certificate import certify

    problem = lgp.load(args.problem)
    data = read_result(args.result)
    skeleton = result_skeleton(problem, data, args.result)
    traj = result_trajectory(problem, skeleton, data, args.result)
    switches, _ = problem.modes(skeleton)
    cert = certify(problem.world, problem.refinement, traj, list(skeleton.states), switches,
                   problem.tolerances)
    for c in cert.failures() + [c for c in cert.checks if c.ok]:
        print(f"{'ok  ' if c.ok else 'FAIL'} {c.name}: {c.detail}")
    first = cert.failures()[0] if not cert.ok else None
    print("certified" if first is None else f"not certified: {first.name}: {first.detail}")
    return 0 if cert.ok else 1


def _write_outputs(args: argparse.Namespace, problem, result, options,  # type: ignore[no-untyped-def]
                   report: TextIO) -> None:
    from lgp.io.result_json import result_dict, write_result

    data = result_dict(problem, result, options)
    if args.json == "-":
        sys.stdout.write(json.dumps(data, indent=1) + "\n")
    elif args.json:
        write_result(args.json, data)
    if args.html:
        from lgp.viz.outcome import html_outcome

        print(html_outcome(problem, result, args.html, data), file=report)
    if args.save_skeleton and result.best is not None:
        from lgp.problem.skeleton_file import write_skeleton

        write_skeleton(args.save_skeleton, result.best.skeleton, problem.name)
    if getattr(args, "show", False):
        from lgp.viz.live import serve
        from lgp.viz.outcome import live_outcome

        vis = live_outcome(problem, result, data)
        if vis is not None:
            serve(vis)


if __name__ == "__main__":
    sys.exit(main())
