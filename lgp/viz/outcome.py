"""What `lgp solve --html/--show` shows of an outcome: the solution, else the best failed attempt, else
nothing, with one line saying which."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lgp.viz.sources import attempt_data, attempt_note, best_attempt, goal_atoms


def shown_data(problem: Any, result: Any,
               data: dict[str, Any] | None = None) -> tuple[dict[str, Any] | None, str]:
    """(result dict to draw, or None; what it is): the solution (`data`, the result's dict, if given),
    else the best failed attempt with a trajectory, else None and why there is nothing to draw."""
    from lgp.io.result_json import result_dict

    if result.best is not None and result.best.trajectory is not None:
        return (data or result_dict(problem, result)) | {"goal": goal_atoms(problem)}, ""
    attempt = best_attempt(result)
    if attempt is not None:
        return attempt_data(problem, result, attempt) | {"goal": goal_atoms(problem)}, \
            f"of a failed attempt: {attempt_note(attempt)}"
    if not result.candidates:
        return None, f"no skeleton was refined ({result.status}: {result.reason})"
    first = result.candidates[0]
    return None, (f"no attempt has a trajectory: none of the {len(result.candidates)} skeleton(s) tried "
                  f"got a converged path; first: {attempt_note(first)}")


def html_outcome(problem: Any, result: Any, path: str | Path, data: dict[str, Any] | None = None) -> str:
    """Write the animation of what `shown_data` picks to `path` and return the line to print:
    "animation PATH", "animation PATH (of a failed attempt: ...)" or "no animation written to PATH: why"."""
    from lgp.viz.html_file import write_html

    shown, what = shown_data(problem, result, data)
    if shown is None:
        return f"no animation written to {path}: {what}"
    write_html(shown, path)
    return f"animation {path}" + (f" ({what})" if what else "")


def live_outcome(problem: Any, result: Any, data: dict[str, Any] | None = None) -> Any:
    """Show what `shown_data` picks in a new live viewer and return it (None, after printing why, when
    there is nothing to show)."""
    from lgp.viz.live import show

    shown, what = shown_data(problem, result, data)
    if shown is None:
        print(f"no live view: {what}")
        return None
    if what:
        print(f"live view {what}")
    return show(shown)
