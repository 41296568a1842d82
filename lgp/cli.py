"""`lgp solve` and `lgp batch`. Exit codes: 0 solved and certified, 1 no solution, 2 bad input."""

from __future__ import annotations

import argparse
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
    s.add_argument("--top-k", type=int, default=3, help="candidates kept in the result")
    s.add_argument("--skeleton", help="solve this skeleton file instead of searching")
    s.add_argument("--json", help="write the result JSON here")
    s.add_argument("--html", help="write a self-contained meshcat animation here")
    s.add_argument("--seed", type=int, default=0, help="seed of the warm-start noise")
    return ap


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "solve":
            return _solve(args)
    except LgpError as e:
        print(f"lgp: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lgp: interrupted", file=sys.stderr)
        return 130
    return 2


def _solve(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    import lgp
    from lgp.report import print_result

    problem = lgp.load(args.problem or DEFAULT_PROBLEM)
    t_load = time.perf_counter() - t0
    options = lgp.SolveOptions(budget_s=args.budget, top_k=args.top_k, seed=args.seed)
    skeleton = lgp.read_skeleton(args.skeleton, problem) if args.skeleton else None
    result = lgp.solve(problem, options, skeleton=skeleton)
    result.times["load_s"] = t_load
    print_result(problem, result)
    if args.json:
        from lgp.io.result_json import result_dict, write_result

        write_result(args.json, result_dict(problem, result))
    return 0 if result.status == "solved" else 1


if __name__ == "__main__":
    sys.exit(main())
