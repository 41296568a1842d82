"""Fixtures shared by the end-to-end tests: the repository's models, each bundled problem loaded
and solved once per session, and the `timing` marker kept out of the default run.

Solving is what makes the suite slow, and many files check the same solve (the outside
re-check, the search, the manipulation and verify tests all solve panda_pick_place with the
default options). `solved(name, **options)` solves a problem once per session and per options;
`refined(name, skeleton_file)` likewise for a skeleton file. `lgp.solve` is deterministic for
given options (tests/search/test_search.py checks that), so sharing changes no answer. The
shared results are read-only: their trajectory arrays refuse writes, so a test that edits one
must copy it first (`traj.q.copy()`, `dataclasses.replace`, `copy.deepcopy` of a result dict).
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[1]
MODELS = REPO / "models"
SKELETONS = REPO / "skeletons"
SEED_LAB = MODELS / "seed_lab"


# ---------------------------------------------------------------- wall-clock tests


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Tests marked `timing` assert wall-clock times, which 2 shared cores make flaky: they run
    only when the `-m` expression names them (`-m timing`) and are deselected otherwise (so
    `-m "not slow"` leaves them out too)."""
    if "timing" in (config.getoption("markexpr") or ""):
        return
    timed = [item for item in items if item.get_closest_marker("timing")]
    if timed:
        config.hook.pytest_deselected(items=timed)
        items[:] = [item for item in items if not item.get_closest_marker("timing")]


# ---------------------------------------------------------------- problems solved once per session


def folder_of(name: str | Path) -> Path:
    """A bundled problem's folder (`models/<name>`), or `name` itself when it is a path."""
    path = Path(name)
    return path if path.is_absolute() else MODELS / path


def _read_only(result: Any) -> Any:
    """`result` with the arrays of its candidates' trajectories made read-only."""
    for sol in result.candidates:
        traj = sol.trajectory
        if traj is not None:
            for array in (traj.t, traj.q, *traj.frames.values()):
                array.setflags(write=False)
    return result


class Solves:
    """Problems loaded once and solves run once per session, keyed by the problem's folder,
    the skeleton file (None: the tree search) and the `SolveOptions`."""

    def __init__(self) -> None:
        self._problems: dict[Path, Any] = {}
        self._results: dict[tuple[Path, str | None, Any], Any] = {}

    def problem(self, name: str | Path) -> Any:
        """`lgp.load` of the problem, shared: do not edit it."""
        import lgp

        folder = folder_of(name)
        if folder not in self._problems:
            self._problems[folder] = lgp.load(folder)
        return self._problems[folder]

    def result(self, name: str | Path, skeleton_file: str | None, options: dict[str, Any]) -> Any:
        """`lgp.solve` of the problem with `SolveOptions(**options)`: by search, or of the
        skeleton in `skeletons/<skeleton_file>.yaml` when one is named."""
        import lgp

        key = (folder_of(name), skeleton_file, lgp.SolveOptions(**options))
        if key not in self._results:
            problem = self.problem(name)
            skeleton = None
            if skeleton_file is not None:
                skeleton = lgp.read_skeleton(SKELETONS / f"{skeleton_file}.yaml", problem)
            self._results[key] = _read_only(lgp.solve(problem, key[2], skeleton=skeleton))
        return self._results[key]


@pytest.fixture(scope="session")
def solves() -> Solves:
    return Solves()


@pytest.fixture(scope="session")
def loaded(solves: Solves) -> Callable[[str | Path], Any]:
    """`loaded(name)`: `lgp.load(models/<name>)` (or of the folder `name`), once per session."""
    return solves.problem


@pytest.fixture(scope="session")
def solved(solves: Solves) -> Callable[..., Any]:
    """`solved(name, **options)`: `lgp.solve(loaded(name), SolveOptions(**options))` by the tree
    search, once per session per (problem, options). Read-only: copy before editing."""

    def get(name: str | Path, **options: Any) -> Any:
        return solves.result(name, None, options)

    return get


@pytest.fixture(scope="session")
def refined(solves: Solves) -> Callable[..., Any]:
    """`refined(name, skeleton_file=name, **options)`: `lgp.solve` of `loaded(name)` given the
    skeleton in `skeletons/<skeleton_file>.yaml` (no search), once per session. Read-only."""

    def get(name: str, skeleton_file: str | None = None, **options: Any) -> Any:
        return solves.result(name, skeleton_file or name, options)

    return get


# ---------------------------------------------------------------- the seed lab


@pytest.fixture
def make_lab(tmp_path: Path) -> Callable[[str], Path]:
    """Factory: `make_lab(name)` copies models/seed_lab to tmp_path/name, with models/robots
    beside it so the scene's `../robots/point_xy/point_xy.urdf` still resolves. Edit the copy,
    never the original."""

    def make(name: str = "lab") -> Path:
        robots = tmp_path / "robots"
        if not robots.exists():
            shutil.copytree(MODELS / "robots", robots)
        lab = tmp_path / name
        shutil.copytree(SEED_LAB, lab)
        return lab

    return make


# (these ask for `solves`, never for `solved` or `refined`: a test module may define its own
# fixture of that name, and pytest would hand it to them)


@pytest.fixture(scope="session")
def seed_lab_problem(solves: Solves):  # type: ignore[no-untyped-def]
    return solves.problem("seed_lab")


@pytest.fixture(scope="session")
def seed_lab_result(solves: Solves):  # type: ignore[no-untyped-def]
    """`lgp.solve` of the seed lab with the default options, solved once per session (read-only)."""
    return solves.result("seed_lab", None, {})
