"""A rejected phrase said with the container it is in ("the red cup, not the one sitting in
the bowl, goes in the basket") leaves out what is in that container, not every cup: the
container is where the rejected one is, never where the wanted one is taken from (issue 9
§2; heldout34 h34-en-1-011 said there was no such bracket)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.40" y="0.20" z="0.62" size="0.06"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.45" y="-0.05" z="0.62" size="0.06"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
  <object id="12" name="bowl" color="white" shape="cylinder" x="0.70" y="-0.30" z="0.65" size="0.20"/>
  <object id="13" name="cup" color="red" shape="cylinder" x="0.70" y="-0.30" z="0.66" size="0.06"/>
</semantic_map>
"""


@pytest.fixture
def kitchen() -> SemanticMap:
    return parse_map(KITCHEN)


@pytest.mark.parametrize(
    "line",
    [
        "The red cup, not the one sitting in the bowl, goes in the basket.",
        "the red cup on the table, not the one in the bowl, into the basket please",
    ],
)
def test_the_rejected_one_is_the_one_in_the_container(
    session_en: SessionFactory, kitchen: SemanticMap, line: str
) -> None:
    (reply,) = talk(session_en, line, scene=kitchen)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {10}), reply.text
    assert "bowl" in reply.text, reply.text  # what is left out is said back
