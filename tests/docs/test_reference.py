"""The format reference of README.md (section "## Problem files") cannot drift from the code.

Every example of the section is a fenced block tagged with its file kind (```yaml scene```,
```pddl domain```, ...). The domain, problem, scene and refinement examples are written to a
folder in tmp, which must load, pass the start check and solve; the skeleton example is read
against it; the result example is read back (`read_result`, its skeleton and trajectory against
the problem) and holds exactly the keys lgp writes. Every key the readers accept (and every
value kind they name) appears in the section, so a new key cannot go undocumented.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

import pytest

import lgp
from lgp.io.result_json import result_dict
from lgp.io.result_read import read_result, result_skeleton, result_trajectory

REPO = Path(__file__).resolve().parents[2]
README = REPO / "README.md"
TITLE = "## Problem files"
#: file kind -> (fence language, file name in a problem folder)
KINDS = {"domain": ("pddl", "domain.pddl"), "problem": ("pddl", "problem.pddl"),
         "scene": ("yaml", "scene.yaml"), "refinement": ("yaml", "refinement.yaml"),
         "skeleton": ("yaml", "skeleton.yaml"), "result": ("json", "result.json")}
FENCE = re.compile(r"^```(\w+) (\w+)\n(.*?)^```$", re.MULTILINE | re.DOTALL)


def section() -> str:
    """The text of README.md's "## Problem files", up to the next section."""
    text = README.read_text()
    assert f"\n{TITLE}\n" in text, f"README.md has no section {TITLE!r}"
    body = text.split(f"\n{TITLE}\n", 1)[1]
    return body.split("\n## ", 1)[0]


def examples() -> dict[str, str]:
    """kind -> the text of its one example."""
    found: dict[str, list[str]] = {}
    for language, kind, body in FENCE.findall(section()):
        assert kind in KINDS and KINDS[kind][0] == language, f"```{language} {kind}```: unknown kind"
        found.setdefault(kind, []).append(body)
    assert sorted(found) == sorted(KINDS), f"examples: {sorted(found)}"
    assert all(len(bodies) == 1 for bodies in found.values()), "one example per kind"
    return {kind: bodies[0] for kind, bodies in found.items()}


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The examples written as files of the problem folder tmp/example."""
    folder = tmp_path_factory.mktemp("reference") / "example"
    folder.mkdir()
    for kind, body in examples().items():
        (folder / KINDS[kind][1]).write_text(body)
    return folder


@pytest.fixture(scope="module")
def example(written: Path) -> lgp.Problem:
    return lgp.load(written)


def test_the_example_problem_loads_and_its_start_is_s0(example: lgp.Problem) -> None:
    from lgp.refinement.driver import check_start

    check_start(example)
    assert [r.name for r in example.scene.robots] == ["panda"]
    assert {b.name for b in example.scene.objects} == {"b1"} and example.goal_reachable()


def test_the_example_problem_solves(written: Path) -> None:
    """The section says a folder of the four files solves."""
    result = lgp.solve(written)
    assert result.status == "solved", result.reason


def test_the_skeleton_example_is_a_skeleton_of_the_example(written: Path, example: lgp.Problem) -> None:
    skeleton = lgp.read_skeleton(written / "skeleton.yaml", example)
    assert [a.signature for a in skeleton.actions] == [("pick", "panda", "b1", "table"),
                                                       ("place", "panda", "b1", "goal")]


def _keys(data: dict[str, Any]) -> dict[str, Any]:
    """The key structure of a result: top-level keys and the keys of each kind of entry."""
    robot = next(iter(data["robots"].values()))
    movable = next(o for o in data["objects"].values() if o["movable"])
    static = next(o for o in data["objects"].values() if not o["movable"])
    return {"top": set(data), "robot": set(robot), "movable": set(movable), "static": set(static),
            "trajectory": set(data["trajectory"]), "candidate": set(data["candidates"][0]),
            "check": set(data["certificate"][0]), "stage": set(data["stages"]["path"]),
            "support": set(next(iter(data["supports"].values()))), "tolerances": set(data["tolerances"]),
            "search": set(data["search"]), "options": set(data["options"]),
            "held": set(movable["held"][0]), "rests": set(movable["rests"][0])}


def test_the_result_example_reads_back_against_the_example(written: Path, example: lgp.Problem) -> None:
    path = str(written / "result.json")
    data = read_result(path)
    skeleton = result_skeleton(example, data, path)
    traj = result_trajectory(example, skeleton, data, path)
    assert traj.q.shape == (len(traj.t), len(data["joint_names"])) and traj.keyframes == [0, 1, 2]
    assert data["status"] in lgp.STATUSES and data["certified"] is True
    assert set(data["objects"]) == {"table", "post", "b1"} and data["robots"]["panda"]["q_slice"] == [0, 9]


def test_the_result_example_has_the_keys_lgp_writes(written: Path, loaded, solved) -> None:  # type: ignore[no-untyped-def]
    """Its keys, and the keys of each kind of its entries, are those of a result lgp writes."""
    problem, result = loaded("panda_pick_place"), solved("panda_pick_place")
    real = result_dict(problem, result, lgp.SolveOptions())
    assert _keys(read_result(written / "result.json")) == _keys(real)
    assert set(real["options"]) == {f.name for f in dataclasses.fields(lgp.SolveOptions)}


def _documented() -> dict[str, tuple[str, ...]]:
    """Every key and value kind the readers take, by where it is used."""
    from lgp.logic import pddl_errors
    from lgp.modes import declaration
    from lgp.problem import refinement_file, scene_file, skeleton_file

    return {"scene keys": scene_file.TOP_KEYS, "robot keys": scene_file.ROBOT_KEYS,
            "tool keys": scene_file.TOOL_KEYS, "body keys": scene_file.BODY_KEYS,
            "support keys": scene_file.SUPPORT_KEYS, "options": scene_file.OPTION_KEYS,
            "shapes": tuple(scene_file.SHAPE_SIZES), "refinement keys": refinement_file.TOP_KEYS,
            "switch keys": refinement_file.SWITCH_KEYS, "fluent keys": refinement_file.FLUENT_KEYS,
            "switch kinds": declaration.SWITCH_KINDS, "grasp kinds": declaration.GRASP_KINDS,
            "placements": declaration.PLACEMENT_KINDS, "meanings": tuple(declaration.MEANINGS),
            "skeleton keys": skeleton_file.TOP_KEYS, "statuses": lgp.STATUSES,
            "PDDL requirements": tuple(f":{r}" for r in pddl_errors.SUPPORTED_REQUIREMENTS)}


def documented(key: str, text: str) -> bool:
    """Does `key` appear in `text` as code: `key`, or a word of a code span (`{robot, from, to}`)?"""
    return re.search(rf"`[^`\n]*(?<![\w-]){re.escape(key)}(?![\w-])[^`\n]*`", text) is not None


def test_every_key_the_readers_take_is_documented() -> None:
    text = section()
    missing = {where: [k for k in keys if not documented(k, text)] for where, keys in _documented().items()}
    assert not {where: keys for where, keys in missing.items() if keys}, "undocumented in README.md"


def test_every_key_lgp_writes_in_a_result_is_documented(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    data = result_dict(loaded("panda_pick_place"), solved("panda_pick_place"), lgp.SolveOptions())
    keys = _keys(data)
    written = keys["top"] | keys["robot"] | keys["movable"] | keys["trajectory"] | keys["candidate"]
    written |= keys["check"] | keys["held"] | keys["rests"]
    text = section().split("### The result JSON", 1)[1].split("```json result", 1)[0]
    assert sorted(k for k in written if not documented(k, text)) == []
