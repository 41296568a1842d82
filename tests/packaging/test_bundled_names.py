"""Bundled problems and domains found by name, so a problem folder copied anywhere keeps working.

`lgp solve panda_tower3` finds the bundled problem when no such path exists (the report says
`bundled`); a scene's `domain: blocks` names a bundled domain, looked up after a folder of that
name beside the scene and one in `domains/` beside the problem; a relative domain path that is
missing is refused naming the bundled names. The package list of pyproject.toml is checked
against lgp/ here (tests/packaging/test_installed_wheel.py installs it).
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest
import yaml
from cli_in_process import lgp_cli

import lgp
from lgp import bundled

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
#: the bundled domains: the folders of models/domains (listed independently of lgp.bundled)
DOMAINS = sorted(p.parent.name for p in (MODELS / "domains").glob("*/domain.pddl"))


def copy_alone(name: str, into: Path) -> Path:
    """models/<name> copied alone (nothing beside it) to into/<name>."""
    folder = into / name
    shutil.copytree(MODELS / name, folder)
    return folder


def set_domain(folder: Path, value: str) -> None:
    """The scene's `domain:` line set to `value`."""
    scene = folder / "scene.yaml"
    lines = scene.read_text().splitlines(keepends=True)
    at = [i for i, line in enumerate(lines) if line.startswith("domain:")]
    assert len(at) == 1, f"{scene}: one `domain:` line expected"
    lines[at[0]] = f"domain: {value}\n"
    scene.write_text("".join(lines))


def test_the_source_tree_has_the_models_beside_the_package() -> None:
    assert bundled.models_dir() == MODELS and bundled.skeletons_dir() == REPO / "skeletons"
    assert bundled.domain_names() == DOMAINS and {"blocks", "gantry", "handover", "pads"} <= set(DOMAINS)
    assert "panda_tower3" in bundled.problem_names() and "seed_lab" in bundled.problem_names()
    assert not {"domains", "robots", "tiny"} & set(bundled.problem_names())


def test_every_bundled_scene_names_its_domain_by_name() -> None:
    """The scenes say `domain: blocks`, not `../domains/blocks`, so each folder works alone."""
    for scene in sorted(MODELS.glob("*/scene.yaml")):
        domain = yaml.safe_load(scene.read_text()).get("domain")
        assert domain is None or domain in DOMAINS, f"{scene}: domain {domain!r}"


def test_a_bundled_problem_is_found_by_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    problem = lgp.load("panda_tower3")
    assert problem.name == "panda_tower3"
    assert problem.path == f"bundled: {MODELS / 'panda_tower3'}"
    assert problem.files["domain"] == str(MODELS / "domains" / "blocks" / "domain.pddl")


def test_a_folder_of_that_name_comes_first(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    copy_alone("panda_pick_place", tmp_path)
    (tmp_path / "panda_pick_place").rename(tmp_path / "panda_tower3")
    monkeypatch.chdir(tmp_path)
    problem = lgp.load("panda_tower3")
    assert problem.path == "panda_tower3" and len(problem.scene.objects) == 1


def test_the_solve_report_says_bundled(tmp_path: Path) -> None:
    proc = lgp_cli("solve", "panda_pick_place", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    first = proc.stdout.splitlines()[0].split()
    assert first[:3] == ["problem", "panda_pick_place", "(bundled:"], proc.stdout


def test_an_unknown_name_lists_the_bundled_problems(tmp_path: Path) -> None:
    proc = lgp_cli("solve", "panda_tower33", cwd=tmp_path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith("lgp: error: panda_tower33: no such file or folder (bundled problems: ")
    assert "panda_tower3," in proc.stderr and len(proc.stderr.splitlines()) == 1


def test_a_problem_folder_copied_alone_is_solved(tmp_path: Path) -> None:
    folder = copy_alone("panda_pick_place", tmp_path)
    result = lgp.solve(folder)
    assert result.status == "solved" and result.best.certificate.ok
    assert lgp.load(folder).files["domain"] == str(MODELS / "domains" / "blocks" / "domain.pddl")


def test_a_missing_domain_path_names_the_bundled_domains(tmp_path: Path) -> None:
    """The copy made before the scenes named their domains: its `../domains/blocks` is gone."""
    folder = copy_alone("panda_pick_place", tmp_path)
    set_domain(folder, "../domains/blocks")
    with pytest.raises(lgp.InputError) as e:
        lgp.load(folder)
    assert e.value.path == str(folder / "scene.yaml") and e.value.line == 2
    assert e.value.reason == (f"domain: ../domains/blocks not found; bundled domains: {', '.join(DOMAINS)}; "
                              "write `domain: blocks`")


def test_an_unknown_domain_name_is_refused(tmp_path: Path) -> None:
    folder = copy_alone("panda_pick_place", tmp_path)
    set_domain(folder, "blokcs")
    with pytest.raises(lgp.InputError) as e:
        lgp.load(folder)
    assert e.value.reason.startswith(f"domain: blokcs not found (no folder {folder / 'blokcs'}); "
                                     f"bundled domains: {', '.join(DOMAINS)}: name one")


def test_a_domains_folder_beside_the_problem_comes_before_the_bundled_one(tmp_path: Path) -> None:
    """A collection laid out like models/ (problems and a domains/ folder) uses its own domains."""
    folder = copy_alone("panda_pick_place", tmp_path)
    shutil.copytree(MODELS / "domains" / "blocks", tmp_path / "domains" / "blocks")
    assert lgp.load(folder).files["domain"] == str(tmp_path / "domains" / "blocks" / "domain.pddl")
    shutil.copytree(MODELS / "domains" / "blocks", folder / "blocks")  # beside the scene: a path
    assert lgp.load(folder).files["domain"] == str(folder / "blocks" / "domain.pddl")


def test_pyproject_lists_every_package_of_lgp() -> None:
    """`packages` is an explicit list (packages.find cannot map models/ into lgp/): a new
    subpackage left out of it would be missing from the wheel."""
    if sys.version_info < (3, 11):
        pytest.skip("tomllib is Python 3.11+")
    import tomllib

    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    packages = {".".join(p.parent.relative_to(REPO).parts) for p in (REPO / "lgp").rglob("__init__.py")}
    assert set(config["packages"]) == packages | {"lgp.models", "lgp.skeletons"}
    assert config["package-dir"] == {"lgp.models": "models", "lgp.skeletons": "skeletons"}
