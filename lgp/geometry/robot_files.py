"""Checking a robot's URDF and SRDF before Pinocchio reads them, and Pinocchio's errors made one line.

Pinocchio (urdfdom) answers a file that is not XML, or a URDF without links, with a ValueError
and several lines printed straight to the process's stderr; a URDF that is /dev/zero would be
read for ever. Here each file is read within its cap (lgp.input_files), parsed as XML (no
entity declarations: they can expand without bound) and checked for what a robot needs, so
the one line names the file at fault; what Pinocchio still refuses is caught with its stderr.
"""

from __future__ import annotations

import contextlib
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

from lgp.errors import InputError
from lgp.geometry.robot import RobotError
from lgp.input_files import MAX_MESH_BYTES, MAX_XML_BYTES, read_text, regular_file, size_text


def check_urdf(robot: str, path: str, package_dirs: list[str]) -> None:
    """A readable URDF: XML with a <robot> root, at least one <link>, collision meshes that exist
    as regular files within the mesh cap (those lgp can locate; Pinocchio judges the rest)."""
    text, root = _xml(robot, path, "URDF")
    if root.tag != "robot":
        raise RobotError(f"robot {robot}: not a URDF: the root element is <{root.tag}>, not <robot>",
                         robot, path, 1)
    if root.find("link") is None:
        raise RobotError(f"robot {robot}: the URDF has no <link> element", robot, path)
    for mesh in root.findall("link/collision/geometry/mesh"):
        _check_mesh(robot, path, text, mesh.get("filename") or "", package_dirs)


def check_srdf(robot: str, path: str) -> None:
    """A readable SRDF: XML with a <robot> root."""
    _, root = _xml(robot, path, "SRDF")
    if root.tag != "robot":
        raise RobotError(f"robot {robot}: not an SRDF: the root element is <{root.tag}>, not <robot>",
                         robot, path, 1)


def _xml(robot: str, path: str, what: str) -> tuple[str, ET.Element]:
    try:
        text = read_text(path, MAX_XML_BYTES, what)
    except InputError as e:
        raise RobotError(f"robot {robot}: {e.reason}", robot, path, e.line) from None
    if re.search(r"<!ENTITY", text):
        raise RobotError(f"robot {robot}: {what} declares XML entities (<!ENTITY), which lgp does not expand",
                         robot, path, text.count("\n", 0, text.find("<!ENTITY")) + 1)
    try:
        return text, ET.fromstring(text)
    except ET.ParseError as e:
        line = e.position[0] if e.position else None
        message = re.sub(r": line \d+, column \d+$", "", str(e))
        raise RobotError(f"robot {robot}: not a valid {what} (XML: {message})", robot, path, line) from None


def _check_mesh(robot: str, urdf: str, text: str, filename: str, package_dirs: list[str]) -> None:
    line = text.count("\n", 0, max(text.find(filename), 0)) + 1 if filename else None
    if not filename:
        raise RobotError(f"robot {robot}: a collision <mesh> has no filename", robot, urdf, line)
    path = _mesh_path(filename, package_dirs)
    if path is None:
        raise RobotError(f"robot {robot}: collision mesh {filename} not found "
                         f"(looked in {', '.join(package_dirs)})", robot, urdf, line)
    try:
        size = regular_file(path, "mesh")
    except InputError as e:
        raise RobotError(f"robot {robot}: collision mesh {path}: {e.reason}", robot, urdf, line) from None
    if size > MAX_MESH_BYTES:
        raise RobotError(f"robot {robot}: collision mesh {path} is larger than {size_text(MAX_MESH_BYTES)}",
                         robot, urdf, line)


def _mesh_path(filename: str, package_dirs: list[str]) -> str | None:
    """Where Pinocchio finds a mesh: package://P under a package folder, file://, absolute, or
    relative to a package folder (the URDF's own is one)."""
    name = filename.removeprefix("file://")
    if name.startswith("package://"):
        candidates = [Path(d) / name.removeprefix("package://") for d in package_dirs]
    elif os.path.isabs(name):
        candidates = [Path(name)]
    else:
        candidates = [Path(d) / name for d in package_dirs]
    return next((str(c) for c in candidates if c.exists()), None)


@contextlib.contextmanager
def pinocchio_errors(robot: str, path: str, what: str) -> Iterator[None]:
    """Run Pinocchio: its ValueError or RuntimeError becomes a RobotError naming `path`, and what
    urdfdom prints to the process's stderr meanwhile becomes part of the message, not noise."""
    with tempfile.TemporaryFile() as captured:
        saved = os.dup(2)
        os.dup2(captured.fileno(), 2)
        try:
            yield
        except (ValueError, RuntimeError, IndexError) as e:
            os.dup2(saved, 2)
            captured.seek(0)
            printed = _first_error(captured.read().decode("utf-8", "replace"))
            reason = " ".join(str(e).split()) or type(e).__name__
            raise RobotError(f"robot {robot}: Pinocchio cannot read the {what}: {reason}"
                             f"{' (' + printed + ')' if printed else ''}", robot, path) from None
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def _first_error(printed: str) -> str:
    """The first 'Error: ...' line urdfdom printed, without its source location."""
    for line in printed.splitlines():
        if line.strip().startswith("Error:"):
            return " ".join(line.split()[1:])[:200]
    return ""
