"""A thing wished to stay (heldout31 h31-en-1-017, spoken without pauses): "put all the
geraniums except the big one in the brown box i want the big one to stay". The wish is the
speaker's ("I want", "I'd like"), the thing is what follows it, and it opens a sentence of
its own even where no pause says so. Before, the run-on was said back ("I cannot act on
'stay'"), and after a pause "I want the big one to stay" moved the big one as well."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: geraniums big 1, small 2, small 3; a brown box 4
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="geranium" color="red" shape="sphere" x="0.35" y="0.20" z="0.68" size="0.12"/>
  <object id="2" name="geranium" color="red" shape="sphere" x="0.35" y="0.00" z="0.66" size="0.08"/>
  <object id="3" name="geranium" color="red" shape="sphere" x="0.35" y="-0.20" z="0.66" size="0.08"/>
  <object id="4" name="box" color="brown" shape="box" x="0.70" y="-0.40" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def bench() -> SemanticMap:
    return parse_map(_BENCH)


@pytest.mark.parametrize(
    "say",
    [
        "put all the geraniums except the big one in the brown box i want the big one to stay",
        "put all the geraniums in the brown box i want the big one to stay",
        "put all the geraniums in the brown box. I want the big one to stay.",
        "Put all the geraniums in the box, I'd like the big one to stay where it is.",
    ],
)
def test_a_thing_wished_to_stay_is_left_out(
    session_en: SessionFactory, bench: SemanticMap, say: str
) -> None:
    proposal, done = talk(session_en, say, "yes", scene=bench)
    assert proposal.act == "confirm", proposal.text
    assert moves(done) == ({2, 3}, {4}), proposal.text


def test_a_wish_that_moves_a_thing_is_still_a_request(
    session_en: SessionFactory, bench: SemanticMap
) -> None:
    proposal, done = talk(session_en, "I want the big geranium in the box", "yes", scene=bench)
    assert moves(done) == ({1}, {4}), proposal.text
