"""English dialogue kinds heldout30 showed (issue 9), on a campsite of our own.

- A sheet spread under the things is the platform ("the peg on the tarp", "on the
  groundsheet"), as a tablecloth or a blanket is: the one on it is not the one in a container,
  and the sheet is never reported as a missing container.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a green peg (1) and a red stove (2) on the ground sheet, a crate at the back (3) holding a
#: second green peg (4), a yellow bin on the right (5).
_CAMP = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="peg" color="green" shape="cylinder" x="0.35" y="0.15" z="0.70" size="0.14"/>
  <object id="2" name="stove" color="red" shape="box" x="0.40" y="-0.10" z="0.70" size="0.14"/>
  <object id="3" name="crate" color="grey" shape="box" x="0.75" y="0.20" z="0.65" size="0.24"/>
  <object id="4" name="peg" color="green" shape="cylinder" x="0.76" y="0.21" z="0.70" size="0.14"/>
  <object id="5" name="bin" color="yellow" shape="box" x="0.45" y="-0.45" z="0.65" size="0.24"/>
</semantic_map>
"""
CRATE, BIN = 3, 5


@pytest.fixture(scope="module")
def camp() -> SemanticMap:
    return parse_map(_CAMP)


@pytest.mark.parametrize(
    "say",
    [
        "green peg, the one on the tarp, into the bin",
        "put the peg on the groundsheet in the bin",
        "the green peg on the tarpaulin goes in the bin",
    ],
)
def test_the_thing_on_a_ground_sheet_is_on_the_platform(
    session_en: SessionFactory, camp: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_en, say, scene=camp)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({1}, {BIN}), reply.text
