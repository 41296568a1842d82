"""`lgp batch`: solve many problems, appending one JSON line per problem as soon as it ends,
so an interrupted batch keeps what it finished and a rerun skips it."""

from __future__ import annotations

import json
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any


def solve_one(path: str, budget: float, seed: int) -> dict[str, Any]:
    """The result dict of one problem; bad input and crashes become status "error"."""
    import lgp
    from lgp.io.result_json import result_dict

    t0 = time.perf_counter()
    try:
        problem = lgp.load(path)
        options = lgp.SolveOptions(budget_s=budget, seed=seed)
        result = lgp.solve(problem, options)
        data = result_dict(problem, result, options)
    except lgp.LgpError as e:
        data = {"problem": Path(path).name, "status": "error", "reason": str(e), "certified": False}
    except Exception as e:  # noqa: BLE001 — one broken problem must not end the batch
        data = {"problem": Path(path).name, "status": "error", "reason": f"internal error: {e!r}", "certified": False}
    data["path"] = path
    data.setdefault("times", {})["wall_s"] = time.perf_counter() - t0
    return data


def finished(out: Path) -> set[str]:
    """Problem paths already in the results file (a torn last line is ignored)."""
    done = set()
    if out.is_file():
        for line in out.read_text().splitlines():
            try:
                done.add(json.loads(line)["path"])
            except (ValueError, KeyError):
                continue
    return done


def run_batch(problems: list[str], out: str, jobs: int, budget: float, seed: int) -> int:
    """Exit 0 if every problem solved, 1 otherwise."""
    from tqdm import tqdm

    path = Path(out)
    todo = [p for p in problems if p not in finished(path)]
    statuses: list[str] = []
    with path.open("a") as f, tqdm(total=len(todo), unit="problem") as bar, \
            ProcessPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(solve_one, p, budget, seed): p for p in todo}
        for fut in as_completed(futures):
            data = fut.result()
            f.write(json.dumps(data) + "\n")
            f.flush()
            statuses.append(data["status"])
            bar.set_postfix_str(f"{data['problem']}: {data['status']}")
            bar.update()
    skipped = len(problems) - len(todo)
    print(f"{statuses.count('solved')}/{len(todo)} solved" + (f", {skipped} already in {out}" if skipped else ""))
    return 0 if all(s == "solved" for s in statuses) else 1
