"""Each hole of issue 12 closed: `lgp.load` (or `lgp.read_skeleton`) answers the bad input with
an InputError that names the file, the line and the key, exactly as listed in badinput_cases,
within 5 s and without writing a file; and `lgp solve` prints it as one line and exits 2.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from badinput_cases import CASES, Case
from badinput_helpers import MODELS, assert_one_line_naming, copy_problem, nothing_written, within

import lgp
from lgp.cli import main
from lgp.geometry.robot import robots_share_dir


def expected_message(case: Case, folder: Path) -> str:
    return case.message.format(root=folder.parent, folder=folder, share=robots_share_dir())


def answer_of(case: Case, folder: Path) -> lgp.InputError:
    """The InputError the case's input gets, asked in-process within the time limit."""
    target = case.target(folder) if case.target else folder
    with nothing_written(folder.parent), within(), pytest.raises(lgp.InputError) as caught:
        problem = lgp.load(target)
        if case.skeleton:
            lgp.read_skeleton(folder / "sk.yaml", problem)
    return caught.value


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_answered_naming_file_line_and_key(case: Case, tmp_path: Path) -> None:
    folder = copy_problem(case.problem, tmp_path)
    case.edit(folder)
    error = answer_of(case, folder)
    assert_one_line_naming(error)
    assert Path(str(error.path)).resolve() == case.file(folder).resolve(), str(error)
    assert error.line == case.line, str(error)
    assert error.reason == expected_message(case, folder), str(error)


@pytest.mark.parametrize("case_id", ["urdf-not-xml", "steps-inf", "start-outside-limits"])
def test_the_cli_prints_one_line_and_exits_2(case_id: str, tmp_path: Path,
                                             capfd: pytest.CaptureFixture[str]) -> None:
    """Through `lgp solve` (in-process): one stderr line `lgp: error: FILE:LINE: ...`, nothing solved,
    nothing printed by Pinocchio, no output file."""
    case = next(c for c in CASES if c.id == case_id)
    folder = copy_problem(case.problem, tmp_path)
    case.edit(folder)
    out = tmp_path / "out.json"
    with within():
        code = main(["solve", str(folder), "--json", str(out)])
    captured = capfd.readouterr()
    where = f"{case.file(folder)}:{case.line}: " if case.line else f"{case.file(folder)}: "
    assert code == 2
    assert captured.err == f"lgp: error: {where}{expected_message(case, folder)}\n"
    assert captured.out == "" and not out.exists()


def test_every_bundled_problem_still_loads() -> None:
    """The checks refuse nothing a bundled problem says (strict keys, ranges, limits)."""
    folders = sorted(p.parent for p in MODELS.glob("*/scene.yaml"))
    assert len(folders) >= 10
    for folder in folders:
        with within():
            lgp.load(folder)
