"""Property-based bad input: mutated bundled problems are loaded or refused, never crash or hang.

Hypothesis mutates copies of `models/seed_lab` and `models/panda_pick_place` (PDDL tokens, YAML
values and types, skeleton-file lines); for every example `lgp.load` (and, where it loads,
`lgp.read_skeleton`) must succeed or raise `lgp.InputError` whose text is one line naming a file
of the problem, within 5 s (a SIGALRM limit, so a hang fails instead of stalling), writing
nothing. Derandomized, so CI sees the same examples every run.
"""

from __future__ import annotations

import copy
import math
import re
import tempfile
from pathlib import Path
from typing import Any

import yaml
from badinput_helpers import SKELETONS, answer, copy_problem, domain_files, nothing_written
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import lgp

FAST = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])
PROBLEMS = ("seed_lab", "panda_pick_place")
TOKEN = re.compile(r"\(|\)|[^\s()]+")

#: what a PDDL token may become: names, keywords, variables, types, numbers, brackets, nothing
PDDL_TOKENS = ["and", "not", "or", "=", "-", "?x", "?r", "object", "either", ":action", ":parameters",
               ":precondition", ":effect", ":types", ":objects", ":init", ":goal", ":requirements", ":typing",
               ":adl", "forall", "exists", "when", "1.5", "(", ")", "", "box", "table", "handempty", "on",
               "holding", "define", "domain", "problem", ";", "\u00e9", "robot"]

#: what a YAML value may become: every type, non-finite and huge numbers, wrong shapes
WEIRD_VALUES: list[Any] = [None, True, False, "", "abc", "../nowhere", 0, -1, 3, 0.5, -0.5, 1e30, -1e30,
                           math.inf, -math.inf, math.nan, [], [1], [[1]], ["a", "b"], [0.1, math.nan],
                           [1, 2, 3], [0, 0, 0, 0, 0, 0, 0], {}, {"a": 1}, {"color": "red"}, "x" * 300]


def _load_within(folder: Path) -> Any:
    """lgp.load under the contract (the answer names a file of the copy), then the bundled
    skeleton when the problem loads (a refusal names the skeleton file)."""
    with nothing_written(folder.parent):
        result = answer(lambda: lgp.load(folder), folder.parent)
        if isinstance(result, lgp.InputError):
            return result
        skeleton = SKELETONS / f"{folder.name}.yaml"
        answer(lambda: lgp.read_skeleton(skeleton, result), skeleton)
    return result


# --- PDDL tokens ---------------------------------------------------------------------------------


@st.composite
def pddl_edits(draw: st.DrawFn) -> tuple[str, str, list[tuple[int, str, str]]]:
    """(problem, 'domain'|'problem', [(token index, how, replacement), ...])."""
    name = draw(st.sampled_from(PROBLEMS))
    which = draw(st.sampled_from(["domain", "problem"]))
    edits = draw(st.lists(st.tuples(st.integers(0, 10_000), st.sampled_from(["replace", "delete", "insert"]),
                                    st.sampled_from(PDDL_TOKENS)), min_size=1, max_size=3))
    return name, which, edits


def mutate_tokens(text: str, edits: list[tuple[int, str, str]]) -> str:
    spans = [m.span() for m in TOKEN.finditer(text)]
    for index, how, token in edits:
        start, end = spans[index % len(spans)]
        new = {"replace": token, "delete": "", "insert": f"{token} {text[start:end]}"}[how]
        text = text[:start] + new + text[end:]
        spans = [m.span() for m in TOKEN.finditer(text)] or [(0, 0)]
    return text


@FAST
@given(pddl_edits())
def test_mutated_pddl_is_loaded_or_refused(edit: tuple[str, str, list[tuple[int, str, str]]]) -> None:
    name, which, edits = edit
    with tempfile.TemporaryDirectory() as tmp:
        folder = copy_problem(name, Path(tmp))
        path = domain_files(folder)[0] if which == "domain" else folder / "problem.pddl"
        path.write_text(mutate_tokens(path.read_text(), edits))
        _load_within(folder)


# --- YAML values and types -------------------------------------------------------------------------


