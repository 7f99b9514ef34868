"""A demonstrative with a measure word of one unit is one object (issue 9 §1): 那串, 这袋, 那份
name a bunch, a bag, a portion - one object of the map, as 那颗 or 那个 do - so the robot does
not ask how many; 那种, 那堆, 那排 stay a kind or a group."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_STALL = """<semantic_map frame="robot">
  <object id="1" name="樱桃" color="红色" shape="球形" x="0.35" y="0.10" z="0.66" size="0.06"/>
  <object id="2" name="樱桃" color="红色" shape="球形" x="0.60" y="0.12" z="0.66" size="0.06"/>
  <object id="3" name="葡萄" color="紫色" shape="球形" x="0.45" y="-0.15" z="0.66" size="0.09"/>
  <object id="4" name="葡萄" color="绿色" shape="球形" x="0.60" y="-0.20" z="0.66" size="0.09"/>
  <object id="5" name="篮子" color="白色" shape="箱形" x="0.30" y="0.55" z="0.65" size="0.26"/>
</semantic_map>"""


@pytest.fixture(scope="module")
def stall() -> SemanticMap:
    return parse_map(_STALL)


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把后面那串樱桃放篮子里", [2]),
        ("前面那串樱桃放到篮子里", [1]),
        ("那串靠后的樱桃搁篮子里吧", [2]),
    ],
)
def test_that_bunch_is_one(
    session_zh: SessionFactory, stall: SemanticMap, say: str, moved: list[int]
) -> None:
    (r,) = talk(session_zh, say, scene=stall)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved


def test_that_kind_is_not_one(session_zh: SessionFactory, stall: SemanticMap) -> None:
    (r,) = talk(session_zh, "那种葡萄放篮子里", scene=stall)
    assert not (r.act == "confirm" and r.intention is not None and len(r.intention.objects) == 1)
