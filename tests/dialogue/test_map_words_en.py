"""English names WordNet must not stretch (issue 9, heldout28/31: confident wrong counts).

- "how many muffins are on the counter" on a table of buns: the lexicon files the map's "bun"
  as bread, and a muffin is a kind of bread, so the buns were counted as muffins ("There are
  four breads"). WordNet is asked about the map's own word: a muffin is no bun.
- "How many tins are there?" on a table of canisters: WordNet's tea canister is also called a
  tin, but the lexicon files "tin" as a can; the lexicon's sense is the word's ("There are
  three canisters" before).
"""

from __future__ import annotations

import re

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: four buns and two canisters on the table, a basket
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="bun" color="white" shape="sphere" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="2" name="bun" color="brown" shape="sphere" x="0.30" y="0.07" z="0.66" size="0.08"/>
  <object id="3" name="bun" color="white" shape="sphere" x="0.30" y="-0.07" z="0.66" size="0.08"/>
  <object id="4" name="bun" color="white" shape="sphere" x="0.30" y="-0.20" z="0.66" size="0.08"/>
  <object id="5" name="canister" color="white" shape="cylinder" x="0.45" y="0.10" z="0.67" size="0.09"/>
  <object id="6" name="canister" color="green" shape="cylinder" x="0.45" y="-0.10" z="0.67" size="0.09"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.70" y="0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "count"),
    [
        ("um how many muffins are on the counter", 0),
        ("How many tins are there on the table? I thought I had a few.", 0),
        # the lexicon's words and WordNet's own for the map's words still count them
        ("how many rolls are there", 4),
        ("how many buns are on the table", 4),
        ("how many bread rolls are there", 4),
        ("how many canisters are there", 2),
    ],
)
def test_a_word_counts_only_what_the_map_calls_it(
    session_en: SessionFactory, counter: SemanticMap, say: str, count: int
) -> None:
    reply = talk(session_en, say, scene=counter)[-1]
    assert reply.act == "inform", reply.text
    assert reply.answer == {"count": count}, reply.text


#: two geraniums and a basil (plants), a pruner and a cane (tools), a bucket
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="geranium" color="red" shape="cylinder" x="0.30" y="0.20" z="0.70" size="0.12"/>
  <object id="2" name="geranium" color="pink" shape="cylinder" x="0.30" y="0.00" z="0.70" size="0.12"/>
  <object id="3" name="basil" color="green" shape="cylinder" x="0.55" y="0.10" z="0.70" size="0.12"/>
  <object id="4" name="pruner" color="red" shape="box" x="0.45" y="-0.15" z="0.66" size="0.10"/>
  <object id="5" name="cane" color="green" shape="cylinder" x="0.55" y="-0.15" z="0.66" size="0.20"/>
  <object id="6" name="bucket" color="grey" shape="cylinder" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


def test_a_wide_word_is_a_category_over_the_names_filed_under_it(
    session_en: SessionFactory,
) -> None:
    """ "the plants": WordNet files "plant" (flora) with its widest nouns (noun.Tops), which
    were never read as things; it covers the geraniums and the basil, not the tools."""
    bench = parse_map(_BENCH)
    reply = talk(session_en, "how many plants are there?", scene=bench)[-1]
    assert reply.answer == {"count": 3}, reply.text
    reply = talk(session_en, "put the plant in the back row in the bucket", scene=bench)[-1]
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({3}, {6}), reply.text


def test_a_category_said_in_the_plural_is_worded_once_plural(session_en: SessionFactory) -> None:
    """The reply names the things by the user's word, made plural once ("six plantses" before)."""
    bench = parse_map(_BENCH)
    reply = talk(session_en, "how many plants are there?", scene=bench)[-1]
    assert re.search(r"\bthree plants\b", reply.text), reply.text