def paths_of(data: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every key path of a YAML document (mapping keys and list indices), shortest first."""
    out = [prefix] if prefix else []
    if isinstance(data, dict):
        for k, v in data.items():
            out += paths_of(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out += paths_of(v, (*prefix, i))
    return out


def mutate_value(data: Any, path: tuple[Any, ...], how: str, value: Any) -> None:
    """Set, delete or add-beside the value at `path` (in place)."""
    parent = data
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    value = copy.deepcopy(value)  # the pool's lists must never be edited in place
    if how == "set":
        parent[key] = value
    elif how == "delete" and isinstance(parent, dict):
        del parent[key]
    elif how == "delete":
        parent.pop(key)
    elif isinstance(parent, dict):
        parent["color"] = value  # an unknown key beside it
    else:
        parent.append(value)


@st.composite
def yaml_edits(draw: st.DrawFn) -> tuple[str, str, list[tuple[int, str, Any]]]:
    name = draw(st.sampled_from(PROBLEMS))
    which = draw(st.sampled_from(["scene", "scene", "refinement"]))
    edits = draw(st.lists(st.tuples(st.integers(0, 10_000), st.sampled_from(["set", "set", "delete", "add"]),
                                    st.sampled_from(WEIRD_VALUES)), min_size=1, max_size=2))
    return name, which, edits


@FAST
@given(yaml_edits())
def test_mutated_yaml_is_loaded_or_refused(edit: tuple[str, str, list[tuple[int, str, Any]]]) -> None:
    name, which, edits = edit
    with tempfile.TemporaryDirectory() as tmp:
        folder = copy_problem(name, Path(tmp))
        path = folder / "scene.yaml" if which == "scene" else domain_files(folder)[1]
        data = yaml.safe_load(path.read_text())
        for index, how, value in edits:
            paths = paths_of(data)
            if paths:
                mutate_value(data, paths[index % len(paths)], how, value)
        path.write_text(yaml.safe_dump(data, default_flow_style=None, sort_keys=False))
        _load_within(folder)


STRAYS = ["&a ", "*a ", "\t", "{", "}", "[", "]", ":", "- ", "!!int ", "!!python/name:os.system ", "? ", "'",
          '"', "\\", "%YAML 1.1\n", "---\n", "\u2028", "\x00", "\ufeff"]


@FAST
@given(st.sampled_from(PROBLEMS), st.integers(0, 10_000), st.sampled_from(STRAYS))
def test_yaml_text_with_a_stray_character_is_loaded_or_refused(name: str, offset: int, stray: str) -> None:
    """Text-level edits the value mutations cannot make: anchors, aliases, tabs, tags, directives."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = copy_problem(name, Path(tmp))
        path = folder / "scene.yaml"
        text = path.read_text()
        at = offset % (len(text) + 1)
        path.write_text(text[:at] + stray + text[at:])
        _load_within(folder)


# --- skeleton-file lines ---------------------------------------------------------------------------


SKELETON_LINES = ["- [pick, r, box, table]", "- [place, r, box, shelf]", "- [pick, r, box]", "- [fly, r]",
                  "- pick", "- [pick, r, box, table, extra]", "- []", "- [1, 2]", "skeleton: 3",
                  "skeleton: []", "problem: [seed_lab]", "color: red", "- [pick, r, box, nowhere]",
                  "  - [place, r, box, table]", "- &a [pick, r, box, table]", "- *a", ""]


@settings(max_examples=200, deadline=None, derandomize=True, database=None)
@given(st.lists(st.tuples(st.integers(0, 100), st.sampled_from(["replace", "delete", "insert", "swap"]),
                          st.sampled_from(SKELETON_LINES)), min_size=1, max_size=3))
def test_mutated_skeleton_file_is_read_or_refused(lab_problem: lgp.Problem,
                                                  edits: list[tuple[int, str, str]]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "sk.yaml"
        lines = (SKELETONS / "seed_lab.yaml").read_text().splitlines()
        for index, how, line in edits:
            i = index % (len(lines) or 1)
            if how == "replace" and lines:
                lines[i] = line
            elif how == "delete" and lines:
                del lines[i]
            elif how == "swap" and len(lines) > 1:
                lines[i], lines[i - 1] = lines[i - 1], lines[i]
            else:
                lines.insert(i, line)
        path.write_text("\n".join(lines) + "\n")
        with nothing_written(Path(tmp)):
            answer(lambda: lgp.read_skeleton(path, lab_problem), path)
