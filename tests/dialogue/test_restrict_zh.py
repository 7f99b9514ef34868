"""A contrast that narrows (樱桃，不过只要红的), verbs of putting away (收拾一下, 整理一下), a
free choice of one after an echo (没有西瓜？那就樱桃吧，哪个都行), 几个 in a bid (那就几个红的吧),
and 都在 as where things are (梨都在前排，那就最右边的), in spoken Mandarin (issue 9 §1).
Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# cherries 5 (red), 6 (yellow), 7 (red); blocks 8 (blue), 9 (red); balls 10 (green), 11
# (red); a front row of three pears (13 left, 17, 18 right) and a back row of two peaches
# (19 left, 20 right); a green basket left, a white box right, a blue tray at the back
_TABLE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="13" name="梨" color="黄色" shape="球形" x="0.30" y="0.20" z="0.66" size="0.08"/>
  <object id="17" name="梨" color="黄色" shape="球形" x="0.30" y="0.05" z="0.66" size="0.08"/>
  <object id="18" name="梨" color="黄色" shape="球形" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="5" name="樱桃" color="红色" shape="球形" x="0.45" y="0.25" z="0.66" size="0.03"/>
  <object id="6" name="樱桃" color="黄色" shape="球形" x="0.45" y="0.12" z="0.66" size="0.03"/>
  <object id="7" name="樱桃" color="红色" shape="球形" x="0.45" y="0.00" z="0.66" size="0.03"/>
  <object id="8" name="积木" color="蓝色" shape="箱形" x="0.45" y="-0.15" z="0.66" size="0.05"/>
  <object id="9" name="积木" color="红色" shape="箱形" x="0.45" y="-0.30" z="0.66" size="0.05"/>
  <object id="10" name="球" color="绿色" shape="球形" x="0.60" y="0.20" z="0.66" size="0.07"/>
  <object id="11" name="球" color="红色" shape="球形" x="0.60" y="0.05" z="0.66" size="0.07"/>
  <object id="19" name="桃子" color="粉色" shape="球形" x="0.66" y="-0.12" z="0.66" size="0.08"/>
  <object id="20" name="桃子" color="粉色" shape="球形" x="0.66" y="-0.30" z="0.66" size="0.08"/>
  <object id="14" name="篮子" color="绿色" shape="箱形" x="0.35" y="0.56" z="0.65" size="0.28"/>
  <object id="15" name="盒子" color="白色" shape="箱形" x="0.35" y="-0.56" z="0.65" size="0.28"/>
  <object id="16" name="托盘" color="蓝色" shape="箱形" x="0.80" y="0.10" z="0.65" size="0.30"/>
</semantic_map>
"""
BASKET, BOX, TRAY = 14, 15, 16


@pytest.fixture(scope="module")
def table() -> SemanticMap:
    return parse_map(_TABLE)


def _moved(replies: list[Reply]) -> tuple[list[int], int | None]:
    last = replies[-1]
    assert last.act == "confirm", last.text
    assert last.intention is not None, last.text
    return sorted(o for i in last.intentions for o in i.objects), last.intention.to


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把樱桃放到篮子里，不过只要红的",), ([5, 7], BASKET)),
        (("樱桃，不过只要红的", "放盒子里"), ([5, 7], BOX)),
        (("帮我拿樱桃吧，但是只要红色的", "篮子"), ([5, 7], BASKET)),
        (("樱桃都放篮子里，但只拿红的",), ([5, 7], BASKET)),
        (("把积木放到盒子里，不过只拿蓝的",), ([8], BOX)),
    ],
)
def test_a_narrowing_contrast_is_every_one_of_those(
    session_zh: SessionFactory, table: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    """不过只要红的: the cherries, only the red ones (not two commands, not "how many?")."""
    assert _moved(talk(session_zh, *lines, scene=table, learn=False)) == moved


def test_only_with_that_one_is_one(session_zh: SessionFactory, table: SemanticMap) -> None:
    (r,) = talk(session_zh, "只要红的那个樱桃放盒子里", scene=table, learn=False)
    assert r.intention is None and r.act == "mismatch", r.text  # two red ones: which?


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("收拾一下桌上的樱桃", "放篮子里"), ([5, 6, 7], BASKET)),
        (("帮我把积木整理一下，放到盒子里",), ([8, 9], BOX)),
        (("把球收拾一下", "托盘"), ([10, 11], TRAY)),
        (("把那个红球收拾一下，放盒子里",), ([11], BOX)),
    ],
)
def test_putting_away_is_every_one_named(
    session_zh: SessionFactory, table: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    assert _moved(talk(session_zh, *lines, scene=table, learn=False)) == moved


@pytest.mark.parametrize("answer", ["没有西瓜啊，那就樱桃吧，哪个都行", "那就樱桃吧，随便哪个"])
def test_a_substitute_with_any_one_is_one(
    session_zh: SessionFactory, table: SemanticMap, answer: str
) -> None:
    replies = talk(session_zh, "把西瓜放到篮子里", answer, scene=table, learn=False)
    objects, to = _moved(replies)
    assert len(objects) == 1 and objects[0] in (5, 6, 7) and to == BASKET


def test_any_one_alone_answers_which_not_how_many(
    session_zh: SessionFactory, table: SemanticMap
) -> None:
    replies = talk(session_zh, "我想要樱桃", "拿俩就行", "随便哪个", "篮子里", scene=table,
                   learn=False)  # fmt: skip
    assert len(_moved(replies)[0]) == 2


def test_a_few_in_a_bid_is_no_question(session_zh: SessionFactory, table: SemanticMap) -> None:
    replies = talk(session_zh, "把紫色的樱桃放盒子里", "那就几个红的吧", scene=table, learn=False)
    assert replies[-1].act == "ask" and replies[-1].slots == ("Obj_qty",), replies[-1].text


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把后排那个梨放到盒子里", "梨都在前排啊，那就最右边的吧"), ([18], BOX)),
        (("把前排的桃子放到盒子里", "桃子都在后面那排，那就左边那个"), ([19], BOX)),
        (("把前排的桃子放到篮子里", "都在后排，那就最右边那个"), ([20], BASKET)),
    ],
)
def test_dou_zai_says_where_they_are(
    session_zh: SessionFactory, table: SemanticMap, lines: tuple[str, ...], moved: object
) -> None:
    """梨都在前排: where the pears all are, not "all the pears"; the one picked stays one."""
    assert _moved(talk(session_zh, *lines, scene=table, learn=False)) == moved
