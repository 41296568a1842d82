"""Helpers of the bad-input tests: copies of bundled problems to mutate, a per-call time limit,
a check that nothing was written, and the contract every answer to bad input must keep.

The contract (issue 12): `lgp.load` (and `lgp.read_skeleton`) either succeeds or raises
`lgp.InputError` whose text is one line starting with the file at fault; never another
exception, never a hang, and no file written.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import lgp

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
SKELETONS = REPO / "skeletons"
#: every answer to bad input comes within this [s] (the issue's bound)
ANSWER_S = 5.0


class Hang(BaseException):
    """Raised by `within` when a call runs past its limit (a BaseException: no `except Exception`
    in lgp may turn it into an answer)."""


@contextlib.contextmanager
def within(seconds: float = ANSWER_S) -> Iterator[None]:
    """Interrupt the body with Hang after `seconds` of wall time (SIGALRM; main thread only)."""

    def alarm(signum: int, frame: Any) -> None:
        raise Hang(f"no answer within {seconds} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def copy_problem(name: str, into: Path) -> Path:
    """models/<name> copied to into/<name>, with models/robots and models/domains beside it, so
    the scene's relative `domain` and `urdf` paths resolve inside `into` (mutate the copy only)."""
    for shared in ("robots", "domains"):
        if not (into / shared).exists():
            shutil.copytree(MODELS / shared, into / shared)
    dest = into / name
    shutil.copytree(MODELS / name, dest)
    return dest


def domain_files(folder: Path) -> tuple[Path, Path]:
    """(domain.pddl, refinement.yaml) of a copied problem: beside it or in its `domain` folder."""
    import yaml

    domain = yaml.safe_load((folder / "scene.yaml").read_text()).get("domain", ".")
    where = folder / domain
    if not where.is_dir():  # a domain's name (`domain: blocks`): the copy in domains/ beside the problem
        where = folder.parent / "domains" / domain
    where = where.resolve()
    return where / "domain.pddl", where / "refinement.yaml"


def snapshot(root: Path) -> dict[str, tuple[int, int]]:
    """Every file under `root` with its size and modification time (to see that nothing was written)."""
    out = {}
    for dirpath, _, names in os.walk(root):
        for n in names:
            st = os.lstat(os.path.join(dirpath, n))
            out[os.path.join(dirpath, n)] = (st.st_size, st.st_mtime_ns)
    return out


@contextlib.contextmanager
def nothing_written(root: Path) -> Iterator[None]:
    """Assert that the body writes nothing under `root` nor in the working folder (run in an empty one)."""
    before = snapshot(root)
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as work:
        os.chdir(work)
        try:
            yield
        finally:
            os.chdir(cwd)
        assert os.listdir(work) == [], f"files written in the working folder: {os.listdir(work)}"
    assert snapshot(root) == before, "a problem file was written or removed"


def assert_one_line_naming(error: lgp.InputError, under: Path | None = None) -> str:
    """The error's text is one line `FILE[:LINE]: what`; FILE lies under `under` (when given): a file
    of the copied problem, existing or missing."""
    text = str(error)
    assert "\n" not in text and "\r" not in text, text
    assert error.path is not None, text
    assert text.startswith(error.path), text
    assert error.reason and len(text) < 1000, text
    if under is not None:
        assert Path(error.path).resolve().is_relative_to(under.resolve()), (error.path, text)
    return text


def answer(call: Callable[[], Any], under: Path | None = None) -> Any:
    """`call()` within ANSWER_S: its value, or the InputError it raised (checked against the contract)."""
    try:
        with within():
            return call()
    except lgp.InputError as e:
        assert_one_line_naming(e, under)
        return e
