"""Reading a domain's `refinement.yaml` into a `Refinement`, checked against the domain.

`grasps:` bounds the free offset of each grasp kind (lgp.modes.declaration.GraspRanges):

    grasps:
      side: {height: [-0.5, 0.5]}   # fractions of the object's half height about its centre, in [-1, 1]
      top:  {depth: [0.01, 0.04]}   # [m] of the gripper frame below the top face (default: the robot's
                                    # grasp_depth; a suction tool always holds at its face)

The approach of either kind is along the gripper's axis z_g, by `approach` [m].
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lgp.input_files import MAX_TOLERANCE
from lgp.modes.declaration import (
    APPROACH,
    APPROACH_AXES,
    CONFIGURATION_TOLERANCE,
    DEFAULT_GRASPS,
    FREE_MOTIONS,
    GRASP_KINDS,
    GRASP_OFFSETS,
    MEANINGS,
    PLACEMENT_KINDS,
    SWITCH_KINDS,
    FluentDecl,
    GraspRanges,
    Refinement,
    SwitchDecl,
)
from lgp.problem.values import known_keys, number, numbers
from lgp.problem.yaml_file import YamlDoc, shown

#: every key of the file
TOP_KEYS = ("actions", "fluents", "symbolic", "stack_tolerance", "configuration_tolerance", "approach",
            "approach_axis",
            "grasps")
#: every key a fluent entry may have (an entry may also be the meaning alone)
FLUENT_KEYS = ("meaning", "args")
ROLE_KEYS = ("robot", "to", "object", "support")
#: every key a switch entry may have
SWITCH_KEYS = ("switch", *ROLE_KEYS, "grasp", "placement")
#: roles a switch kind needs, with what they name
REQUIRED_ROLES: dict[str, dict[str, str]] = {
    "grasp": {"object": "the object grasped"},
    "release": {"object": "the object released", "support": "where the object is placed"},
    "handover": {"object": "the object handed over", "robot": "the robot giving it",
                 "to": "the robot receiving it"},
    "move": {"robot": "the robot that moves"},
}
#: the only keys of a free motion's entry (it changes no object's mode)
MOVE_KEYS = ("switch", "robot")


def read_refinement(path: str | Path, params: dict[str, tuple[str, ...]],
                    arity: dict[str, int]) -> Refinement:
    """Parse `path`; `params` are each action schema's parameter names, `arity` each predicate's."""
    doc = YamlDoc(path)
    known_keys(doc, doc.data, TOP_KEYS)
    actions = doc.data.get("actions") or {}
    fluents = doc.data.get("fluents") or {}
    if not isinstance(actions, dict) or not isinstance(fluents, dict):
        raise doc.error("'actions' and 'fluents' must be mappings")
    switches = {str(n): _switch(doc, str(n), e, params) for n, e in actions.items()}
    decls = {str(p): _fluent(doc, str(p), e, arity) for p, e in fluents.items()}
    symbolic = _symbolic(doc, arity, decls)
    tol = _length(doc, doc.data.get("stack_tolerance", 0.005), "stack_tolerance")
    conf_tol = number(doc, doc.data.get("configuration_tolerance", CONFIGURATION_TOLERANCE),
                      "configuration_tolerance", lo=0.0, hi=MAX_TOLERANCE, unit="rad or m", lo_open=True)
    return Refinement(switches, decls, tol, _approach(doc), symbolic, conf_tol, _grasps(doc), _axes(doc))


def _symbolic(doc: YamlDoc, arity: dict[str, int], decls: dict[str, FluentDecl]) -> tuple[str, ...]:
    """`symbolic: [p, ...]`: the predicates declared symbolic-only (no geometric meaning, on
    purpose). Every predicate of the domain has a meaning or is listed here: one left out is
    refused, so that a forgotten meaning is not silently left unchecked by the certificate."""
    given = doc.data.get("symbolic") or []
    if not isinstance(given, list) or not all(isinstance(p, str) for p in given):
        boolean = isinstance(given, list) and any(isinstance(p, bool) for p in given)
        hint = " (YAML reads unquoted on/off/yes/no as booleans: quote the name)" if boolean else ""
        raise doc.error(f"expected a list of predicate names, got {shown(given)}{hint}", "symbolic")
    for i, predicate in enumerate(given):
        if predicate not in arity:
            raise doc.error(f"the domain has no predicate {predicate!r} "
                            f"(predicates: {', '.join(sorted(arity))})", "symbolic", i)
        if predicate in decls:
            raise doc.error(f"{predicate} has a meaning under 'fluents': it cannot be symbolic-only too",
                            "symbolic", i)
    missing = sorted(set(arity) - set(decls) - set(given))
    if missing:
        where = next((k for k in ("symbolic", "fluents") if k in doc.data), None)
        raise doc.error(f"predicate {missing[0]} has no geometric meaning: give it one under 'fluents' "
                        f"({', '.join(MEANINGS)}) or list it under 'symbolic' (symbolic-only)",
                        *([where] if where else []))
    return tuple(given)


def _length(doc: YamlDoc, value: Any, *keys: str) -> float:
    """A finite length in [0, MAX_TOLERANCE] [m] (a tolerance or an approach distance)."""
    return number(doc, value, *keys, lo=0.0, hi=MAX_TOLERANCE)


def _approach(doc: YamlDoc) -> tuple[tuple[str, float], ...]:
    """Pre-grasp / post-release distances per grasp kind: the defaults, overridden by `approach`."""
    given = doc.data.get("approach") or {}
    if not isinstance(given, dict):
        raise doc.error(f"expected a mapping of grasp kind to distance [m] ({', '.join(GRASP_KINDS)})",
                        "approach")
    out = dict(APPROACH)
    for kind, value in given.items():
        _one_of(doc, kind, GRASP_KINDS, "approach")
        out[str(kind)] = _length(doc, value, "approach", str(kind))
    return tuple(out.items())


def _axes(doc: YamlDoc) -> tuple[tuple[str, str], ...]:
    """The approach direction per grasp kind (`approach_axis: {side: vertical}`; default gripper)."""
    given = doc.data.get("approach_axis") or {}
    if not isinstance(given, dict):
        raise doc.error(f"expected a mapping of grasp kind to one of {', '.join(APPROACH_AXES)}",
                        "approach_axis")
    out = []
    for kind, value in given.items():
        _one_of(doc, kind, tuple(k for k in GRASP_KINDS if k != "point"), "approach_axis")
        _one_of(doc, value, APPROACH_AXES, "approach_axis", str(kind))
        out.append((str(kind), str(value)))
    return tuple(out)


#: per grasp kind with a free offset: the values its range may take, and their unit
OFFSET_LIMITS: dict[str, tuple[float, float, str]] = {
    "side": (-1.0, 1.0, "fractions of the object's half height about its centre"),
    "top": (0.0, MAX_TOLERANCE, "m below the object's top face"),
}


def _grasps(doc: YamlDoc) -> GraspRanges:
    """`grasps: {side: {height: [lo, hi]}, top: {depth: [lo, hi]}}`: the declared ranges of the
    grasps' free offsets, the defaults where none is given."""
    given = doc.data.get("grasps") or {}
    if not isinstance(given, dict):
        raise doc.error(f"expected a mapping of grasp kind ({', '.join(GRASP_OFFSETS)}) to its range, "
                        f"got {shown(given)}", "grasps")
    ranges = {}
    for kind, entry in given.items():
        if kind in GRASP_KINDS and kind not in GRASP_OFFSETS:
            raise doc.error(f"a {kind} grasp has no free offset to bound "
                            f"(grasps: {', '.join(GRASP_OFFSETS)})", "grasps", str(kind))
        _one_of(doc, kind, tuple(GRASP_OFFSETS), "grasps")
        key = GRASP_OFFSETS[kind]
        if not isinstance(entry, dict):
            raise doc.error(f"expected {{{key}: [lo, hi]}}, got {shown(entry)}", "grasps", kind)
        known_keys(doc, entry, (key,), "grasps", kind)
        if key in entry:
            ranges[kind] = _range(doc, entry[key], kind, "grasps", kind, key)
    side = ranges.get("side", DEFAULT_GRASPS.side_height)
    return GraspRanges(side_height=side, top_depth=ranges.get("top"))


