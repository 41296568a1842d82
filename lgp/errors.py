"""One error hierarchy for misuse and bad input; planning outcomes are results, not errors."""

from __future__ import annotations

from pathlib import Path


class LgpError(Exception):
    """Base of every error lgp raises on purpose."""


class InputError(LgpError):
    """A problem file is missing or wrong; the message names the file, the line where known, and what."""

    def __init__(self, path: str | Path | None, message: str, line: int | None = None) -> None:
        self.path = None if path is None else str(path)
        self.line = line
        self.reason = message
        where = "" if self.path is None else (f"{self.path}:{line}: " if line else f"{self.path}: ")
        super().__init__(f"{where}{message}")

    def __reduce__(self) -> tuple[type, tuple[str | None, str, int | None]]:
        """Pickled with its parts (a worker process's error reaches the parent whole)."""
        return (type(self), (self.path, self.reason, self.line))


class OptionError(LgpError, ValueError):
    """An option out of its range or not one of its choices (API and CLI alike)."""
