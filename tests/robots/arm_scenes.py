"""A pick-and-place problem for one arm known by name, written into a folder: the arm at the
origin, a table within its reach, a box sized for its gripper and a goal region on the table;
the problem and domain are those of models/panda_pick_place (models/domains/blocks copied)."""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
BLOCKS = REPO / "models" / "domains" / "blocks"

PROBLEM = """(define (problem {name}-pick-place)
  (:domain blocks)
  (:objects arm - robot b1 - movable table goal - surface)
  (:init (handempty arm) (on b1 table) (clear b1))
  (:goal (on b1 goal)))
"""

TABLE_THICKNESS = 0.04  # [m]


@dataclass(frozen=True)
class Layout:
    """Where things stand for one arm [m], in the arm's base frame (the world): the table's top
    face `table` = (xmin, ymin, xmax, ymax) at height `top`; the box, `edge` wide and deep and
    `height` tall (None: a cube), starts centred at `pick` (x, y) and goes into the goal square
    of side `goal_side` centred at `goal`. `start` overrides joint values of the arm's start
    (rad or m); `grasp` is the pick's grasp kind: top, or side for an arm whose hand cannot
    point straight down."""

    table: tuple[float, float, float, float]
    top: float
    edge: float
    pick: tuple[float, float]
    goal: tuple[float, float]
    goal_side: float = 0.1
    start: dict[str, float] | None = None
    grasp: str = "top"  # the pick's grasp kind (blocks' refinement.yaml says top)
    height: float | None = None  # the box's height [m] (None: a cube)


def scene_text(model: str, layout: Layout) -> str:
    """The scene.yaml of `model` (a name lgp knows) standing at the origin in `layout`."""
    x0, y0, x1, y1 = layout.table
    e, h, top = layout.edge, layout.goal_side / 2, layout.top
    tall = layout.height or e
    gx, gy = layout.goal
    start = "" if layout.start is None else \
        "    start: {" + ", ".join(f"{j}: {v}" for j, v in layout.start.items()) + "}\n"
    return (
        f"domain: ../domains/{domain_name(layout)}\n"
        "robots:\n"
        f"  arm:\n    model: {model}\n    base: [0.0, 0.0, 0.0]\n{start}"
        "obstacles:\n"
        f"  table: {{shape: box, size: [{x1 - x0:.4f}, {y1 - y0:.4f}, {TABLE_THICKNESS}], "
        f"pose: [{(x0 + x1) / 2:.4f}, {(y0 + y1) / 2:.4f}, {top - TABLE_THICKNESS / 2:.4f}]}}\n"
        "objects:\n"
        f"  b1: {{shape: box, size: [{e}, {e}, {tall}], "
        f"pose: [{layout.pick[0]}, {layout.pick[1]}, {top + tall / 2:.4f}]}}\n"
        "supports:\n"
        "  table: {body: table}\n"
        f"  goal: {{region: [{gx - h:.4f}, {gy - h:.4f}, {gx + h:.4f}, {gy + h:.4f}], height: {top}}}\n"
        "options: {margin: 0.01, steps: 10, substeps: 1}\n"
    )


def domain_name(layout: Layout) -> str:
    """blocks, or blocks_<grasp> for another grasp kind of the pick."""
    return "blocks" if layout.grasp == "top" else f"blocks_{layout.grasp}"


def write_domain(domains: Path, layout: Layout) -> None:
    """models/domains/blocks copied into `domains`, its pick's grasp kind made `layout.grasp`."""
    folder = domains / domain_name(layout)
    if folder.exists():
        return
    shutil.copytree(BLOCKS, folder)
    refinement = folder / "refinement.yaml"
    text = refinement.read_text()
    pick = next(line for line in text.splitlines() if line.strip().startswith("pick:"))
    assert "grasp: top" in pick, pick
    refinement.write_text(text.replace(pick, pick.replace("grasp: top", f"grasp: {layout.grasp}")))


def write_problem(folder: Path, model: str, layout: Layout) -> Path:
    """`folder/<model>` holding problem.pddl and scene.yaml, `folder/domains/blocks` beside it."""
    write_domain(folder / "domains", layout)
    problem = folder / model
    problem.mkdir(parents=True, exist_ok=True)
    (problem / "problem.pddl").write_text(PROBLEM.format(name=model.replace("_", "-")))
    (problem / "scene.yaml").write_text(scene_text(model, layout))
    return problem
