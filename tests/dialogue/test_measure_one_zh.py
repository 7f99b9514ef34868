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


_VEG = """<semantic_map frame="robot">
  <object id="1" name="茄子" color="紫色" shape="椭球" x="0.30" y="0.22" z="0.72" size="0.20"/>
  <object id="2" name="茄子" color="紫色" shape="椭球" x="0.30" y="0.02" z="0.69" size="0.14"/>
  <object id="3" name="茄子" color="紫色" shape="椭球" x="0.30" y="-0.18" z="0.69" size="0.14"/>
  <object id="4" name="盒子" color="白色" shape="箱形" x="0.46" y="-0.58" z="0.65" size="0.28"/>
  <object id="5" name="篮子" color="白色" shape="箱形" x="0.46" y="0.58" z="0.65" size="0.28"/>
</semantic_map>"""


@pytest.mark.parametrize(("say", "moved"), [("小茄子，左边那个", [2]), ("小茄子，右边那个", [3])])
def test_a_named_thing_then_that_one_at_a_place_is_one(
    session_zh: SessionFactory, say: str, moved: list[int]
) -> None:
    r = talk(session_zh, say, "盒子", scene=parse_map(_VEG))[-1]
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == 4


def test_a_place_after_a_verb_is_still_the_destination(session_zh: SessionFactory) -> None:
    (r,) = talk(session_zh, "把大茄子放到左边那个", scene=parse_map(_VEG))
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [1] and r.intention.to == 5


@pytest.mark.parametrize("say", ["要樱桃，不过只要前面那串", "要樱桃，前面那串"])
def test_a_taking_verb_then_that_one_at_a_place_is_one(
    session_zh: SessionFactory, stall: SemanticMap, say: str
) -> None:
    r = talk(session_zh, say, "篮子", scene=stall)[-1]
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [1]


def test_on_the_table_before_a_count_is_where_they_are(session_zh: SessionFactory) -> None:
    """桌上就两个？那就这两个 after 'not enough': the table is where the two are, not a new
    object or destination."""
    r = talk(session_zh, "拿三个小茄子放盒子里", "桌上就两个？那就这两个", scene=parse_map(_VEG))[
        -1
    ]
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [2, 3]
    assert r.intention.to == 4
