"""Learner English (issue 9): in a where-question the copula says the number where the phrase
does not ("where is the small?": one, so the robot asks which) and "are" says several where a
learner's noun says one ("where are the glove?": both gloves are told)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

#: A garden bench of our own: 1 a green and 2 a brown glove, 3 a small red and 4 a small
#: blue pot, 5 a big red pot; a basket (6).
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="glove" color="green" shape="box" x="0.35" y="0.20" z="0.64" size="0.15"/>
  <object id="2" name="glove" color="brown" shape="box" x="0.35" y="-0.20" z="0.64" size="0.15"/>
  <object id="3" name="pot" color="red" shape="cylinder" x="0.55" y="0.20" z="0.67" size="0.08"/>
  <object id="4" name="pot" color="blue" shape="cylinder" x="0.55" y="0.00" z="0.67" size="0.08"/>
  <object id="5" name="pot" color="red" shape="cylinder" x="0.55" y="-0.20" z="0.70" size="0.20"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.45" y="0.45" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize("say", ["where are the glove?", "Where are glove?"])
def test_are_tells_every_one(session_en: SessionFactory, bench: SemanticMap, say: str) -> None:
    (r,) = talk(session_en, say, scene=bench)
    assert r.act == "inform" and r.answer is not None, r.text
    assert sorted(r.answer["objects"]) == [1, 2], r.text


def test_is_asks_which_one(session_en: SessionFactory, bench: SemanticMap) -> None:
    replies = talk(session_en, "where is the small?", "the blue one", scene=bench)
    assert replies[0].act != "inform", replies[0].text
    assert replies[1].act == "inform" and replies[1].answer == {"objects": [4]}, replies[1].text
