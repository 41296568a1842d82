"""Caps on input, and reading a file within them: every answer to bad input is bounded in time and memory.

A problem file larger than its cap, a device or a fifo, a binary or UTF-16 file is refused with
one line before any parser sees it (a parser given /dev/zero reads until memory runs out; one
given 10 MB of PDDL runs for minutes). The caps are far above any real problem: the bundled
scenes and domains are 1-3 kB, the URDFs under 20 kB.

This module is neutral (it imports only lgp.errors): lgp.logic, lgp.geometry and lgp.problem
all read files through it.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from lgp.errors import InputError

KIB = 1024
#: largest YAML file (scene, refinement declaration, skeleton) [bytes]
MAX_YAML_BYTES = 128 * KIB
#: deepest nesting of YAML collections (the bundled files nest at most 4 deep)
MAX_YAML_DEPTH = 32
#: largest PDDL file (domain or problem) [bytes]
MAX_PDDL_BYTES = 128 * KIB
#: deepest nesting of PDDL parentheses (the bundled domains nest at most 5 deep)
MAX_PDDL_DEPTH = 64
#: most ground actions a task may have (an upper bound: type-compatible objects per parameter)
MAX_GROUND_ACTIONS = 20_000
#: largest URDF or SRDF file [bytes]
MAX_XML_BYTES = 4 * KIB * KIB
#: largest collision mesh a URDF may name [bytes]
MAX_MESH_BYTES = 64 * KIB * KIB
#: most path points per action of a scene (`options.steps`)
MAX_STEPS = 1000
#: most interpolated collision checks inside a step (`options.substeps`)
MAX_SUBSTEPS = 50
#: largest coordinate or size of a scene [m]
MAX_LENGTH = 1000.0
#: largest clearance or tolerance (margin, stack tolerance, approach, grasp depth) [m]
MAX_TOLERANCE = 1.0
#: most bodies (obstacles + objects), supports and robots of one scene, and actions of a skeleton file
MAX_BODIES = 1000
MAX_SUPPORTS = 1000
MAX_ROBOTS = 16
MAX_SKELETON_ACTIONS = 1000

_KINDS = ((stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a fifo"),
          (stat.S_ISSOCK, "a socket"), (stat.S_ISDIR, "a directory"))


def size_text(n: int) -> str:
    """`256 kB`, `4 MB` (binary units, as the caps are)."""
    return f"{n // (KIB * KIB)} MB" if n >= KIB * KIB and n % (KIB * KIB) == 0 else f"{n // KIB} kB"


def regular_file(path: str | Path, what: str) -> int:
    """The size of `path` [bytes] if it is a regular file (symlinks followed); InputError if it is
    missing, a folder, a device, a fifo or a socket. Never opens the file (a fifo would block)."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise InputError(path, "file not found") from None
    except OSError as e:
        raise InputError(path, f"cannot read: {e.strerror}") from None
    for test, kind in _KINDS:
        if test(info.st_mode):
            raise InputError(path, f"is {kind}, not a {what} file")
    return int(info.st_size)


def read_bytes(path: str | Path, cap: int, what: str) -> bytes:
    """At most `cap` bytes of a regular file; InputError if it is not one or is larger."""
    size = regular_file(path, what)
    too_big = InputError(path, f"{what} file larger than {size_text(cap)} (lgp reads at most {cap} bytes)")
    if size > cap:
        raise too_big
    try:
        with open(path, "rb") as f:
            data = f.read(cap + 1)  # a file that grew (or lies about its size) is still refused at once
    except OSError as e:
        raise InputError(path, f"cannot read: {e.strerror}") from None
    if len(data) > cap:
        raise too_big
    return data


def read_text(path: str | Path, cap: int, what: str) -> str:
    """The UTF-8 text of a regular file of at most `cap` bytes (a UTF-8 byte-order mark is dropped);
    InputError naming the file for anything else: missing, a device, too large, UTF-16, binary."""
    return decode(path, read_bytes(path, cap, what), what)


def decode(path: str | Path, data: bytes, what: str) -> str:
    """`data` as UTF-8 text, or an InputError that says what it is instead, with the line."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise InputError(path, f"not a UTF-8 text file (UTF-16: save the {what} file as UTF-8)")
    nul = data.find(b"\x00")
    if nul >= 0:
        raise InputError(path, f"not a UTF-8 text file (binary: a NUL byte at offset {nul})",
                         _line(data, nul))
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(path, f"not a UTF-8 text file (byte 0x{data[e.start]:02x} at offset {e.start})",
                         _line(data, e.start)) from None


def _line(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1
