"""What a speaker says about themselves beside the request (issue 9 §1; heldout17's older users:
我眼睛不太好, 我怎么找不到, 我想想喔……) is an aside: the request around it is understood, and
the aside is never said back as a missing thing. A clause of the speaker's that sorts, answers,
corrects or names something is no aside. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A sewing table, Chinese-valued: three spools (线轴: red 1, red 2, blue 3), a thimble (顶针,
# 4); a basket (篮子, 5) on the left, a box (盒子, 6) on the right.
_SEWING = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="线轴" color="红色" shape="圆柱" x="0.30" y="0.20" z="0.62" size="0.05"/>
  <object id="2" name="线轴" color="红色" shape="圆柱" x="0.30" y="0.05" z="0.62" size="0.05"/>
  <object id="3" name="线轴" color="蓝色" shape="圆柱" x="0.45" y="-0.10" z="0.62" size="0.05"/>
  <object id="4" name="顶针" color="银色" shape="圆柱" x="0.50" y="0.10" z="0.61" size="0.03"/>
  <object id="5" name="篮子" color="棕色" shape="箱形" x="0.40" y="0.50" z="0.65" size="0.28"/>
  <object id="6" name="盒子" color="白色" shape="箱形" x="0.40" y="-0.50" z="0.66" size="0.26"/>
</semantic_map>
"""
BASKET, BOX = 5, 6


@pytest.fixture(scope="module")
def sewing() -> SemanticMap:
    return parse_map(_SEWING)


@pytest.mark.parametrize(
    "say",
    [
        "我手有点抖，你帮我把顶针放到盒子里",
        "把顶针放到盒子里吧，我老了，看不清楚",
        "我琢磨琢磨……顶针放盒子里",
    ],
)
def test_an_aside_beside_a_request(
    session_zh: SessionFactory, sewing: SemanticMap, say: str
) -> None:
    replies = talk(session_zh, say, scene=sewing)
    confirmed(replies, {4}, BOX)


@pytest.mark.parametrize(
    "say",
    [
        # a parent to a child (heldout19): the robot, the child or the listener as subject
        "把顶针放到盒子里，乖，机器人会帮你的",
        "宝宝别急，顶针放盒子里",
        "顶针放到盒子里，你看好哦",
    ],
)
def test_an_aside_to_someone_else(
    session_zh: SessionFactory, sewing: SemanticMap, say: str
) -> None:
    confirmed(talk(session_zh, say, scene=sewing), {4}, BOX)


def test_an_aside_after_a_question(session_zh: SessionFactory, sewing: SemanticMap) -> None:
    (reply,) = talk(session_zh, "红色的线轴有几个？我记性不好。", scene=sewing)
    assert reply.act == "inform" and "两" in reply.text, reply.text
    assert "记性" not in reply.text, reply.text


def test_the_speakers_own_request_is_no_aside(
    session_zh: SessionFactory, sewing: SemanticMap
) -> None:
    # 我要 sorts, 我的意思是 corrects: both stay part of what is asked
    confirmed(talk(session_zh, "我眼神不好，我要蓝色的线轴，放篮子里", scene=sewing), {3}, BASKET)
    (reply,) = talk(session_zh, "我想要剪刀，我手边没有", scene=sewing)
    assert reply.act == "mismatch" and "剪刀" in reply.text, reply.text
