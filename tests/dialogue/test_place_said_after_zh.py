"""A place said of the object after it, before the verb (issue 9; heldout35's north-western
register): 红的那个，前头的，放右手边灰的里 is the red one at the front, into the grey one on the
right. The place said apart belongs to the object described before it, as it does in an
answer (红色的，靠左边那个); it is no second destination whose place replaces the one said for
the container.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: an office desk (English-valued): a red pin at the front (1) and one at the back (2), a blue
#: pin at the front (3); two grey trays side by side at the front, left (4) and right (5).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pin" color="red" shape="cylinder" x="0.30" y="0.05" z="0.64" size="0.03"/>
  <object id="2" name="pin" color="red" shape="cylinder" x="0.58" y="0.02" z="0.64" size="0.03"/>
  <object id="3" name="pin" color="blue" shape="cylinder" x="0.30" y="-0.12" z="0.64" size="0.03"/>
  <object id="4" name="tray" color="grey" shape="box" x="0.36" y="0.48" z="0.65" size="0.24"/>
  <object id="5" name="tray" color="grey" shape="box" x="0.36" y="-0.48" z="0.65" size="0.24"/>
</semantic_map>
"""
LEFT, RIGHT = 4, 5


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize(
    ("say", "chosen", "to"),
    [
        ("红的那个，前头的，放右手边灰的里", 1, RIGHT),
        ("红的那个，后头的，放左边灰的里", 2, LEFT),
        ("红的，后面那个，搁右边那个灰的里头", 2, RIGHT),
    ],
)
def test_the_place_said_after_is_the_objects(
    session_zh: SessionFactory, desk: SemanticMap, say: str, chosen: int, to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=desk)
    assert moves(reply) == ({chosen}, {to}), reply.text


def test_a_place_after_the_verb_is_still_the_destinations(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "蓝的那个，放灰的里，右边的", scene=desk)
    assert moves(reply) == ({3}, {RIGHT}), reply.text
