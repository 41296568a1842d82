"""The bad-input cases of issue 12, one per hole the adversarial corpus found, each with the
exact answer `lgp.load` (or `lgp.read_skeleton`) must now give: the file, the line and the
message (its key path first where a YAML key is at fault).

A case edits a copy of a bundled problem (badinput_helpers.copy_problem); `{root}` in its
message is the folder the copy was made in, `{folder}` the copied problem.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from badinput_helpers import domain_files

from lgp.bundled import domain_names

LAUGHS = "".join(f"{c}: &{c} [{', '.join([f'*{p}'] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
LAUGHS = 'a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n' + LAUGHS
MiB = 1024 * 1024


@dataclass(frozen=True)
class Case:
    """`edit` changes the copied problem folder; the answer must be an InputError naming
    `file(folder)` at `line` with exactly `message`. `skeleton`: read folder/sk.yaml after loading."""

    id: str
    problem: str
    edit: Callable[[Path], None]
    file: Callable[[Path], Path]
    line: int | None
    message: str
    skeleton: bool = False
    target: Callable[[Path], Path] | None = None  # what is loaded (default: the folder)


def replace_once(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {path}"
    path.write_text(text.replace(old, new))


def scene(f: Path) -> Path:
    return f / "scene.yaml"


def problem(f: Path) -> Path:
    return f / "problem.pddl"


def domain(f: Path) -> Path:
    return domain_files(f)[0]


def refinement(f: Path) -> Path:
    return domain_files(f)[1]


def point_urdf(f: Path) -> Path:
    return f.parent / "robots" / "point_xy" / "point_xy.urdf"


def skeleton_file(f: Path) -> Path:
    return f / "sk.yaml"


def in_scene(old: str, new: str) -> Callable[[Path], None]:
    return lambda f: replace_once(scene(f), old, new)


def appended(file: Callable[[Path], Path], text: str) -> Callable[[Path], None]:
    return lambda f: file(f).write_text(file(f).read_text() + text)


def written(file: Callable[[Path], Path], content: str | bytes) -> Callable[[Path], None]:
    def edit(f: Path) -> None:
        if isinstance(content, bytes):
            file(f).write_bytes(content)
        else:
            file(f).write_text(content)
    return edit


def utf16(file: Callable[[Path], Path]) -> Callable[[Path], None]:
    return lambda f: file(f).write_text(file(f).read_text(), encoding="utf-16")


def device(file: Callable[[Path], Path], dev: str) -> Callable[[Path], None]:
    def edit(f: Path) -> None:
        file(f).unlink()
        os.symlink(dev, file(f))
    return edit


def with_skeleton(text: str) -> Callable[[Path], None]:
    return lambda f: skeleton_file(f).write_text(text)


def nested_blocks(depth: int) -> str:
    """A key `extra` nesting `depth` mappings in block style."""
    levels = "".join("  " * (i + 1) + f"k{i}:\n" for i in range(depth))
    return "extra:\n" + levels + "  " * (depth + 1) + "v: 1\n"


def mesh_link(f: Path) -> None:
    mesh = '    <collision><geometry><mesh filename="nowhere.stl"/></geometry></collision>\n'
    replace_once(point_urdf(f), '  <link name="base">\n', '  <link name="base">\n' + mesh)


def deep_goal(f: Path) -> None:
    goal = "(:goal " + "(and " * 1000 + "(on box shelf)" + ")" * 1001
    replace_once(problem(f), "(:goal (on box shelf))", goal)


def many_objects(f: Path) -> None:
    names = " ".join(f"b{i}" for i in range(10_000))
    replace_once(problem(f), "box - movable", f"box {names} - movable")


def huge_objects(f: Path) -> None:
    names = " ".join(f"b{i}" for i in range(10 * MiB // 8))
    replace_once(problem(f), "box - movable", f"box {names} - movable")


def planar_urdf(f: Path) -> Path:
    return f.parent / "robots" / "planar2r" / "planar2r.urdf"


def replaced_by_folder(file: Callable[[Path], Path]) -> Callable[[Path], None]:
    def edit(f: Path) -> None:
        file(f).unlink()
        file(f).mkdir()
    return edit


def replaced_by_fifo(file: Callable[[Path], Path]) -> Callable[[Path], None]:
    def edit(f: Path) -> None:
        file(f).unlink()
        os.mkfifo(file(f))
    return edit


def prepended(file: Callable[[Path], Path], text: str) -> Callable[[Path], None]:
    return lambda f: file(f).write_text(text + file(f).read_text())


def in_refinement(old: str, new: str) -> Callable[[Path], None]:
    return lambda f: replace_once(refinement(f), old, new)


GRIPPER = "    gripper: gripper\n"
PANDA_BASE = "    base: [0.0, 0.0, 0.0]\n"
BOX_POSE = "pose: [0.2, 0.2, 0.02]"
TABLE = "0.3, 0.3], height: 0.0"
ALIAS = "YAML alias *{} (lgp does not expand aliases: write the value out)"
ENTITIES = '<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa">]>\n<robot name="&a;"/>\n'
NO_LINKS = '<?xml version="1.0"?>\n<robot name="x"></robot>\n'
NOT_A_PROBLEM = ("not a problem: give a problem folder (with problem.pddl and scene.yaml) "
                 "or its problem .pddl file")
ROBOT_KEYS = "model, urdf, srdf, base, start, gripper, fingers, hand, tool, grasp_depth"
REFINEMENT_KEYS = ("actions, fluents, symbolic, stack_tolerance, configuration_tolerance, approach, "
                   "approach_axis, grasps")
FINITE = "expected finite numbers in [-1000, 1000]"

CASES: list[Case] = [
    # --- tracebacks instead of an error -----------------------------------------------------------
    Case("binary-scene", "seed_lab", written(scene, b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"),
         scene, 3, "not a UTF-8 text file (binary: a NUL byte at offset 8)"),
    Case("invalid-utf8-scene", "seed_lab", written(scene, b"robots:\n  r\xe9: {}\n"),
         scene, 2, "not a UTF-8 text file (byte 0xe9 at offset 11)"),
    Case("utf16-scene", "seed_lab", utf16(scene),
         scene, None, "not a UTF-8 text file (UTF-16: save the YAML file as UTF-8)"),
    Case("binary-refinement", "seed_lab", written(refinement, bytes(range(256))),
         refinement, 1, "not a UTF-8 text file (binary: a NUL byte at offset 0)"),
    Case("utf16-refinement", "seed_lab", utf16(refinement),
         refinement, None, "not a UTF-8 text file (UTF-16: save the YAML file as UTF-8)"),
    Case("utf16-domain", "seed_lab", utf16(domain),
         domain, None, "not a UTF-8 text file (UTF-16: save the PDDL file as UTF-8)"),
    Case("binary-problem", "seed_lab", written(problem, b"(define \x00\x01\x02"),
         problem, 1, "not a UTF-8 text file (binary: a NUL byte at offset 8)"),
    Case("urdf-not-xml", "seed_lab", written(point_urdf, "this is not XML\n"),
         point_urdf, 1, "robot r: not a valid URDF (XML: syntax error)"),
    Case("urdf-no-links", "seed_lab", written(point_urdf, NO_LINKS),
         point_urdf, None, "robot r: the URDF has no <link> element"),
    Case("urdf-missing-mesh", "seed_lab", mesh_link,
         point_urdf, 7, "robot r: collision mesh nowhere.stl not found "
                        "(looked in {share}, {root}/robots/point_xy)"),
    Case("urdf-entities", "seed_lab", written(point_urdf, ENTITIES),
         point_urdf, 2, "robot r: URDF declares XML entities (<!ENTITY), which lgp does not expand"),
    Case("fingers-3", "seed_lab", in_scene(GRIPPER, GRIPPER + "    fingers: 3\n"),
         scene, 9, "robots.r.fingers: expected a list of finger joints (names), got 3"),
    Case("hand-3", "seed_lab", in_scene(GRIPPER, GRIPPER + "    hand: 3\n"),
         scene, 9, "robots.r.hand: expected a list of hand links (names), got 3"),
    Case("start-string", "seed_lab", in_scene("start: [0.1, 0.1]", "start: abc"),
         scene, 7, "robots.r.start: expected a list of joint values or a mapping joint: value [rad or m], "
                   "got 'abc'"),
    Case("start-list-in-list", "seed_lab", in_scene("start: [0.1, 0.1]", "start: [[0.1], 0.1]"),
         scene, 7, f"robots.r.start: element 1 is [0.1]; {FINITE} rad or m"),
    Case("start-list-as-joint-value", "seed_lab", in_scene("start: [0.1, 0.1]", "start: {x: [0.1], y: 0.1}"),
         scene, 7, "robots.r.start.x: expected a number in [-1000, 1000] rad or m, got [0.1]"),
    Case("start-string-as-joint-value", "seed_lab", in_scene("start: [0.1, 0.1]", "start: {x: abc, y: 0.1}"),
         scene, 7, "robots.r.start.x: expected a number in [-1000, 1000] rad or m, got 'abc'"),
    Case("steps-inf", "seed_lab", in_scene("steps: 12", "steps: .inf"),
         scene, 18, "options.steps: expected a whole number in [1, 1000], got inf"),
    Case("steps-nan", "seed_lab", in_scene("steps: 12", "steps: .nan"),
         scene, 18, "options.steps: expected a whole number in [1, 1000], got nan"),
    Case("stack-tolerance-string", "seed_lab", appended(refinement, "stack_tolerance: five mm\n"),
         refinement, 10, "stack_tolerance: expected a number in [0, 1] m, got 'five mm'"),
    Case("stack-tolerance-list", "seed_lab", appended(refinement, "stack_tolerance: [0.005]\n"),
         refinement, 10, "stack_tolerance: expected a number in [0, 1] m, got [0.005]"),
    Case("yaml-1000-deep-flow", "seed_lab", appended(scene, "extra: " + "[" * 1000 + "]" * 1000 + "\n"),
         scene, 19, "YAML syntax error: exceeded maximum nesting depth"),
    Case("yaml-40-deep-blocks", "seed_lab", appended(scene, nested_blocks(40)),
         scene, 51, "YAML nested more than 32 levels deep"),
    Case("dev-zero-domain", "seed_lab", device(domain, "/dev/zero"),
         domain, None, "is a character device, not a PDDL file"),
    Case("dev-urandom-refinement", "seed_lab", device(refinement, "/dev/urandom"),
         refinement, None, "is a character device, not a YAML file"),
    Case("fifo-scene", "seed_lab", replaced_by_fifo(scene),
         scene, None, "is a fifo, not a YAML file"),
    Case("folder-as-refinement", "seed_lab", replaced_by_folder(refinement),
         refinement, None, "is a directory, not a YAML file"),
    Case("dev-zero-urdf", "seed_lab", in_scene("../robots/point_xy/point_xy.urdf", "/dev/zero"),
         scene, 5, "robots.r.urdf: URDF /dev/zero is a character device, not a URDF file"),
    Case("urdf-as-problem", "seed_lab", lambda f: None,
         planar_urdf, None, NOT_A_PROBLEM, target=planar_urdf),
    # --- hangs ----------------------------------------------------------------------------------
    Case("pddl-10mb-objects", "seed_lab", huge_objects,
         problem, None, "PDDL file larger than 128 kB (lgp reads at most 131072 bytes)"),
    Case("pddl-1000-deep-and", "seed_lab", deep_goal,
         problem, 5, "parentheses nested more than 64 deep"),
    Case("pddl-10000-objects", "seed_lab", many_objects,
         problem, 3, "the task grounds to up to 40004 actions (pick: 20002) over 10004 objects; "
                     "lgp grounds at most 20000"),
    Case("scene-10mb", "seed_lab", appended(scene, "# padding\n" * MiB),
         scene, None, "YAML file larger than 128 kB (lgp reads at most 131072 bytes)"),
    Case("laughs-scene", "seed_lab", prepended(scene, LAUGHS),
         scene, 2, ALIAS.format("a")),
    Case("laughs-refinement", "seed_lab", prepended(refinement, LAUGHS),
         refinement, 2, ALIAS.format("a")),
    Case("laughs-domain-key", "seed_lab", appended(scene, "x: &x [1, 2, 3]\ndomain: [*x, *x, *x]\n"),
         scene, 20, ALIAS.format("x")),
    Case("laughs-skeleton", "seed_lab", with_skeleton(LAUGHS + "skeleton: [[pick, r, box, table]]\n"),
         skeleton_file, 2, ALIAS.format("a"), skeleton=True),
    Case("steps-1e6", "seed_lab", in_scene("steps: 12", "steps: 1000000"),
         scene, 18, "options.steps: expected a whole number in [1, 1000], got 1000000"),
    Case("steps-1e30", "seed_lab", in_scene("steps: 12", "steps: 1.0e+30"),
         scene, 18, "options.steps: expected a whole number in [1, 1000], got 1e+30"),
    # --- accepted, and solved anyway --------------------------------------------------------------
    Case("substeps-0", "seed_lab", in_scene("substeps: 1", "substeps: 0"),
         scene, 18, "options.substeps: expected a whole number in [1, 50], got 0"),
    Case("substeps-negative", "seed_lab", in_scene("substeps: 1", "substeps: -3"),
         scene, 18, "options.substeps: expected a whole number in [1, 50], got -3"),
    Case("margin-negative", "seed_lab", in_scene("margin: 0.02", "margin: -0.01"),
         scene, 18, "options.margin: -0.01 is not a finite number in [0, 1] m"),
    Case("margin-nan", "seed_lab", in_scene("margin: 0.02", "margin: .nan"),
         scene, 18, "options.margin: nan is not a finite number in [0, 1] m"),
    Case("stack-tolerance-negative", "seed_lab", appended(refinement, "stack_tolerance: -0.005\n"),
         refinement, 10, "stack_tolerance: -0.005 is not a finite number in [0, 1] m"),
    Case("missing-srdf", "gantry_tight", in_scene("gantry_xz/gantry_xz.srdf", "gantry_xz/nowhere.srdf"),
         scene, 8, "robots.g.srdf: SRDF {root}/robots/gantry_xz/nowhere.srdf not found; bundled robots: "
         "gantry_xz, planar2r, planar2r_free, planar2r_gripper, point_xy"),
    # --- errors that did not name the file --------------------------------------------------------
    Case("nan-pose", "seed_lab", in_scene(BOX_POSE, "pose: [0.2, .nan, 0.02]"),
         scene, 14, f"objects.box.pose: element 2 is nan; {FINITE} m"),
    Case("nan-quaternion", "seed_lab", in_scene(BOX_POSE, "pose: [0.2, 0.2, 0.02, 0, 0, .nan, 1]"),
         scene, 14, f"objects.box.pose: element 6 is nan; {FINITE} m"),
    Case("nan-base", "seed_lab", in_scene("base: [0.0, 0.0, 0.035]", "base: [0.0, 0.0, .nan]"),
         scene, 6, f"robots.r.base: element 3 is nan; {FINITE} m"),
    Case("nan-start", "seed_lab", in_scene("start: [0.1, 0.1]", "start: [.nan, 0.1]"),
         scene, 7, f"robots.r.start: element 1 is nan; {FINITE} rad or m"),
    Case("nan-region", "seed_lab", in_scene("region: [0.0, 0.0, 0.3, 0.3]", "region: [0.0, 0.0, .nan, 0.3]"),
         scene, 16, f"supports.table.region: element 3 is nan; {FINITE} m"),
    Case("nan-height", "seed_lab", in_scene(TABLE, "0.3, 0.3], height: .nan"),
         scene, 16, "supports.table.height: nan is not a finite number in [-1000, 1000] m"),
    Case("inf-size", "seed_lab", in_scene("size: [0.04, 0.04, 0.04]", "size: [0.04, .inf, 0.04]"),
         scene, 14, "objects.box.size: element 2 is inf; expected finite numbers in [0, 1000] m"),
    Case("start-outside-limits", "panda_pick_place",
         in_scene(PANDA_BASE, PANDA_BASE + "    start: {panda_joint4: 0.5}\n"),
         scene, 7, "robots.panda.start: panda_joint4 = 0.5 is outside its limits [-3.07, -0.07]"),
    Case("start-list-outside-limits", "seed_lab", in_scene("start: [0.1, 0.1]", "start: [0.1, 1.5]"),
         scene, 7, "robots.r.start: y = 1.5 is outside its limits [-0.20, 1.20]"),
    # --- unknown keys inside an entry -------------------------------------------------------------
    Case("object-color", "seed_lab", in_scene(BOX_POSE + "}", BOX_POSE + ", color: red}"),
         scene, 14, "objects.box.color: unknown key 'color' (allowed: shape, size, pose)"),
    Case("obstacle-color", "seed_lab", in_scene("0.5, 0.05]}", "0.5, 0.05], color: red}"),
         scene, 10, "obstacles.disc.color: unknown key 'color' (allowed: shape, size, pose)"),
    Case("robot-color", "seed_lab", in_scene(GRIPPER, GRIPPER + "    color: red\n"),
         scene, 9, f"robots.r.color: unknown key 'color' (allowed: {ROBOT_KEYS})"),
    Case("support-color", "seed_lab", in_scene(TABLE + "}", TABLE + ", color: red}"),
         scene, 16, "supports.table.color: unknown key 'color' (allowed: region, height, body)"),
    Case("option-misspelt", "seed_lab", in_scene("substeps: 1", "substep: 1"),
         scene, 18, "options.substep: unknown key 'substep' (allowed: margin, steps, substeps)"),
    Case("fluent-entry-key", "seed_lab",
         in_refinement("holding: holding ", "holding: {meaning: holding, color: red} "),
         refinement, 8, "fluents.holding.color: unknown key 'color' (allowed: meaning, args)"),
    Case("refinement-top-key", "seed_lab", appended(refinement, "stack_tolerence: 0.005\n"),
         refinement, 10, f"stack_tolerence: unknown key 'stack_tolerence' (allowed: {REFINEMENT_KEYS})"),
    Case("skeleton-top-key", "seed_lab", with_skeleton("skeletons: [[pick, r, box, table]]\n"),
         skeleton_file, 1, "skeletons: unknown key 'skeletons' (allowed: problem, skeleton)", skeleton=True),
    # --- more found on the way ----------------------------------------------------------------------
    Case("repeated-key", "seed_lab", appended(scene, "objects: {}\n"),
         scene, 19, "key 'objects' repeated (first on line 13)"),
    Case("name-used-twice", "seed_lab", in_scene("  box: {shape: box", "  disc: {shape: box"),
         scene, 14, "objects.disc: the name is already used in obstacles"),
    Case("domain-folder-missing", "seed_lab", appended(scene, "domain: ../nowhere\n"),
         scene, 19, "domain: ../nowhere not found (no folder {folder}/../nowhere); bundled domains: "
                    + ", ".join(domain_names()) + ": name one, or give the folder of domain.pddl and "
                    "refinement.yaml relative to the scene"),
    Case("height-without-region", "seed_lab",
         in_scene("supports:\n", "supports:\n  top: {body: disc, height: 0.1}\n"),
         scene, 16, "supports.top.height: a 'height' needs a 'region' (a body's top face has its own "
                    "height)"),
]
