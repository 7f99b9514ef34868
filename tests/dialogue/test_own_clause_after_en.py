"""A clause after a pause that opens with the speaker's own ("the green one then, my eyes",
heldout45 h45-en-4-014; "…, my customer wants a navy hem", h45-en-3-005) is a piece of its
own, read as the remarks beside an answer or a request are: "my eyes" is no thing to find,
and what someone of the speaker's wants that the table has none of is told, not asked."""

from __future__ import annotations

import pytest

from sortbot.scene import parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: reels: a big red 1, a small green 2, a big blue 3, a small blue 4; a green bowl 5, a tray 6
_BENCH = parse_map("""<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="reel" color="red" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.09"/>
  <object id="2" name="reel" color="green" shape="cylinder" x="0.40" y="0.05" z="0.66" size="0.05"/>
  <object id="3" name="reel" color="blue" shape="cylinder" x="0.40" y="-0.10" z="0.66" size="0.09"/>
  <object id="4" name="reel" color="blue" shape="cylinder" x="0.40" y="-0.25" z="0.66" size="0.05"/>
  <object id="5" name="bowl" color="green" shape="cylinder" x="0.70" y="0.40" z="0.65" size="0.20"/>
  <object id="6" name="tray" color="white" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
""")


@pytest.mark.parametrize(
    "answer", ["Right, the green one then, my head.", "The green one, sorry, my ears."]
)
def test_my_eyes_after_an_answer(session_en: SessionFactory, answer: str) -> None:
    replies = talk(
        session_en,
        "The yellow reel, put it away.",
        answer,
        "The bowl.",
        "yes",
        scene=_BENCH,
    )
    assert replies[1].act == "ask", [r.text for r in replies]
    assert moves(replies[-1]) == ({2}, {5}), [r.text for r in replies]


def test_what_another_wants_is_told(session_en: SessionFactory) -> None:
    replies = talk(
        session_en,
        "Blue reels in the tray, my neighbour wants a navy scarf.",
        "Both.",
        "yes",
        scene=_BENCH,
    )
    assert moves(replies[-1]) == ({3, 4}, {6}), [r.text for r in replies]
