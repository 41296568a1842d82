"""The JSON-lines results file of a batch: locked, repaired, appended durably, read newest-wins.

Why each rule: a record is one `os.write` of the whole line then `fsync`, so a crash or
`kill -9` leaves at most one torn line, at the end; that line is cut away before the next batch
appends (else the next record would be glued to it and both lost) and its problem is re-run.
Two batches on one file would each solve and write every problem, so a batch holds
`flock(LOCK_EX | LOCK_NB)` on the file for its whole run and a second one stops at once.
Records are never rewritten: the newest record of a (path, seed) is the one that counts.
"""

from __future__ import annotations

import fcntl
import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lgp.errors import InputError, LgpError

#: (resolved problem path, seed): what one record answers
Key = tuple[str, int]


def record_key(record: dict[str, Any]) -> Key:
    """The (path, seed) a record answers (records written before seeds were recorded: seed 0)."""
    return str(record["path"]), int(record.get("seed") or 0)


@dataclass
class Scan:
    """A results file read line by line: the records, where the intact part ends, what is wrong."""

    records: list[dict[str, Any]]
    intact_bytes: int
    torn: str | None = None
    """why the last line is torn (None if it is not)"""
    bad_lines: tuple[int, ...] = ()
    """numbers of earlier lines that are no record (ignored, left in place)"""


def scan(path: Path) -> Scan:
    """Read every record of `path`; a missing file has none. Raises InputError if it is no file."""
    if not path.exists():
        return Scan([], 0)
    if not path.is_file():
        raise InputError(path, "not a file")
    records: list[dict[str, Any]] = []
    bad: list[int] = []
    offset = last_start = 0
    last: tuple[bytes, dict[str, Any] | None] | None = None
    with path.open("rb") as f:
        for number, line in enumerate(f, start=1):
            if last is not None:  # the line before is not the last one: keep it or list it as bad
                _keep(last[1], number - 1, records, bad)
            last, last_start = (line, _record(line)), offset
            offset += len(line)
    if last is None:
        return Scan([], 0)
    line, record = last
    if line.endswith(b"\n") and record is not None:
        return Scan(records + [record], offset, None, tuple(bad))
    torn = "not a JSON record" if line.endswith(b"\n") else (
        "cut off mid-record" if record is None else "no newline at its end")
    return Scan(records, last_start, torn, tuple(bad))


def _keep(record: dict[str, Any] | None, number: int, records: list[dict[str, Any]], bad: list[int]) -> None:
    if record is None:
        bad.append(number)
    else:
        records.append(record)


def newest(records: list[dict[str, Any]]) -> dict[Key, dict[str, Any]]:
    """The last record of each (path, seed): a later record replaces an earlier one."""
    return {record_key(r): r for r in records}


def _record(line: bytes) -> dict[str, Any] | None:
    """The record on one line, or None if the line is not a JSON object with a path and a status."""
    try:
        data = json.loads(line)
    except ValueError:
        return None
    ok = isinstance(data, dict) and isinstance(data.get("path"), str) and isinstance(data.get("status"), str)
    return data if ok else None


@contextmanager
def locked(path: str | Path) -> Iterator[ResultsFile]:
    """The results file at `path`, opened for appending and exclusively locked until the block ends."""
    path = Path(path)
    fd = _open_locked(path)
    try:
        yield ResultsFile(path, fd)
    finally:
        os.close(fd)  # releases the lock


def _open_locked(path: Path) -> int:
    """A descriptor of path (created if new) holding its exclusive lock; LgpError if another has it."""
    if not path.parent.is_dir():
        raise InputError(path, f"cannot write: folder {path.parent} does not exist")
    created = not path.exists()
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_APPEND, 0o644)
    except OSError as e:
        raise InputError(path, f"cannot open for appending: {e.strerror}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise LgpError(f"{path}: locked by another batch writing to it (wait for it, or choose another "
                       "--out)") from None
    if created:
        _fsync_folder(path.parent)
    return fd


@dataclass
class ResultsFile:
    """The results file of the running batch, through a descriptor that holds its lock."""

    path: Path
    fd: int

    def read(self) -> tuple[list[dict[str, Any]], list[str]]:
        """The records, after cutting away a torn last line; with one message per repair or bad line."""
        found = scan(self.path)
        notes = [f"{self.path}:{n}: not a JSON record, ignored" for n in found.bad_lines]
        if found.torn is not None:
            size = os.fstat(self.fd).st_size
            os.ftruncate(self.fd, found.intact_bytes)
            os.fsync(self.fd)
            notes.append(f"{self.path}: repaired a torn last line ({found.torn}): "
                         f"cut {size - found.intact_bytes} bytes; its problem counts as unanswered")
        return found.records, notes

    def append(self, record: dict[str, Any]) -> None:
        """Append one record as one line, durably: a single write of the whole line, then fsync."""
        line = (json.dumps(record, default=str) + "\n").encode()
        view = memoryview(line)
        while view:  # one write, unless the kernel takes less (a full disk): then the rest follows
            view = view[os.write(self.fd, view):]
        os.fsync(self.fd)


def _fsync_folder(folder: Path) -> None:
    """Make a new file's name durable, not only its content."""
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
