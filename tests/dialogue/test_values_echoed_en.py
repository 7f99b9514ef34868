"""A clause after a whole request that only says again values the request said of its things
("The red ribbon goes in the white box; red and white, like a wedding.", heldout45
h45-en-2-017) is a comment on them, no more things wanted: before, "red and white" were read
as two more things and the request was refused ("Please say it in parts")."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: cups: red 1, red 2, white 3; a brown box 4 (left) and a green basket 5 (right)
_SHELF = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.09"/>
  <object id="2" name="cup" color="red" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.09"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.09"/>
  <object id="4" name="box" color="brown" shape="box" x="0.70" y="0.40" z="0.65" size="0.22"/>
  <object id="5" name="basket" color="green" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


@pytest.mark.parametrize(
    "say",
    [
        "The white cup goes in the green basket; white and green, like my old kitchen.",
        "Put the white cup in the green basket, green and white.",
    ],
)
def test_values_said_again(session_en: SessionFactory, say: str) -> None:
    proposal, done = talk(session_en, say, "yes", scene=_SHELF)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({3}, {5}), proposal.text


def test_a_value_not_said_before_stays(session_en: SessionFactory) -> None:
    plain = talk(session_en, "Put the white cup in the green basket.", scene=_SHELF)[0]
    more = talk(session_en, "Put the white cup in the green basket; red and white.", scene=_SHELF)
    assert more[0].text != plain.text, plain.text
