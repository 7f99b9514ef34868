"""Spoken Mandarin kinds (issue 9 §1), on scenes and sentences of our own: a counted group
that a middle is judged within (两个红杯子里中间那个), nearness to the robot (近一点的, 离我近的),
都 after two joined objects (苹果和梨都放…), and "one more" (再来一个, 再拿两个)."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# a row of five cups, left to right: 1 red, 2 pink, 3 red, 4 white, 5 red; behind them a red
# apple (6, left), a green apple (7, middle, further back) and a yellow pear (8, right); a
# basket on the left, a box on the right
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.30" z="0.66" size="0.07"/>
  <object id="2" name="杯子" color="粉色" shape="圆柱" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="杯子" color="白色" shape="圆柱" x="0.35" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="杯子" color="红色" shape="圆柱" x="0.35" y="-0.30" z="0.66" size="0.07"/>
  <object id="6" name="苹果" color="红色" shape="球形" x="0.55" y="0.20" z="0.66" size="0.08"/>
  <object id="7" name="苹果" color="绿色" shape="球形" x="0.62" y="0.00" z="0.66" size="0.08"/>
  <object id="8" name="梨" color="黄色" shape="球形" x="0.55" y="-0.20" z="0.66" size="0.08"/>
  <object id="9" name="篮子" color="棕色" shape="箱形" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="10" name="盒子" color="白色" shape="箱形" x="0.45" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""

# two oranges side by side on the left (5 nearer the middle, so nearer the robot: 6), two
# green apples one behind the other (8 nearer), a red apple at the back, a bowl, a basket
_TEA = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.30" y="0.30" z="0.66" size="0.09"/>
  <object id="2" name="杯子" color="粉色" shape="圆柱" x="0.30" y="0.12" z="0.66" size="0.09"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.30" y="-0.06" z="0.66" size="0.09"/>
  <object id="5" name="橙子" color="橙色" shape="球形" x="0.50" y="0.28" z="0.66" size="0.08"/>
  <object id="6" name="橙子" color="橙色" shape="球形" x="0.50" y="0.12" z="0.66" size="0.08"/>
  <object id="8" name="苹果" color="绿色" shape="球形" x="0.50" y="-0.22" z="0.66" size="0.085"/>
  <object id="9" name="苹果" color="绿色" shape="球形" x="0.64" y="-0.10" z="0.66" size="0.065"/>
  <object id="10" name="苹果" color="红色" shape="球形" x="0.64" y="0.20" z="0.66" size="0.085"/>
  <object id="11" name="碗" color="橙色" shape="圆柱" x="0.34" y="0.56" z="0.65" size="0.20"/>
  <object id="12" name="篮子" color="棕色" shape="箱形" x="0.34" y="-0.56" z="0.65" size="0.28"/>
</semantic_map>
"""
BASKET, BOX = 9, 10
BOWL, TEA_BASKET = 11, 12


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


@pytest.fixture(scope="module")
def tea() -> SemanticMap:
    return parse_map(_TEA)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.intention is not None, last.text
    objects = [o for i in last.intentions for o in i.objects]
    return sorted(objects), last.intention.to


# -- the middle within a counted group --------------------------------------------------------
@pytest.mark.parametrize(
    "say",
    [
        "把三个红杯子里中间那个放到篮子里",
        "红杯子里面中间的那个放篮子吧",
        "帮我把那几个红杯子里中间的那个拿到篮子里",
    ],
)
def test_the_middle_of_an_odd_group_is_its_centre_one(
    session_zh: SessionFactory, cups: SemanticMap, say: str
) -> None:
    # the red cups are 1, 3, 5: the middle one is 3 (not the pink cup between 1 and 3)
    assert _moved(talk(session_zh, say, scene=cups, learn=False)) == ([3], BASKET)


@pytest.mark.parametrize(
    "say", ["把两个红杯子里中间那个放到篮子里", "红色杯子里中间那个给我放篮子里吧"]
)
def test_an_even_group_has_no_middle_and_the_robot_asks(
    session_zh: SessionFactory, tea: SemanticMap, say: str
) -> None:
    (r,) = talk(session_zh, say, scene=tea, learn=False)
    assert r.intention is None and r.act in ("mismatch", "ask"), r.text


