"""Where the bundled models are: the one place every user of the `models/` folder asks.

An installed wheel carries them inside the package (`lgp/models`, `lgp/skeletons`: pyproject.toml
maps the repository's top-level `models/` and `skeletons/` there); a source tree or an editable
install has them beside the package. Bundled problems, domains and robots are also found by
name (`lgp solve panda_tower3`, `domain: blocks` in a scene), so a problem folder copied
anywhere keeps working.
"""

from __future__ import annotations

import glob
from importlib import resources
from pathlib import Path

#: the folders of `models/` that hold no problem: domains, robots, PDDL-only fixtures
NOT_PROBLEMS = ("domains", "robots", "tiny")


def _data_dir(name: str) -> Path:
    """`lgp/<name>` of an installed package, else `<name>/` of the source tree beside `lgp/`
    (returned even if missing: whoever opens a file in it then says which file is not found)."""
    packaged = resources.files("lgp") / name
    if packaged.is_dir():
        return Path(str(packaged))
    return Path(__file__).resolve().parent.parent / name


def models_dir() -> Path:
    """The bundled `models/` folder (problems, `domains/`, `robots/`)."""
    return _data_dir("models")


def skeletons_dir() -> Path:
    """The bundled `skeletons/` folder (one skeleton file per bundled problem)."""
    return _data_dir("skeletons")


def _names(folder: Path, marker: str) -> list[str]:
    """Sorted names of the subfolders of `folder` that hold the file `marker`."""
    if not folder.is_dir():
        return []
    return sorted(p.name for p in folder.iterdir() if (p / marker).is_file())


def problem_names() -> list[str]:
    """The bundled problems (`lgp solve NAME`), sorted."""
    return [n for n in _names(models_dir(), "problem.pddl") if n not in NOT_PROBLEMS]


def domain_names() -> list[str]:
    """The bundled domains (`domain: NAME` in a scene), sorted."""
    return _names(models_dir() / "domains", "domain.pddl")


def is_name(text: str) -> bool:
    """Is `text` a bare name (no folder separator, not `.` or `..`), as bundled things are named?"""
    return bool(text) and "/" not in text and "\\" not in text and text not in (".", "..")


def problem_folder(name: str) -> Path | None:
    """The folder of the bundled problem `name`, None if there is none."""
    if not is_name(name) or name not in problem_names():
        return None
    return models_dir() / name


def domain_folder(name: str) -> Path | None:
    """The folder of the bundled domain `name`, None if there is none."""
    if not is_name(name) or name not in domain_names():
        return None
    return models_dir() / "domains" / name


def robot_file(name: str, suffix: str) -> Path | None:
    """The bundled robot description `name` + `suffix` (`point_xy` + `.urdf`:
    models/robots/point_xy/point_xy.urdf), None if there is none."""
    if not is_name(name):
        return None
    stem = name.removesuffix(suffix)
    found = sorted((models_dir() / "robots").glob(f"*/{glob.escape(stem)}{suffix}"))  # a name, no pattern
    return found[0] if found else None


def robot_names() -> list[str]:
    """The bundled robot descriptions by name (their URDF files' stems)."""
    return sorted(p.stem for p in (models_dir() / "robots").glob("*/*.urdf"))
