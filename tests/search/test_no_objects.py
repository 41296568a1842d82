"""A valid problem with no movable objects (only the robot, symbolic actions) solves, is
certified and writes a result JSON that `lgp verify` accepts, without a traceback."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import lgp
from lgp.cli import main
from lgp.io.result_json import result_dict, write_result

DOMAIN = """(define (domain roam)
  (:requirements :strips :typing)
  (:types robot surface)
  (:predicates (handempty ?r - robot) (seen ?r - robot ?s - surface))
  (:action look :parameters (?r - robot ?s - surface) :precondition (handempty ?r) :effect (seen ?r ?s)))
"""
PROBLEM = """(define (problem roam-1) (:domain roam)
  (:objects r - robot table shelf - surface) (:init (handempty r)) (:goal (seen r shelf)))
"""


def test_a_scene_without_movable_objects(make_lab: Callable[..., Path], tmp_path: Path, capsys) -> None:  # type: ignore
    lab = make_lab()
    scene = lab / "scene.yaml"
    scene.write_text(scene.read_text().replace("objects:\n  box: {shape: box, size: [0.04, 0.04, 0.04], "
                                               "pose: [0.2, 0.2, 0.02]}\n", ""))
    (lab / "domain.pddl").write_text(DOMAIN)
    (lab / "problem.pddl").write_text(PROBLEM)
    (lab / "refinement.yaml").write_text("actions: {}\nfluents:\n  handempty: handempty\nsymbolic: [seen]\n")
    problem = lgp.load(lab)
    assert problem.scene.objects == ()
    result = lgp.solve(problem)
    assert result.status == "solved", result.reason
    assert str(result.best.skeleton) == "look(r,shelf)"
    out = tmp_path / "r.json"
    write_result(out, result_dict(problem, result))
    assert json.loads(out.read_text())["certified"] is True
    assert main(["verify", str(lab), str(out)]) == 0
    assert capsys.readouterr().out.strip().endswith("certified")