# -- nearer to the robot ----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把近一点的那个橙子放到碗里", ([6], BOWL)),
        ("近的那个橙子放碗里吧", ([6], BOWL)),
        ("那个近点的红杯子给我放篮子里", ([3], TEA_BASKET)),
        ("帮我把远一点的那个绿苹果放篮子里", ([9], TEA_BASKET)),
        ("把离你近一点的那个绿苹果放到碗里", ([8], BOWL)),
        ("最近的绿苹果放碗里", ([8], BOWL)),
        ("两个橙子里近的那个放碗里", ([6], BOWL)),
    ],
)
def test_near_is_the_distance_from_the_robot_and_picks_one(
    session_zh: SessionFactory, tea: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    """近一点的 / 远的: the nearer (farther) one by distance from the arm, not "the front";
    with 那个, or as a superlative (最近的), one (the robot does not ask how many)."""
    assert _moved(talk(session_zh, say, scene=tea, learn=False)) == moved


def test_a_comparative_without_a_count_asks_how_many(
    session_zh: SessionFactory, tea: SemanticMap
) -> None:
    # 远一点的绿苹果 may be the farther ones: how many is asked, and the answer is taken
    first, second = talk(session_zh, "帮我把远一点的绿苹果放篮子里", "一个", scene=tea, learn=False)
    assert first.act == "ask" and first.intention is None, first.text
    assert _moved([second]) == ([9], TEA_BASKET)


# -- 都 after two joined objects ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把红杯子和白杯子都放到盒子里", ([1, 3, 4, 5], BOX)),
        ("帮我把苹果和红杯子都拿到篮子里吧", ([1, 3, 5, 6, 7], BASKET)),
        ("红杯子跟苹果都放盒子", ([1, 3, 5, 6, 7], BOX)),
        ("苹果和梨都放到篮子里", ([6, 7, 8], BASKET)),
    ],
)
def test_dou_after_two_objects_is_of_both(
    session_zh: SessionFactory, cups: SemanticMap, say: str, moved: tuple[list[int], int]
) -> None:
    """都 quantifies over both joined phrases: the first one is every one of its kind too
    (the robot does not ask how many red cups)."""
    replies = talk(session_zh, say, scene=cups, learn=False)
    assert replies[-1].act == "confirm", replies[-1].text
    assert _moved(replies) == moved


def test_a_count_of_its_own_stands_before_dou(
    session_zh: SessionFactory, cups: SemanticMap
) -> None:
    # 一个红杯子和苹果都…: one red cup (which one is asked), not all three
    (r,) = talk(session_zh, "把一个红杯子和苹果都放篮子里", scene=cups, learn=False)
    assert r.intention is None or len(r.intention.objects) < 3, r.text


# -- one more ---------------------------------------------------------------------------------
@pytest.mark.parametrize("more", ["再来一个", "再拿一个吧", "帮我再放一个"])
def test_one_more_is_another_of_the_same_into_the_same_container(
    session_zh: SessionFactory, tea: SemanticMap, more: str
) -> None:
    replies = talk(session_zh, "把红杯子放到篮子里", "左边那个", "是", more, scene=tea, learn=False)
    assert replies[2].act == "execute"
    assert _moved(replies) == ([3], TEA_BASKET)  # the other red cup; the first is gone


def test_one_more_of_what_is_not_there_any_more_says_so(
    session_zh: SessionFactory, tea: SemanticMap
) -> None:
    replies = talk(session_zh, "把粉杯子放到碗里", "是", "再来一个", scene=tea, learn=False)
    assert replies[-1].intention is None and replies[-1].act == "mismatch", replies[-1].text
    assert "粉杯子" in replies[-1].text


def test_one_more_with_a_count_a_colour_or_a_new_place(
    session_zh: SessionFactory, cups: SemanticMap
) -> None:
    first = ("把白杯子放到盒子里", "是")
    two = talk(session_zh, "把杯子放到盒子里", "白的那个", "是", "再来两个红的",
               scene=cups, learn=False)  # fmt: skip
    assert two[-1].intention is None or len(two[-1].intention.objects) == 2, two[-1].text
    assert two[-1].act in ("confirm", "mismatch"), two[-1].text
    red = talk(session_zh, *first, "再来一个红的放到篮子里", scene=cups, learn=False)
    assert red[-1].act in ("mismatch", "confirm") and "红杯子" in red[-1].text, red[-1].text
    if red[-1].intention is not None:
        assert red[-1].intention.to == BASKET


def test_one_more_naming_another_kind_is_a_request_of_its_own(
    session_zh: SessionFactory, tea: SemanticMap
) -> None:
    replies = talk(session_zh, "把粉杯子放到碗里", "是", "再拿一个橙子", "左边那个",
                   scene=tea, learn=False)  # fmt: skip
    # not "no pink cup": an orange (the destination is asked or taken anew)
    assert "粉杯子" not in replies[2].text, replies[2].text


def test_one_more_with_nothing_done_is_not_understood_as_a_move(
    session_zh: SessionFactory, tea: SemanticMap
) -> None:
    (r,) = talk(session_zh, "再来一个", scene=tea, learn=False)
    assert r.intention is None and r.act == "ask", r.text
