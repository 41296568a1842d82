"""Generated towers of n boxes for the Panda (the budget and memory tests): the boxes stand on
the table around the tower spot, the goal stacks b1..bn bottom-up on the spot."""

from __future__ import annotations

import itertools
import math
import shutil
from pathlib import Path

MODELS = Path(__file__).resolve().parents[2] / "models"


def box_positions(n: int) -> list[tuple[float, float]]:
    """n table positions 0.38-0.62 m from the base, 9 cm apart, clear of the spot at (0.5, 0.1)."""
    ring = [(0.5 + 0.22 * math.cos(a), 0.1 + 0.22 * math.sin(a)) for a in
            (math.radians(d) for d in range(-150, 151, 30))]
    ring = [(x, y) for x, y in ring if 0.3 <= math.hypot(x, y) <= 0.68 and 0.27 <= x <= 0.83]
    extra = [(0.45, -0.25), (0.6, -0.1), (0.4, 0.3), (0.6, 0.3), (0.7, 0.0), (0.35, -0.05)]
    spots = ring + [p for p in extra if all(math.dist(p, q) > 0.09 for q in ring)]
    if len(spots) < n:
        raise ValueError(f"room for {len(spots)} boxes, not {n}")
    return spots[:n]


def write_tower(folder: Path, n: int, steps: int = 15) -> Path:
    """A problem folder `folder` (created) stacking n boxes; the blocks domain copied beside it."""
    folder.mkdir(parents=True, exist_ok=True)
    domains = folder.parent / "domains"
    if not domains.exists():
        shutil.copytree(MODELS / "domains", domains)
    boxes = [f"b{i}" for i in range(1, n + 1)]
    goal = " ".join(["(on b1 spot)"] + [f"(on {a} {b})" for b, a in itertools.pairwise(boxes)])
    (folder / "problem.pddl").write_text(
        f"(define (problem panda-tower{n})\n  (:domain blocks)\n"
        f"  (:objects panda - robot {' '.join(boxes)} - movable table spot - surface)\n"
        f"  (:init (handempty panda) {' '.join(f'(on {b} table) (clear {b})' for b in boxes)})\n"
        f"  (:goal (and {goal})))\n")
    objects = "\n".join(f"  {b}: {{shape: box, size: [0.05, 0.05, 0.05], pose: [{x:.3f}, {y:.3f}, 0.025]}}"
                        for b, (x, y) in zip(boxes, box_positions(n)))
    (folder / "scene.yaml").write_text(
        f"domain: ../domains/blocks\nrobots:\n  panda: {{model: panda, base: [0.0, 0.0, 0.0]}}\n"
        "obstacles:\n  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}\n"
        f"objects:\n{objects}\n"
        "supports:\n  table: {body: table}\n  spot: {region: [0.47, 0.07, 0.53, 0.13], height: 0.0}\n"
        f"options: {{margin: 0.01, steps: {steps}, substeps: 1}}\n")
    return folder
