"""The handover skeleton's modes and collision rules, from the declaration alone (no solve):
who holds the box in each mode, which hands may touch it in each segment, where the fingers
close, and that the two robots keep the margin from each other throughout."""

from __future__ import annotations

from lgp.modes.modes import Mode
from lgp.refinement.contacts import gripped, hand_free, hand_near
from lgp.refinement.pairs import CONTACT, segment_pairs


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


def test_hands_free_only_while_holding_and_near_only_when_switching(handover) -> None:  # type: ignore[no-untyped-def]
    """A hand is free against the box only while it holds it (a top and a side grasp enclose
    nothing); it comes near it on the step into its grasp (a before the pick, b before the
    handover) and on the step out of its release (a after the handover, b after the place)."""
    _, _, switches, modes = handover
    a, b = ("a", "b1"), ("b", "b1")
    assert [hand_free(switches, modes, j) for j in range(4)] == [set(), {a}, {b}, set()]
    assert [hand_near(switches, modes, j, True, True) for j in range(4)] == [{a}, {b}, {a}, {b}]
    assert [hand_near(switches, modes, j, False, False) for j in range(4)] == [set()] * 4


def test_fingers_close_like_a_release_and_a_grasp(handover) -> None:  # type: ignore[no-untyped-def]
    """Inside a segment the holder's fingers are closed; at the handover keyframe (segments 1
    and 2) both robots' are; at the pick keyframe a's, at the place keyframe still b's."""
    _, _, switches, modes = handover
    assert gripped(modes, switches, (0,)) == {}
    assert gripped(modes, switches, (0, 1)) == {"a": "b1"}
    assert gripped(modes, switches, (1,)) == {"a": "b1"}
    assert gripped(modes, switches, (1, 2)) == {"a": "b1", "b": "b1"}
    assert gripped(modes, switches, (2,)) == {"b": "b1"}
    assert gripped(modes, switches, (2, 3)) == {"b": "b1"}


def test_robots_keep_the_margin_from_each_other(handover) -> None:  # type: ignore[no-untyped-def]
    """Every link of a against every link of b is a moving pair with the scene's margin, in
    every mode, the hands included (both hold the box, they must not touch each other)."""
    problem, _, switches, modes = handover
    world, margin = problem.world, problem.scene.options.margin
    expected = {(la, lb) for la in world.links("a") for lb in world.links("b")}
    for j, mode in enumerate(modes):
        pairs = segment_pairs(world, switches, modes, j, margin)
        cross = {(p.a, p.b): p for p in pairs if p.a[0] == p.b[0] == "link" and p.a[1] != p.b[1]}
        assert set(cross) == expected
        assert all(p.margin == margin and p.moving for p in cross.values())


def test_hands_may_touch_the_box_only_where_free(handover) -> None:  # type: ignore[no-untyped-def]
    """The hand pairs are absent exactly where the hand holds the box, at the contact bound
    (−0.25 mm, lgp.refinement.pairs.CONTACT) on the switching steps, at the scene's margin
    elsewhere; the arm keeps the margin throughout."""
    problem, _, switches, modes = handover
    world = problem.world
    for j in range(len(modes)):
        for ahead, behind in ((False, False), (True, True)):
            pairs = {(p.a, p.b): p.margin
                     for p in segment_pairs(world, switches, modes, j, 0.01, ahead, behind)}
            near = hand_near(switches, modes, j, ahead, behind)
            for r in ("a", "b"):
                hand_pairs = {(link, ("object", "b1")) for link in world.hand(r)}
                assert hand_pairs.isdisjoint(pairs) == ((r, "b1") in hand_free(switches, modes, j)), (j, r)
                want = CONTACT if (r, "b1") in near else 0.01
                assert all(pairs[k] == want for k in hand_pairs if k in pairs), (j, r)
                arm = {(link, ("object", "b1")) for link in world.links(r)} - hand_pairs
                assert all(pairs[k] == 0.01 for k in arm)
