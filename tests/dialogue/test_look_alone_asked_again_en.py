"""A question asked anew right after the robot said that nothing fits ("Where's the green
kettle?" - "There is no green kettle on the platform, but there is a silver kettle." - "No
green one? Where's the silver one, then?", heldout45 h45-en-2-014): the thing said by its look
alone is of the kind just talked about (the silver kettle), not every silver thing."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: a silver kettle 1, a silver spoon 2, a red cup 3; a basket 4
_KITCHEN = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="kettle" color="silver" shape="cylinder" x="0.40" y="0.20" z="0.70" size="0.18"/>
  <object id="2" name="spoon" color="silver" shape="box" x="0.40" y="-0.10" z="0.64" size="0.12"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.55" y="0.00" z="0.66" size="0.09"/>
  <object id="4" name="basket" color="brown" shape="box" x="0.75" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


@pytest.mark.parametrize(
    "again", ["Where is the silver one?", "No green one? The silver one then, where is it?"]
)
def test_the_look_alone_is_of_the_kind_asked(session_en: SessionFactory, again: str) -> None:
    first, answer = talk(session_en, "Where is the green kettle?", again, scene=_KITCHEN)
    assert first.act == "mismatch", first.text
    assert answer.act == "inform", answer.text
    assert "kettle" in answer.text and "spoon" not in answer.text, answer.text
