"""An adverb between a subject and its verb ("I nearly sat on the scissors just now!",
heldout45 h45-en-3-004; "we almost felt …") leaves the subject the verb's context: the
word after it is the verb, not a noun ("sat", "felt"), so the clause is a statement, the story
told before the request, and its things are not where the request's go."""

from __future__ import annotations

import pytest

from sortbot.language.base import Language
from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a gold thimble 1 and a silver one 2; a pink box 3 left, a brown basket 4 right
_TABLE = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="thimble" color="gold" shape="cylinder" x="0.45" y="0.10" z="0.64" size="0.03"/>
  <object id="2" name="thimble" color="silver" shape="cylinder" x="0.45" y="-0.05" z="0.64" size="0.03"/>
  <object id="3" name="box" color="pink" shape="box" x="0.35" y="0.45" z="0.65" size="0.22"/>
  <object id="4" name="basket" color="brown" shape="box" x="0.75" y="-0.30" z="0.65" size="0.24"/>
</semantic_map>
""")


@pytest.mark.parametrize("said", ["I nearly sat on it", "we almost felt it"])
def test_the_verb_after_an_adverb(english: Language, said: str) -> None:
    assert english.analyse(said).tokens[2].pos == "VERB", english.analyse(said).tokens


def test_the_story_before_the_request_goes(session_en: SessionFactory) -> None:
    asked, proposal, done = talk(
        session_en,
        "I nearly sat on the box just now! Put the gold thimble away, please.",
        "In the basket.",
        "yes",
        scene=_TABLE,
    )
    assert asked.act == "ask", asked.text
    assert moves(done) == ({1}, {4}), proposal.text
