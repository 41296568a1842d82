"""`lgp report results.jsonl --out report.html`: one self-contained HTML page about a batch.

Four plots (matplotlib, Agg, embedded as base64 PNG, so the page needs no other file and no
network) and a table: the success rate per problem, the CDF of the time to the first certified
solution over all tasks, the costs per problem, and the best skeleton's stage times
(keyframes / path / certificate) per problem. A task is one (problem, seed); as everywhere in
`lgp batch`, its newest record is the one counted. matplotlib is imported only here, so
`import lgp` and the other commands do not pay for it. (`lgp/report.py` is something else:
the terminal summary of one `lgp solve`.)
"""

from __future__ import annotations

import base64
import html
import io
import statistics
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lgp.batch.results_file import newest, scan
from lgp.batch.worker import problem_name
from lgp.errors import InputError
from lgp.output_files import check_writable

#: the stage times of a record's "times" drawn, in pipeline order, with their legend labels
STAGES = (("keyframes_s", "keyframes"), ("path_s", "path"), ("certificate_s", "certificate"))


@dataclass
class ProblemRuns:
    """The newest record of each seed of one problem."""

    name: str
    records: list[dict[str, Any]] = field(default_factory=list)

    def solved(self) -> list[dict[str, Any]]:
        return [r for r in self.records if r["status"] == "solved"]

    def rate(self) -> float:
        return len(self.solved()) / len(self.records)


def write_report(results: str, out: str) -> int:
    """Write the report of the results file `results` to `out`; exit code 0 (InputError if unusable)."""
    found = scan(Path(results))
    if not Path(results).is_file() or not found.records:
        raise InputError(results, "no records (is this the --out file of lgp batch?)")
    check_writable(out)
    problems = group(list(newest(found.records).values()))
    Path(out).write_text(page(results, problems, found.torn))
    tasks = sum(len(p.records) for p in problems)
    print(f"report {out}: {len(problems)} problems, {tasks} tasks, "
          f"{sum(len(p.solved()) for p in problems)} solved")
    return 0


def group(records: list[dict[str, Any]]) -> list[ProblemRuns]:
    """Records by problem (its path), sorted by name."""
    by_path: dict[str, ProblemRuns] = {}
    for r in records:
        runs = by_path.setdefault(r["path"], ProblemRuns(str(r.get("problem") or problem_name(r["path"]))))
        runs.records.append(r)
    return sorted(by_path.values(), key=lambda p: (p.name, p.records[0]["path"]))


def first_solution_s(record: dict[str, Any]) -> float | None:
    """Time [s] from the solve's start to its first certified solution (None if it found none)."""
    if record["status"] != "solved":
        return None
    search = record.get("search") or {}
    t = search.get("first_s")
    return float(t) if t is not None else _float(record.get("times", {}).get("total_s"))


def _float(x: Any) -> float | None:
    return None if x is None else float(x)


def page(results: str, problems: list[ProblemRuns], torn: str | None) -> str:
    """The whole HTML document."""
    tasks = sum(len(p.records) for p in problems)
    solved = sum(len(p.solved()) for p in problems)
    note = f"<p>The file's last line is torn ({html.escape(torn)}) and was left out.</p>" if torn else ""
    figures = [("Success rate per problem", success_plot(problems)),
               ("Time to the first certified solution (all tasks)", first_solution_plot(problems)),
               ("Cost of the best solution per problem", cost_plot(problems)),
               ("Stage times of the best skeleton (median over solved seeds)", stage_plot(problems))]
    body = "\n".join(f"<h2>{html.escape(title)}</h2>\n<img alt=\"{html.escape(title)}\" src=\"data:image/png;"
                     f"base64,{png}\">" for title, png in figures)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lgp batch report: {html.escape(results)}</title>
