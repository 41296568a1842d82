"""A non-editable install solves the bundled problems: models/ and skeletons/ ship inside the
wheel (pyproject.toml maps them to lgp/models and lgp/skeletons; lgp/bundled.py finds them).

The package is installed with `pip install --no-deps --no-build-isolation` from a copy of the
sources into a fresh venv in tmp, whose dependencies are this venv's: a `.pth` file puts this
venv's site-packages on its path (with `python -m venv --system-site-packages` they would be the
base interpreter's, which has none of them), and example-robot-data's `cmeel.prefix` is linked
into it, since lgp looks for it under `site.getsitepackages()`. Then `lgp solve` and
`lgp solve panda_pick_place` run from an empty folder, far from the source tree. The build needs
a setuptools that builds wheels (≥ 70.1, the `test` extra).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
#: what the build reads: the project file, the readme it names, the package and its data
SOURCES = ("pyproject.toml", "README.md", "lgp", "models", "skeletons")


def _run(*cmd: str | Path, cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    return subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout, check=False)


def _copy_sources(into: Path) -> Path:
    """The files the build reads, copied (a build in the repository would write build/ there)."""
    src = into / "src"
    src.mkdir()
    for name in SOURCES:
        path = REPO / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(path, src / name)
    return src


def _fresh_venv(root: Path) -> Path:
    """A venv at root/venv whose imports fall back to this venv's packages; its python."""
    venv = root / "venv"
    made = _run(sys.executable, "-m", "venv", "--without-pip", venv, cwd=root)
    assert made.returncode == 0, made.stderr
    python = venv / "bin" / "python"
    purelib = _run(python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])", cwd=root)
    site_packages = Path(purelib.stdout.strip())
    here = Path(sysconfig.get_paths()["purelib"])
    pth = [str(here)] + [p.read_text().strip() for p in sorted(here.glob("*.pth"))
                         if not p.name.startswith("__editable__")]  # not the editable lgp of this venv
    (site_packages / "_lgp_test_dependencies.pth").write_text("\n".join(pth) + "\n")
    if (here / "cmeel.prefix").is_dir():
        (site_packages / "cmeel.prefix").symlink_to(here / "cmeel.prefix")
    return python


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(the fresh venv's bin folder, its site-packages/lgp), lgp installed there non-editable."""
    root = tmp_path_factory.mktemp("wheel")
    python = _fresh_venv(root)
    src = _copy_sources(root)
    pip = _run(python, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "--no-index",
               "--disable-pip-version-check", "-q", src, cwd=root)
    assert pip.returncode == 0, f"pip install failed (it needs setuptools ≥ 70.1 to build):\n{pip.stderr}"
    where = _run(python, "-c", "import lgp, pathlib; print(pathlib.Path(lgp.__file__).parent)", cwd=root)
    package = Path(where.stdout.strip())
    assert package.parent.parent.parent.parent == root / "venv", package  # venv/lib/pythonX.Y/site-packages
    return python.parent, package


def _files(folder: Path) -> list[str]:
    """The files below `folder`, as relative paths (Python caches left out)."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts)


def test_the_wheel_holds_every_model_and_skeleton(installed: tuple[Path, Path]) -> None:
    _, package = installed
    assert "seed_lab/problem.pddl" in _files(package / "models")
    assert _files(package / "models") == _files(REPO / "models")
    assert _files(package / "skeletons") == _files(REPO / "skeletons")


def test_lgp_solve_with_no_argument_solves_the_packaged_demo(installed: tuple[Path, Path],
                                                            tmp_path: Path) -> None:
    bin_dir, package = installed
    proc = _run(bin_dir / "lgp", "solve", cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    demo = package / "models" / "seed_lab"
    assert proc.stdout.splitlines()[0].split() == ["problem", "seed_lab", f"({demo})"]


def test_lgp_solve_finds_a_packaged_problem_by_name(installed: tuple[Path, Path], tmp_path: Path) -> None:
    bin_dir, package = installed
    proc = _run(bin_dir / "lgp", "solve", "panda_pick_place", cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    bundled = package / "models" / "panda_pick_place"
    assert proc.stdout.splitlines()[0].split() == ["problem", "panda_pick_place", "(bundled:", f"{bundled})"]
