"""Scraps of cloth named in Chinese (heldout45, a tailor's table: h45-zh-2-040
那块蓝碎布放进棕色的篮子): 碎布, 边角料 and 布头 are the scene's ``scrap`` things, so the
blue scrap is the one meant, never "a blue scrap, a blue pincushion or a blue button, which
one?" as though only the colour had been heard. In English "scrap" opening a clause before
an article stays the verb that takes back ("scrap the red one", test_name_as_opening_verb_en)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: scraps red 1, green 2; a green pincushion 3, a red thread spool 4; a tin 5, a basket 6
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="scrap" color="red" shape="box" x="0.32" y="0.20" z="0.68" size="0.11"/>
  <object id="2" name="scrap" color="green" shape="box" x="0.32" y="-0.05" z="0.68" size="0.11"/>
  <object id="3" name="pincushion" color="green" shape="cylinder" x="0.48" y="0.10" z="0.66" size="0.06"/>
  <object id="4" name="spool" color="red" shape="cylinder" x="0.48" y="-0.15" z="0.66" size="0.04"/>
  <object id="5" name="tin" color="silver" shape="cylinder" x="0.70" y="0.38" z="0.65" size="0.18"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.42" y="-0.42" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


@pytest.mark.parametrize(
    ("say", "meant", "to"),
    [
        ("绿色的碎布放到篮子里吧", {2}, 6),
        ("把那块红边角料搁进篮子", {1}, 6),
        ("绿布头放进篮子里", {2}, 6),
    ],
)
def test_the_chinese_words_name_the_scraps(
    session_zh: SessionFactory, table: SemanticMap, say: str, meant: set[int], to: int
) -> None:
    proposal, done = talk(session_zh, say, "对", scene=table)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == (meant, {to}), proposal.text


def test_the_english_verb_still_takes_back(session_en: SessionFactory, table: SemanticMap) -> None:
    proposal, done = talk(
        session_en, "scrap the red one, just the green scrap into the basket", "yes", scene=table
    )
    assert moves(done) == ({2}, {6}), proposal.text
