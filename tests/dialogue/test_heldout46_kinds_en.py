"""Kinds of heldout46 (someone typing on a phone in a hurry), English: "away" leaves the
destination open, as "somewhere" does, so a place said before it ("put the film on the far left
away") or after "put away" ("put away the one on the left") is the object's, not where it goes;
"right away" is said of the time and leaves the place where it was. Scene and sentences of our
own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: A shelf of our own: 1-3 blue spools in a row (1 leftmost), a red bin (4, back).
_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spool" color="blue" shape="cylinder" x="0.40" y="0.30" z="0.64" size="0.05"/>
  <object id="2" name="spool" color="blue" shape="cylinder" x="0.40" y="0.05" z="0.64" size="0.05"/>
  <object id="3" name="spool" color="blue" shape="cylinder" x="0.40" y="-0.20" z="0.64" size="0.05"/>
  <object id="4" name="bin" color="red" shape="box" x="0.75" y="0.00" z="0.65" size="0.28"/>
</semantic_map>
"""  # fmt: skip


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    "say",
    [
        "put the spool on the far left away",
        "pls put away the spool on the left",
        "put the spool on the left away thx",
    ],
)
def test_away_leaves_the_place_to_the_object(
    session_en: SessionFactory, shelf: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=shelf)
    assert reply.act == "ask" and "which" not in reply.text.lower(), reply.text
