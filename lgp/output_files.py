"""Checks before an output file is written: a command fails before its work, not after, when
it could not write its output (a folder, a missing folder, no permission)."""

from __future__ import annotations

import os
from pathlib import Path

from lgp.errors import LgpError


def check_writable(path: str | Path | None) -> None:
    """LgpError naming `path` when it cannot be written (None and "-", standard output, pass)."""
    if path is None or str(path) == "-":
        return
    target = Path(path)
    folder = target.resolve().parent
    if target.is_dir():
        raise LgpError(f"{path}: cannot write: it is a folder")
    if target.exists() and not target.is_file():
        raise LgpError(f"{path}: cannot write: not a regular file")
    if not folder.is_dir():
        raise LgpError(f"{path}: cannot write: folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (target.exists() and not os.access(target, os.W_OK)):
        raise LgpError(f"{path}: cannot write: permission denied")
