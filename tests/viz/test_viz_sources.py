"""What the viewer accepts (a Result with its problem, a Solution, a result dict) and what `--html`
shows of a failure: the best failed attempt with a trajectory, or a line saying why nothing."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path
from typing import Any

import pytest

from lgp.viz import write_html
from lgp.viz.captions import action_steps, headline, timetable
from lgp.viz.errors import VizError
from lgp.viz.outcome import html_outcome
from lgp.viz.recording import embedded_commands
from lgp.viz.sources import result_data

REPO = Path(__file__).resolve().parents[2]


def _headline(page: Path) -> str:
    text = page.read_text()
    return text.split('<div id="lgp-headline">', 1)[1].split("</div>", 1)[0]


def _failed(result: Any, **changes: Any) -> Any:
    """`result` as if its one skeleton had failed: its solution changed by `changes`, and no best."""
    attempt = dataclasses.replace(result.best, **changes)
    return dataclasses.replace(result, status="infeasible", reason="every skeleton tried (1) failed",
                               best=None, candidates=[attempt])


def test_result_solution_and_dict_draw_the_same(seed_lab: tuple[Any, Any], tmp_path: Path) -> None:
    from lgp.io.result_json import result_dict

    problem, result = seed_lab
    pages = [write_html(result, tmp_path / "r.html", problem=problem),
             write_html(result.best, tmp_path / "s.html", problem=problem),
             write_html(result_dict(problem, result), tmp_path / "d.html")]
    paths = [{c["path"] for c in embedded_commands(p.read_text()) if c["type"] == "set_object"}
             for p in pages]
    assert paths[0] == paths[1] == paths[2]
    assert {"/meshcat/supports/table/slab", "/meshcat/supports/shelf/slab",
            "/meshcat/robots/r/marker/marker_top", "/meshcat/objects/table_top/box",
            "/meshcat/objects/disc/cylinder"} <= paths[0]
    assert _headline(pages[0]).startswith("seed_lab: solved, cost ")
    assert result_data(result, problem)["goal"] == ["on(box,shelf)"]


def test_what_cannot_be_drawn(seed_lab: tuple[Any, Any], tmp_path: Path) -> None:
    _, result = seed_lab
    with pytest.raises(VizError, match="holds no scene: pass the problem"):
        write_html(result, tmp_path / "x.html")
    with pytest.raises(VizError, match="cannot show a int"):
        write_html(42, tmp_path / "x.html")
    assert not (tmp_path / "x.html").exists()


def test_a_failure_shows_its_best_attempt(seed_lab: tuple[Any, Any], tmp_path: Path) -> None:
    problem, result = seed_lab
    failed = _failed(result, status="uncertified", reason="certificate collisions: box-disc by 3 mm")
    out = tmp_path / "attempt.html"
    line = html_outcome(problem, failed, out)
    assert line == (f"animation {out} (of a failed attempt: pick(r,box,table) ; place(r,box,shelf): "
                    "uncertified: certificate collisions: box-disc by 3 mm)")
    assert _headline(out).startswith("seed_lab: infeasible; a failed attempt: pick(r,box,table)")
    assert write_html(failed, tmp_path / "api.html", problem=problem).is_file()  # the API shows it too


def test_a_failure_without_trajectory_writes_nothing_and_says_why(seed_lab: tuple[Any, Any],
                                                                  tmp_path: Path) -> None:
    problem, result = seed_lab
    out = tmp_path / "none.html"
    failed = _failed(result, status="infeasible", trajectory=None, reason="keyframes infeasible at action 1")
    assert html_outcome(problem, failed, out) == (
        f"no animation written to {out}: no attempt has a trajectory: none of the 1 skeleton(s) tried got "
        "a converged path; first: pick(r,box,table) ; place(r,box,shelf): infeasible: keyframes infeasible "
        "at action 1")
    unreachable = dataclasses.replace(failed, status="unreachable", candidates=[],
                                      reason="the goal is symbolically unreachable")
    assert html_outcome(problem, unreachable, out) == (
        f"no animation written to {out}: no skeleton was refined (unreachable: the goal is symbolically "
        "unreachable)")
    assert not out.exists()


def test_cli_html_of_an_unreachable_goal_says_why(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from lgp.cli import main

    lab = tmp_path / "seed_lab"
    shutil.copytree(REPO / "models" / "seed_lab", lab)
    shutil.copytree(REPO / "models" / "robots", tmp_path / "robots")
    pddl = lab / "problem.pddl"
    goal = "(:goal (and (holding r box) (on box shelf)))"  # never together in this domain
    pddl.write_text(pddl.read_text().replace("(:goal (on box shelf))", goal))
    out = tmp_path / "anim.html"
    assert main(["solve", str(lab), "--html", str(out)]) == 1
    assert f"no animation written to {out}: no skeleton was refined (unreachable: " in capsys.readouterr().out
    assert not out.exists()


def test_captions(seed_lab: tuple[Any, Any]) -> None:
    problem, result = seed_lab
    data = result_data(result, problem)
    traj = result.best.trajectory
    steps = action_steps(data, traj.t)
    assert [s.label for s in steps] == ["1/2  pick(r, box, table)", "2/2  place(r, box, shelf)"]
    assert [(s.start, s.end) for s in steps] == [(traj.t[0], traj.t[traj.keyframes[1]]),
                                                 (traj.t[traj.keyframes[1]], traj.t[-1])]
    assert timetable(steps, speed=2.0) == ["  0.00-  0.50 s  1/2  pick(r, box, table)",
                                           "  0.50-  1.00 s  2/2  place(r, box, shelf)"]  # 12 steps of 1/12 s
    one = data | {"skeleton": [["pick", "r", "box", "table"]]}
    assert action_steps(one, traj.t) == ()  # the keyframes are not one action's
    assert headline({"problem": "p", "status": "budget"}) == "p: budget"
