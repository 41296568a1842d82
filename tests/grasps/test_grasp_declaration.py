"""`grasps:` in refinement.yaml: the declared ranges read into the neutral declaration, and every
bad value one InputError naming refinement.yaml, the line and the key (the CLI: one line, exit 2)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

import lgp
from lgp.modes.declaration import DEFAULT_GRASPS, GraspRanges

MODELS = Path(__file__).resolve().parents[2] / "models"
#: the declaration of models/domains/blocks_side, replaced by each case
DECLARED = "grasps:\n  side: {height: [-0.8, 0.8]}"


@pytest.fixture
def copy_side(tmp_path: Path):  # type: ignore[no-untyped-def]
    """models/panda_side_grasp copied with its domain beside it (domains/blocks_side); returns
    (problem folder, its refinement.yaml)."""
    shutil.copytree(MODELS / "panda_side_grasp", tmp_path / "panda_side_grasp")
    shutil.copytree(MODELS / "domains" / "blocks_side", tmp_path / "domains" / "blocks_side")
    refinement = tmp_path / "domains" / "blocks_side" / "refinement.yaml"
    assert refinement.read_text().count(DECLARED) == 1
    return tmp_path / "panda_side_grasp", refinement


def declare(refinement: Path, text: str) -> int:
    """Replace the declared grasps by `text`; the line its first entry is on."""
    before = refinement.read_text()
    refinement.write_text(before.replace(DECLARED, text))
    return 1 + before.splitlines().index("grasps:") + 1


def test_declared_ranges_are_read(copy_side) -> None:  # type: ignore[no-untyped-def]
    folder, refinement = copy_side
    original = refinement.read_text()
    assert lgp.load(folder).refinement.grasps == GraspRanges(side_height=(-0.8, 0.8))
    for text, want in [("grasps:\n  top: {depth: [0.01, 0.04]}\n  side: {height: [-1, 0.25]}",
                        GraspRanges(side_height=(-1.0, 0.25), top_depth=(0.01, 0.04))),
                       ("grasps: {}", DEFAULT_GRASPS), ("", DEFAULT_GRASPS)]:
        refinement.write_text(original)
        declare(refinement, text)
        assert lgp.load(folder).refinement.grasps == want, text
    assert DEFAULT_GRASPS == GraspRanges((-0.5, 0.5), None)


@pytest.mark.parametrize(("text", "key", "words"), [
    ("grasps:\n  side: {height: [0.6, 0.2]}", "grasps.side.height", ("lo 0.6 is above hi 0.2",)),
    ("grasps:\n  side: {height: [.nan, 0.2]}", "grasps.side.height", ("element 1 is nan", "finite")),
    ("grasps:\n  side: {height: [-0.5, .inf]}", "grasps.side.height", ("element 2 is inf",)),
    ("grasps:\n  side: {height: [-1.5, 0.5]}", "grasps.side.height", ("[-1, 1]", "half height")),
    ("grasps:\n  side: {height: 0.5}", "grasps.side.height", ("expected a list of 2 numbers",)),
    ("grasps:\n  side: {height: [0, 0.5, 1]}", "grasps.side.height", ("expected a list of 2 numbers",)),
    ("grasps:\n  side: {height: [low, 0.5]}", "grasps.side.height", ("element 1 is 'low'",)),
    ("grasps:\n  top: {depth: [-0.01, 0.04]}", "grasps.top.depth", ("below the object's top face",)),
    ("grasps:\n  top: {depth: [0.04, 0.01]}", "grasps.top.depth", ("lo 0.04 is above hi 0.01",)),
    ("grasps:\n  side: {depth: [0.01, 0.04]}", "grasps.side.depth", ("unknown key 'depth'", "height")),
    ("grasps:\n  top: {height: [-0.5, 0.5]}", "grasps.top.height", ("unknown key 'height'", "depth")),
    ("grasps:\n  hug: {height: [-0.5, 0.5]}", "grasps", ("'hug' is not one of side, top",)),
    ("grasps:\n  point: {height: [-0.5, 0.5]}", "grasps.point", ("a point grasp has no free offset",)),
    ("grasps:\n  side: [-0.5, 0.5]", "grasps.side", ("expected {height: [lo, hi]}",)),
    ("grasps: [side]", "grasps", ("expected a mapping of grasp kind",)),
])
def test_bad_declaration_is_one_line_naming_file_line_and_key(copy_side, text: str, key: str,
                                                              words: tuple[str, ...]) -> None:  # type: ignore
    folder, refinement = copy_side
    line = declare(refinement, text)
    with pytest.raises(lgp.InputError) as err:
        lgp.load(folder)
    message = str(err.value)
    assert Path(str(err.value.path)).resolve() == refinement.resolve(), message
    assert err.value.line in (line - 1, line), message  # the entry's line (`grasps:` for a flow value)
    assert len(message.splitlines()) == 1 and f"{key}: " in message, message
    for w in words:
        assert w in message, (w, message)


def test_the_cli_prints_a_bad_declaration_as_one_line_and_exits_2(copy_side) -> None:  # type: ignore
    folder, refinement = copy_side
    line = declare(refinement, "grasps:\n  side: {height: [0.6, 0.2]}")
    run = lgp_cli("solve", folder)
    assert run.returncode == 2, run.stderr
    want = (f"lgp: error: {refinement}:{line}: grasps.side.height: lo 0.6 is above hi 0.2: expected "
            "[lo, hi] (fractions of the object's half height about its centre)")
    assert run.stderr.strip().splitlines() == [want]
