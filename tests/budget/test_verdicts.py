"""Truthful verdicts: a search that certifies nothing says which limit ended it, and its value.
`infeasible` only when every skeleton there is was tried; `budget`, `capped` (state cap, open-list
cap, memory cap) and `length-limit` otherwise."""

from __future__ import annotations

from pathlib import Path

import pytest
from towers import write_tower

import lgp
from lgp.cli import main

REPO = Path(__file__).resolve().parents[2]
BLOCKED = REPO / "tests" / "search" / "data" / "lab_blocked"


@pytest.fixture(scope="module")
def tower7(tmp_path_factory: pytest.TempPathFactory) -> lgp.Problem:  # type: ignore[name-defined]
    return lgp.load(write_tower(tmp_path_factory.mktemp("towers") / "tower7", 7))


@pytest.fixture(scope="module")
def blocked():  # type: ignore[no-untyped-def]
    return lgp.load(BLOCKED)


def test_a_seven_box_tower_out_of_time_says_budget_in_the_symbolic_search_not_no_solution(tower7) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(tower7, lgp.SolveOptions(budget_s=0.3))
    assert result.status == "budget"
    assert result.reason.startswith("budget of 0.3 s spent in the symbolic search after ")
    assert result.search["symbolic_states"] > 1000


def test_the_state_cap_before_any_goal_state_is_capped_and_names_the_cap(tower7) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(tower7, lgp.SolveOptions(max_states=2000))
    assert result.status == "capped"
    assert "capped at 2000 states (max_states) before a goal state was reached" in result.reason
    assert result.search["symbolic_states"] == 2000


def test_the_memory_cap_is_reported_as_capped_with_its_value(tower7) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(tower7, lgp.SolveOptions(max_memory_gb=0.01))  # below what the process holds already
    assert result.status == "capped"
    assert result.reason.startswith("memory cap of 0.01 GB (max_memory_gb) reached in the symbolic search")


def test_an_open_list_cap_that_dropped_nodes_is_capped_not_infeasible(blocked) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(blocked, lgp.SolveOptions(max_open=1))  # the plug-moving prefix is dropped
    assert result.status == "capped"
    assert result.reason.startswith("open list capped at 1 nodes (max_open): 3 nodes dropped unsearched; "
                                    "first tried")
    assert result.search["exhausted"] and result.search["dropped"] == 3


def test_every_short_skeleton_failing_is_a_length_limit_naming_it(blocked) -> None:  # type: ignore[no-untyped-def]
    # the box-only plans fail: the plug is in the way
    result = lgp.solve(blocked, lgp.SolveOptions(extra_length=0))
    assert result.status == "length-limit"
    assert ("every skeleton of at most 2 actions (the shortest plan's 2 + extra_length 0) failed"
            in result.reason)
    assert "longer ones were not searched" in result.reason


def test_infeasible_only_when_every_skeleton_there_is_failed(make_lab) -> None:  # type: ignore[no-untyped-def]
    lab = make_lab("far")
    scene = lab / "scene.yaml"
    text = scene.read_text()
    assert "shelf" in text
    # the shelf out of the point robot's reach: its joint box is [-1, 1.5] x [-0.5, 1.5] or so; move it far
    moved = _move_shelf(text, 9.0)
    scene.write_text(moved)
    result = lgp.solve(lgp.load(lab), lgp.SolveOptions(budget_s=30))
    assert result.status == "infeasible", result.reason
    assert result.reason.startswith("every skeleton there is was tried")
    assert result.search["exhausted"] and not result.search["dropped"]


def _move_shelf(text: str, x: float) -> str:
    """The scene text with the shelf and its top slab moved to x (the lines naming them)."""
    import re

    out = []
    for line in text.splitlines():
        if re.match(r"\s*(shelf|shelf_top):", line):
            line = re.sub(r"pose: \[\s*[-\d.]+", f"pose: [{x}", line)
        if re.match(r"\s*shelf:\s*\{.*region", line):
            line = re.sub(r"region: \[\s*[-\d.]+,\s*([-\d.]+),\s*[-\d.]+",
                          lambda m: f"region: [{x - 0.1}, {m.group(1)}, {x + 0.1}", line)
        out.append(line)
    return "\n".join(out) + "\n"


def test_the_cli_exits_1_with_the_limit_in_the_reason(tower7, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["solve", tower7.path, "--max-states", "500"])
    assert code == 1
    assert "status    capped: symbolic state graph capped at 500 states" in capsys.readouterr().out


@pytest.mark.parametrize(("argv", "message"), [
    (["--top-k", "0"], "top_k = 0: expected an integer in [1, 1000000]"),
    (["--seed", "-1"], "seed = -1: expected an integer in [0, 4294967295]"),
    (["--budget", "nan"], "budget_s = nan: expected a number ≥ 0"),
    (["--max-memory", "-1"], "max_memory_gb = -1.0: expected a number ≥ 0"),
    (["--prefix-bounds", "every_node"], "argument --prefix-bounds: invalid choice: 'every_node'"),
])
def test_bad_options_are_one_line_exit_2_and_write_nothing(argv, message, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "r.json"
    try:
        code = main(["solve", *argv, "--json", str(out)])
    except SystemExit as e:  # argparse's own errors
        code = e.code
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1 and err.startswith("lgp: error: ")
    assert not out.exists()


@pytest.mark.parametrize("kwargs", [{"top_k": 0}, {"prefix_bounds": "every_node"},
                                    {"keyframe_hessian": "flat"}, {"homotopy": "on"}, {"max_open": 0},
                                    {"budget_s": float("nan")}, {"seed": 1.5}, {"max_length": -1}])
def test_bad_options_in_the_api_raise_an_option_error_naming_the_option(kwargs) -> None:  # type: ignore[no-untyped-def]
    (name, _), = kwargs.items()
    with pytest.raises(lgp.LgpError, match=rf"^{name} = "):
        lgp.SolveOptions(**kwargs)
