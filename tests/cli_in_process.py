"""`lgp ARGS...` run in the test process (importable: tests/ holds the root conftest).

A subprocess pays 0.7-1.5 s of interpreter and import start-up per call; `lgp.cli.main` in
this process pays it once per session. What a user would see is kept: the exit code (also of
argparse's `SystemExit`), stdout, and stderr with the warnings lgp logs (which a fresh
process prints there through logging's last-resort handler). An exception that escapes
`main` fails the test, as a traceback on stderr would. A few tests still run the installed
console script in a subprocess (tests/cli/test_cli.py), to show that it works.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import subprocess
from collections.abc import Callable
from pathlib import Path


def lgp_cli(*args: str | Path, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """`lgp ARGS...` by `lgp.cli.main`, in the folder `cwd` if given."""
    from lgp.cli import main

    argv = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    handler = logging.StreamHandler(err)
    handler.setLevel(logging.WARNING)
    logging.getLogger().addHandler(handler)
    folder = Path.cwd()
    try:
        os.chdir(cwd or folder)
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = _exit_code(main, argv)
    finally:
        os.chdir(folder)
        logging.getLogger().removeHandler(handler)
    return subprocess.CompletedProcess(["lgp", *argv], code, out.getvalue(), err.getvalue())


def _exit_code(main: Callable[[list[str]], int], argv: list[str]) -> int:
    """`main(argv)`, or the code of the `SystemExit` it raises (argparse's usage errors)."""
    try:
        return main(argv)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else int(e.code is not None)
