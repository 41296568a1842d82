"""`lgp solve`, `lgp verify`, `lgp batch`, `lgp bench`. Exit codes: 0 solved (verify: certified),
1 no solution (verify: not certified), 2 bad input."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from lgp.errors import LgpError

DEFAULT_PROBLEM = Path(__file__).resolve().parent.parent / "models" / "seed_lab"


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="lgp", description="Logic-Geometric Programming task-and-motion planner")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("solve", help="solve one problem (default: the bundled seed lab)")
    s.add_argument("problem", nargs="?", default=None, help="problem folder or problem.pddl")
    s.add_argument("--budget", type=float, default=60.0, help="wall-time budget [s]")
    s.add_argument("--top-k", type=int, default=1, help="certified skeletons to find and rank by cost (failed ones listed too)")
    s.add_argument("--skeleton", help="solve this skeleton file instead of searching")
    s.add_argument("--json", help="write the result JSON here")
    s.add_argument("--html", help="write a self-contained meshcat animation here")
    s.add_argument("--seed", type=int, default=0, help="seed of the warm-start noise")
    s.add_argument("--save-skeleton", help="write the skeleton found to this skeleton file")
    s.add_argument("--max-length", type=int, help="longest skeleton searched (default: shortest plan + 4)")
    s.add_argument("--max-open", type=int, default=100_000, help="cap on open search nodes (bounds memory)")
    s.add_argument("--prefix-bounds", choices=("on-failure", "every-node"), default="on-failure",
                   help="solve prefix keyframe programs when a skeleton fails (default) or at every node")
    v = sub.add_parser("verify", help="re-certify a result JSON, whoever wrote it (exit 0 certified, 1 not, 2 bad input)")
    v.add_argument("problem", help="problem folder or problem.pddl the result solves")
    v.add_argument("result", help="result JSON (lgp solve --json)")
    b = sub.add_parser("batch", help="solve many problems, one JSON line each")
    b.add_argument("problems", nargs="+", help="problem folders")
    b.add_argument("--jobs", type=int, default=1, help="problems solved in parallel")
    b.add_argument("--out", default="results.jsonl", help="JSON lines file (appended; finished problems are skipped)")
    b.add_argument("--budget", type=float, default=60.0, help="wall-time budget per problem [s]")
    b.add_argument("--seed", type=int, default=0)
    m = sub.add_parser("bench", help="median solve times of problems (not a test: compare within one run)")
    m.add_argument("problems", nargs="+", help="problem folders")
    m.add_argument("--repeat", type=int, default=5)
    m.add_argument("--seed", type=int, default=0)
    m.add_argument("--seeds", type=int, default=1,
                   help="seeds from --seed, each solved --repeat times (IPOPT's iterations vary with the warm-start noise)")
    m.add_argument("--top-k", type=int, default=1, help="certified skeletons each search finds")
    m.add_argument("--budget", type=float, default=60.0, help="wall-time budget per solve [s]")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "solve":
            return _solve(args)
        if args.command == "verify":
            return _verify(args)
        if args.command == "batch":
            from lgp.batch import run_batch

            return run_batch(args.problems, args.out, args.jobs, args.budget, args.seed)
        if args.command == "bench":
            from lgp.bench import run_bench

            return run_bench(args.problems, args.repeat, args.seed, args.top_k, args.budget, args.seeds)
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
    from lgp.report import print_result

    for out in (args.json, args.html, args.save_skeleton):
        _check_writable(out)
    problem = lgp.load(args.problem or DEFAULT_PROBLEM)
    t_load = time.perf_counter() - t0
    if args.budget < 0 or args.top_k < 1 or args.max_open < 1 or (args.max_length is not None and args.max_length < 0):
        raise lgp.InputError(None, "--budget must be ≥ 0, --top-k and --max-open ≥ 1, --max-length ≥ 0")
    options = lgp.SolveOptions(budget_s=args.budget, top_k=args.top_k, seed=args.seed,
                               max_length=args.max_length, max_open=args.max_open, prefix_bounds=args.prefix_bounds)
    skeleton = lgp.read_skeleton(args.skeleton, problem) if args.skeleton else None
    result = lgp.solve(problem, options, skeleton=skeleton)
    result.times["load_s"] = t_load
    result.times["total_s"] = time.perf_counter() - t0
    try:
        print_result(problem, result)
    except BrokenPipeError:  # `lgp solve | head`: still write the outputs and keep the exit code true
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    _write_outputs(args, problem, result, options)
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
    cert = certify(problem.world, problem.refinement, traj, list(skeleton.states), switches, problem.tolerances)
    for c in cert.failures() + [c for c in cert.checks if c.ok]:
        print(f"{'ok  ' if c.ok else 'FAIL'} {c.name}: {c.detail}")
    print("certified" if cert.ok else f"not certified: {cert.failures()[0].name}: {cert.failures()[0].detail}")
    return 0 if cert.ok else 1


def _check_writable(path: str | None) -> None:
    """Fail before solving, not after, when an output file cannot be written."""
    if path is None:
        return
    folder = Path(path).resolve().parent
    if not folder.is_dir():
        raise LgpError(f"{path}: cannot write: folder {folder} does not exist")


def _write_outputs(args: argparse.Namespace, problem, result, options) -> None:  # type: ignore[no-untyped-def]
    from lgp.io.result_json import result_dict, write_result

    data = result_dict(problem, result, options)
    if args.json:
        write_result(args.json, data)
    if args.html and result.best is not None:
        from lgp.viz import write_html

        write_html(data, args.html)
        print(f"animation {args.html}")
    if args.save_skeleton and result.best is not None:
        from lgp.problem.skeleton_file import write_skeleton

        write_skeleton(args.save_skeleton, result.best.skeleton, problem.name)


if __name__ == "__main__":
    sys.exit(main())