def _range(doc: YamlDoc, value: Any, kind: str, *keys: str) -> tuple[float, float]:
    """`[lo, hi]`: two finite numbers within the kind's limits, lo ≤ hi."""
    lo_limit, hi_limit, unit = OFFSET_LIMITS[kind]
    lo, hi = numbers(doc, value, (2,), *keys, lo=lo_limit, hi=hi_limit, unit=unit, what="numbers [lo, hi]")
    if lo > hi:
        raise doc.error(f"lo {lo:g} is above hi {hi:g}: expected [lo, hi] ({unit})", *keys)
    return lo, hi


def _switch(doc: YamlDoc, name: str, entry: Any, params: dict[str, tuple[str, ...]]) -> SwitchDecl:
    keys = ("actions", name)
    if name not in params:
        raise doc.error(f"the domain has no action {name!r} (actions: {', '.join(sorted(params))})", *keys)
    if not isinstance(entry, dict):
        raise doc.error("expected a mapping with 'switch', 'object', ...", *keys)
    kind = entry.get("switch")
    _one_of(doc, kind, SWITCH_KINDS, *keys, "switch")
    allowed = MOVE_KEYS if kind in FREE_MOTIONS else SWITCH_KEYS
    unknown = sorted(str(k) for k in entry if k not in allowed)
    if unknown:
        why = " (a move changes no object's mode)" if kind in FREE_MOTIONS else ""
        raise doc.error(f"unknown key {shown(unknown[0])} (keys: {', '.join(allowed)}){why}",
                        *keys, unknown[0])
    for role in ROLE_KEYS:
        if role in entry and entry[role] not in params[name]:
            raise doc.error(f"{shown(entry[role])} is not a parameter of {name} ({', '.join(params[name])})",
                            *keys, role)
    for role, what in REQUIRED_ROLES[str(kind)].items():
        if role not in entry:
            raise doc.error(f"missing {role!r} (the parameter naming {what})", *keys)
    if kind == "handover" and entry["robot"] == entry["to"]:
        raise doc.error("'robot' and 'to' must be different parameters", *keys, "to")
    grasp = entry.get("grasp", "point")
    placement = entry.get("placement", "region")
    _one_of(doc, grasp, GRASP_KINDS, *keys, "grasp")
    _one_of(doc, placement, PLACEMENT_KINDS, *keys, "placement")
    return SwitchDecl(name, str(kind), entry.get("object"), entry.get("robot"), entry.get("support"),
                      str(grasp), str(placement), entry.get("to"))