<style>body{{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222}}
table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 8px;text-align:right}}
th,td:first-child,td:last-child{{text-align:left}}img{{max-width:100%}}</style></head><body>
<h1>lgp batch report</h1>
<p>{html.escape(results)}: {len(problems)} problems, {tasks} tasks (problem × seed, newest record each),
{solved} solved.</p>{note}
{table(problems)}
{body}
</body></html>
"""


def table(problems: list[ProblemRuns]) -> str:
    """One row per problem: tasks, solved, statuses, median first-solution time and cost, a reason."""
    header = ("<table><tr><th>problem</th><th>tasks</th><th>solved</th><th>statuses</th>"
              "<th>first solution [s]</th><th>cost</th><th>why not solved (one)</th></tr>")
    rows = [header]
    for p in problems:
        statuses = Counter(r["status"] for r in p.records)
        firsts = [t for t in map(first_solution_s, p.records) if t is not None]
        costs = [r["cost"] for r in p.solved() if r.get("cost") is not None]
        reason = next((r.get("reason") or "" for r in p.records if r["status"] != "solved"), "")
        rows.append(f"<tr><td>{html.escape(p.name)}</td><td>{len(p.records)}</td><td>{len(p.solved())}</td>"
                    f"<td>{html.escape(', '.join(f'{v} {k}' for k, v in sorted(statuses.items())))}</td>"
                    f"<td>{_median(firsts, '.2f')}</td><td>{_median(costs, '.4g')}</td>"
                    f"<td title=\"{html.escape(reason)}\">{html.escape(_short(reason))}</td></tr>")
    return "\n".join(rows + ["</table>"])


def _short(text: str, width: int = 120) -> str:
    """text cut to width characters (the table cell's tooltip has all of it)."""
    return text if len(text) <= width else text[: width - 1] + "…"


def _median(values: list[float], fmt: str) -> str:
    return format(statistics.median(values), fmt) if values else "–"


def _figure(rows: int) -> Any:
    """A matplotlib Figure (no pyplot, no GUI backend) tall enough for `rows` problems."""
    from matplotlib.figure import Figure

    return Figure(figsize=(8, max(2.5, 0.32 * rows + 1.3)), layout="constrained")


def _png(fig: Any) -> str:
    """The figure as base64 PNG, rendered by Agg."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    buf = io.BytesIO()
    FigureCanvasAgg(fig).print_png(buf)
    return base64.b64encode(buf.getvalue()).decode()


def success_plot(problems: list[ProblemRuns]) -> str:
    """Horizontal bars: the fraction of each problem's tasks solved, labelled `solved/tasks`."""
    fig = _figure(len(problems))
    ax = fig.add_subplot()
    names = [p.name for p in problems]
    ax.barh(names, [p.rate() for p in problems], color="#4c8c4a")
    for i, p in enumerate(problems):
        ax.text(min(p.rate(), 0.9) + 0.01, i, f"{len(p.solved())}/{len(p.records)}", va="center")
    ax.set_xlim(0, 1.08)
    ax.set_xlabel("fraction of seeds solved and certified")
    ax.invert_yaxis()
    return _png(fig)


def first_solution_plot(problems: list[ProblemRuns]) -> str:
    """The empirical CDF, over all tasks, of the time to the first solution: it ends at the success rate
    (dashed), as the tasks never solved count in the denominator."""
    fig = _figure(6)
    ax = fig.add_subplot()
    records = [r for p in problems for r in p.records]
    times = sorted(t for t in map(first_solution_s, records) if t is not None)
    if times:
        fractions = [(i + 1) / len(records) for i in range(len(times))]
        ax.step([times[0]] + times, [0.0] + fractions, where="post", color="#2a6fb0")
        ax.axhline(fractions[-1], color="grey", ls="--", lw=0.8)
        if times[-1] > 20 * times[0]:  # log time only when the times span decades
            from matplotlib.ticker import FormatStrFormatter

            ax.set_xscale("log")
            for axis in (ax.xaxis.set_major_formatter, ax.xaxis.set_minor_formatter):
                axis(FormatStrFormatter("%g"))
    else:
        ax.text(0.5, 0.5, "no task solved", ha="center", transform=ax.transAxes)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time to the first certified solution [s] (load excluded)")
    ax.set_ylabel(f"fraction of the {len(records)} tasks")
    ax.grid(True, alpha=0.3)
    return _png(fig)


def cost_plot(problems: list[ProblemRuns]) -> str:
    """Each solved task's cost as a dot on its problem's row, the median as a bar."""
    fig = _figure(len(problems))
    ax = fig.add_subplot()
    for i, p in enumerate(problems):
        costs = [float(r["cost"]) for r in p.solved() if r.get("cost") is not None]
        ax.scatter(costs, [i] * len(costs), color="#b05a2a", alpha=0.7, zorder=2)
        if costs:
            ax.plot([statistics.median(costs)] * 2, [i - 0.3, i + 0.3], color="black", lw=2)
    ax.set_yticks(range(len(problems)), [p.name for p in problems])
    ax.set_ylim(len(problems) - 0.5, -0.5)
    ax.set_xlabel("cost of the certified path (problem's own units; dots: seeds, bar: median)")
    ax.grid(True, axis="x", alpha=0.3)
    return _png(fig)


def stage_plot(problems: list[ProblemRuns]) -> str:
    """Stacked bars: the median keyframes, path and certificate times of each problem's solved tasks."""
    fig = _figure(len(problems))
    ax = fig.add_subplot()
    medians = defaultdict(list)
    for p in problems:
        for key, _ in STAGES:
            values = [float(r["times"][key]) for r in p.solved() if key in r.get("times", {})]
            medians[key].append(statistics.median(values) if values else 0.0)
    left = [0.0] * len(problems)
    for (key, label), colour in zip(STAGES, ("#2a6fb0", "#b05a2a", "#4c8c4a"), strict=True):
        ax.barh([p.name for p in problems], medians[key], left=left, label=label, color=colour)
        left = [a + b for a, b in zip(left, medians[key], strict=True)]
    ax.invert_yaxis()
    ax.set_xlabel("time [s]")
    fig.legend(loc="outside upper center", ncols=len(STAGES))
    return _png(fig)
