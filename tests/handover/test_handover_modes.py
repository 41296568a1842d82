"""The handover skeleton's modes and collision rules, from the declaration alone (no solve):
who holds the box in each mode, which hands may touch it in each segment, where the fingers
close, and that the two robots keep the margin from each other throughout."""

from __future__ import annotations

from lgp.refinement.modes import Mode, gripped, hand_exclusions
from lgp.refinement.pairs import mode_pairs


def test_switches_of_the_skeleton(handover) -> None:  # type: ignore[no-untyped-def]
    _, _, switches, _ = handover
    assert [(s.kind, s.robot, s.to, s.object) for s in switches] == [
        ("grasp", "a", None, "b1"), ("handover", "a", "b", "b1"), ("release", "b", None, "b1")]
    assert [(s.taker, s.leaver) for s in switches] == [("a", None), ("b", "a"), (None, "b")]
    assert switches[1].grasp == "side" and switches[0].grasp == "top"


def test_mode_sequence(handover) -> None:  # type: ignore[no-untyped-def]
    """Resting on table_a; held by a (top); held by b alone (side); resting on the goal."""
    _, _, _, modes = handover
    assert modes == [
        Mode((), (("b1", "table_a"),)),
        Mode((("b1", "a"),), (), (("b1", "top"),)),
        Mode((("b1", "b"),), (), (("b1", "side"),)),
        Mode((), (("b1", "goal"),)),
    ]


def test_hand_exclusions_around_the_handover(handover) -> None:  # type: ignore[no-untyped-def]
    """Both hands may touch the box in the segments before and after the handover keyframe;
    only a while approaching it, only b after placing it."""
    _, _, switches, modes = handover
    both = {("a", "b1"), ("b", "b1")}
    assert [hand_exclusions(switches, modes, j) for j in range(4)] == [{("a", "b1")}, both, both, {("b", "b1")}]


def test_fingers_close_like_a_release_and_a_grasp(handover) -> None:  # type: ignore[no-untyped-def]
    """Inside a segment the holder's fingers are closed; at the handover keyframe (segments 1
    and 2) both robots' are; at the pick keyframe a's, at the place keyframe nobody's."""
    _, _, switches, modes = handover
    assert gripped(modes, switches, (0,)) == {}
    assert gripped(modes, switches, (0, 1)) == {"a": "b1"}
    assert gripped(modes, switches, (1,)) == {"a": "b1"}
    assert gripped(modes, switches, (1, 2)) == {"a": "b1", "b": "b1"}
    assert gripped(modes, switches, (2,)) == {"b": "b1"}
    assert gripped(modes, switches, (2, 3)) == {}


def test_robots_keep_the_margin_from_each_other(handover) -> None:  # type: ignore[no-untyped-def]
    """Every link of a against every link of b is a moving pair with the scene's margin, in
    every mode, the hands included (both hold the box, they must not touch each other)."""
    problem, _, switches, modes = handover
    world, margin = problem.world, problem.scene.options.margin
    expected = {(la, lb) for la in world.links("a") for lb in world.links("b")}
    for j, mode in enumerate(modes):
        pairs = mode_pairs(world, mode, hand_exclusions(switches, modes, j), margin)
        cross = {(p.a, p.b): p for p in pairs if p.a[0] == p.b[0] == "link" and p.a[1] != p.b[1]}
        assert set(cross) == expected
        assert all(p.margin == margin and p.moving for p in cross.values())


def test_hands_may_touch_the_box_only_where_excluded(handover) -> None:  # type: ignore[no-untyped-def]
    problem, _, switches, modes = handover
    world = problem.world
    for j, mode in enumerate(modes):
        excl = hand_exclusions(switches, modes, j)
        pairs = {(p.a, p.b) for p in mode_pairs(world, mode, excl, 0.01)}
        for r in ("a", "b"):
            hand_pairs = {(link, ("object", "b1")) for link in world.hand(r)}
            assert hand_pairs.isdisjoint(pairs) == ((r, "b1") in excl), (j, r)
            arm = {(link, ("object", "b1")) for link in world.links(r)} - hand_pairs
            assert arm <= pairs