def _fluent(doc: YamlDoc, predicate: str, entry: Any, arity: dict[str, int]) -> FluentDecl:
    keys = ("fluents", predicate)
    if predicate in ("True", "False"):
        raise doc.error("YAML reads unquoted on/off/yes/no as booleans: quote the predicate name (\"on\")",
                        "fluents")
    if predicate not in arity:
        raise doc.error(f"the domain has no predicate {predicate!r} (predicates: {', '.join(sorted(arity))})",
                        *keys)
    if isinstance(entry, dict):
        known_keys(doc, entry, FLUENT_KEYS, *keys)
    elif entry is not None and not isinstance(entry, str):
        raise doc.error(f"expected a meaning ({', '.join(MEANINGS)}) or {{meaning, args}}, "
                        f"got {shown(entry)}", *keys)
    meaning = entry if isinstance(entry, str) else (entry or {}).get("meaning")
    _one_of(doc, meaning, tuple(MEANINGS), *keys)
    roles = MEANINGS[str(meaning)]
    if isinstance(entry, dict) and "args" in entry:
        if not isinstance(entry["args"], list) or not all(isinstance(a, str) for a in entry["args"]):
            raise doc.error(f"expected a list of roles from {list(MEANINGS[str(meaning)])}, "
                            f"got {shown(entry['args'])}", *keys, "args")
        roles = tuple(entry["args"])
    elif arity[predicate] == len(roles) - 1 and roles[0] == "robot":
        roles = roles[1:]  # one robot: holding(b), handempty()
    if len(roles) != arity[predicate] or not set(roles) <= set(MEANINGS[str(meaning)]):
        raise doc.error(f"{predicate} has {arity[predicate]} arguments; give 'args' as roles from "
                        f"{list(MEANINGS[str(meaning)])}", *keys)
    return FluentDecl(predicate, str(meaning), roles)


def _one_of(doc: YamlDoc, value: Any, valid: tuple[str, ...], *keys: str) -> None:
    if not isinstance(value, str) or value not in valid:
        raise doc.error(f"{shown(value)} is not one of {', '.join(valid)}", *keys)
