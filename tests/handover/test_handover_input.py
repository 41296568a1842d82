"""Bad handover declarations are bad input: one InputError naming refinement.yaml and its line."""

from __future__ import annotations

from pathlib import Path

import pytest

import lgp

HANDOVER_LINE = 'handover: {switch: handover, robot: "?from", to: "?to", object: "?b", grasp: side}'


@pytest.mark.parametrize(("entry", "words"), [
    ('handover: {switch: handover, robot: "?from", receiver: "?to", object: "?b"}',
     ("unknown key 'receiver'",)),
    ('handover: {switch: handover, robot: "?from", object: "?b", grasp: side}',
     ("missing 'to'", "receiving")),
    ('handover: {switch: handover, robot: "?from", to: "?x", object: "?b"}',
     ("'?x' is not a parameter of handover",)),
    ('handover: {switch: handover, robot: "?from", to: "?from", object: "?b"}', ("must be different",)),
    ('handover: {switch: handover, to: "?to", object: "?b"}', ("missing 'robot'", "giving")),
    ('handover: {switch: handover, robot: "?from", to: "?to", object: "?b", grasp: hug}',
     ("'hug' is not one of",)),
])
def test_bad_handover_entry(copy_handover, entry: str, words: tuple[str, ...]) -> None:  # type: ignore[no-untyped-def]
    folder: Path = copy_handover()
    refinement = folder.parent / "domains" / "handover" / "refinement.yaml"
    text = refinement.read_text()
    assert text.count(HANDOVER_LINE) == 1
    refinement.write_text(text.replace(HANDOVER_LINE, entry))
    line = 1 + text.splitlines().index("  " + HANDOVER_LINE)
    with pytest.raises(lgp.InputError) as err:
        lgp.load(folder)
    message = str(err.value)
    assert Path(str(err.value.path)).resolve() == refinement.resolve() and err.value.line == line, message
    assert len(message.splitlines()) == 1 and "actions.handover" in message
    for w in words:
        assert w in message, (w, message)
