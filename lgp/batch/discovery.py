"""Which of the paths given to `lgp batch` are problems.

A problem is a folder holding `problem.pddl` and `scene.yaml` (or a `.pddl` problem file given
by name, beside its `scene.yaml`). A folder without `problem.pddl` is searched recursively, so
`lgp batch models` finds every bundled problem; what is passed over is said, one line each, at
the highest folder that explains it (`models/robots: no problem.pddl below it`), so a
`models/*` glob that catches the robots and domains folders is no longer a failed batch.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from lgp.errors import InputError

PROBLEM_FILE = "problem.pddl"
SCENE_FILE = "scene.yaml"
EMPTY = f"no {PROBLEM_FILE} below it"


@dataclass
class Discovery:
    """The problems found (resolved paths, sorted, each once) and what was skipped, with why."""

    problems: list[Path] = field(default_factory=list)
    skipped: list[tuple[str, str]] = field(default_factory=list)

    def messages(self) -> list[str]:
        """One line per skipped path: `PATH: why`."""
        return [f"{path}: {why}" for path, why in self.skipped]


def discover(paths: list[str]) -> Discovery:
    """Problems under `paths`; a path that does not exist is bad input (InputError), not a skip."""
    found = Discovery()
    seen: set[Path] = set()
    for given in paths:
        p = _bundled(Path(given))
        if not p.exists():
            raise InputError(p, "no such file or folder")
        problems, skipped = _file(p) if p.is_file() else _folder(p, set())
        found.skipped += skipped
        for problem in problems:
            if problem not in seen:
                seen.add(problem)
                found.problems.append(problem)
    found.problems.sort()
    return found


def _bundled(p: Path) -> Path:
    """`p`, or when no such path exists, the bundled models (`models`) or a bundled problem by
    name (`panda_tower3`), so that `lgp batch models` works from an installed wheel too."""
    from lgp import bundled

    if p.exists() or len(p.parts) != 1:
        return p
    if p.name == "models":
        return bundled.models_dir()
    return bundled.problem_folder(p.name) or p


def problem_key(path: Path) -> Path:
    """The identity of a problem: its resolved folder, or its resolved file if it is not problem.pddl."""
    path = path.resolve()
    return path.parent if path.is_file() and path.name == PROBLEM_FILE else path


def _file(p: Path) -> tuple[list[Path], list[tuple[str, str]]]:
    """A file named on the command line: a problem if it is PDDL with a scene beside it."""
    if p.suffix != ".pddl":
        return [], [(str(p), "not a problem folder or .pddl problem file")]
    if not (p.parent / SCENE_FILE).is_file():
        return [], [(str(p), f"no {SCENE_FILE} beside it (a PDDL-only problem)")]
    return [problem_key(p)], []


def _folder(p: Path, visiting: set[Path]) -> tuple[list[Path], list[tuple[str, str]]]:
    """Problems in and below folder p; a subtree with no problem.pddl anywhere is one skip line, at
    its top."""
    real = p.resolve()
    if real in visiting:  # a symlink loop
        return [], [(str(p), "a link back to a folder above it")]
    if (p / PROBLEM_FILE).is_file():
        if not (p / SCENE_FILE).is_file():
            return [], [(str(p), f"{PROBLEM_FILE} but no {SCENE_FILE} (a PDDL-only problem)")]
        return [problem_key(p)], []
    problems: list[Path] = []
    skipped: list[tuple[str, str]] = []
    for child in sorted(c for c in p.iterdir() if c.is_dir() and not c.name.startswith(".")):
        found, passed = _folder(child, visiting | {real})
        problems += found
        skipped += passed
    if not problems and all(why == EMPTY for _, why in skipped):
        return [], [(str(p), EMPTY)]
    return problems, skipped
