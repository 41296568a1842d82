"""`lgp new NAME`: a working problem folder to start a new problem from.

It writes `NAME/problem.pddl` and `NAME/scene.yaml`: the Panda moves a 5 cm box from a table
into a goal region, in the bundled `blocks` domain (`domain: blocks`), so the folder works
wherever it is written and `lgp solve NAME` solves it. Every key of the scene carries a comment
(and the optional robot keys are shown, commented out), so it can be edited without the manual.
"""

from __future__ import annotations

import re
from pathlib import Path

from lgp.errors import LgpError

PROBLEM = """\
; The symbolic task (written by `lgp new`): objects, initial state s_0 and goal G, in the
; bundled domain `blocks` (models/domains/blocks: types robot, movable, surface; actions
; pick, place, stack). Every object is named as in scene.yaml: robots, objects, supports.
(define (problem {name})
  (:domain blocks)
  (:objects panda - robot b1 - movable table goal - surface)
  (:init (handempty panda) (on b1 table) (clear b1))
  (:goal (on b1 goal)))
"""

SCENE = """\
# The geometry of the task (written by `lgp new`): the Panda moves the 5 cm box b1 from the
# table into the goal region. `lgp check {folder}` checks it, `lgp solve {folder}` solves it.
# Lengths in metres, angles in radians; a pose is [x, y, z] or [x, y, z, qx, qy, qz, qw]
# (quaternion x, y, z, w).

# The domain: a bundled domain's name (blocks: pick, place and stack boxes; the others are in
# lgp's models/domains), or the folder of a domain.pddl and refinement.yaml, relative to this file.
domain: blocks

# The robots, by name.
robots:
  panda:                      # the robot's name (a `robot` of problem.pddl), then its keys
    model: panda              # a robot lgp knows (panda, ur5, ...), or `urdf: PATH` (and `srdf: PATH`)
    base: [0.0, 0.0, 0.0]     # the pose of the robot's base in the world
    # start: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.04, 0.04]  # joint values; default: the SRDF's
    # gripper: panda_hand_tcp # the frame that grasps (the panda's default)
    # grasp_depth: 0.02       # a top grasp's gripper frame this far below the top face; default: the centre

# Bodies that never move: {{shape: box | cylinder | sphere | capsule, size: [...], pose: [...]}}.
obstacles:
  table: {{shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}}   # its top face at z = 0

# Bodies the robots move, each named as a `movable` object of problem.pddl.
objects:
  b1: {{shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.025]}}    # a box's size: full extents

# Where objects rest, each named as a `surface` of problem.pddl; each lies on a real body.
supports:
  table: {{body: table}}                                    # the top face of the body `table`
  goal: {{region: [0.45, 0.15, 0.55, 0.25], height: 0.0}}   # [xmin, ymin, xmax, ymax] at height z = 0

# How the path is checked and resolved.
options:
  margin: 0.01      # clearance [m] kept between bodies that do not touch
  steps: 10         # path points per action
  substeps: 1       # collision checks between two path points
"""


def pddl_name(name: str) -> str:
    """`name` as a PDDL name: letters, digits, `-` and `_`, starting with a letter."""
    text = re.sub(r"[^A-Za-z0-9_-]", "-", name) or "problem"
    return text if text[0].isalpha() else f"p-{text}"


def write_problem(folder: str | Path) -> Path:
    """Write the problem folder `folder` (problem.pddl, scene.yaml); LgpError if it exists
    already (nothing is overwritten) or its parent folder does not."""
    target = Path(folder)
    if target.exists():
        raise LgpError(f"{target}: already exists (lgp new writes a new folder, it overwrites nothing)")
    if not target.parent.is_dir():
        raise LgpError(f"{target}: cannot write: folder {target.parent} does not exist")
    target.mkdir()
    (target / "problem.pddl").write_text(PROBLEM.format(name=pddl_name(target.name)))
    (target / "scene.yaml").write_text(SCENE.format(folder=target.name))
    return target
