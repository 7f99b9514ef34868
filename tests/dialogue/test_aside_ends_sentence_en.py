"""An aside cut out of the sentence it ended ("I had it at lunch, I'm sure. Where is the
kettle?", heldout45 h45-en-2-043 "I had it at breakfast, I'm sure. Where is …") leaves that
sentence ended: the story told before the question stays apart from it and goes, and the
question is asked of what it names (before, the two ran together and nothing was read)."""

from __future__ import annotations

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: a silver kettle 1, a red cup 2; a basket 3
_KITCHEN = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="kettle" color="silver" shape="cylinder" x="0.40" y="0.20" z="0.70" size="0.18"/>
  <object id="2" name="cup" color="red" shape="cylinder" x="0.55" y="0.00" z="0.66" size="0.09"/>
  <object id="3" name="basket" color="brown" shape="box" x="0.75" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


def test_the_question_after_the_aside(session_en: SessionFactory) -> None:
    answer = talk(session_en, "I had it at lunch, I'm sure. Where is the kettle?", scene=_KITCHEN)[
        0
    ]
    assert answer.act == "inform", answer.text
    assert "kettle" in answer.text, answer.text
