"""Kinds of heldout46 (a Northeastern speaker typing with a pinyin IME), Chinese: a camera's
gear on an English-valued table is called by its everyday Chinese name (相机带 a strap, 镜头盖
a cap, 镜头 a lens), and the Northeastern where-word 哪嘎达 asks where things are. Scene and
sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

#: A camera bag of our own: 1 a black strap, 2 a white cap, 3 a black cap, 4 a silver lens,
#: 5-6 blue cards; a green tray (7, left), an orange box (8, right).
_BAG = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="strap" color="black" shape="box" x="0.35" y="0.20" z="0.64" size="0.18"/>
  <object id="2" name="cap" color="white" shape="cylinder" x="0.35" y="0.00" z="0.63" size="0.05"/>
  <object id="3" name="cap" color="black" shape="cylinder" x="0.35" y="-0.18" z="0.63" size="0.05"/>
  <object id="4" name="lens" color="silver" shape="cylinder" x="0.55" y="0.15" z="0.67" size="0.09"/>
  <object id="5" name="card" color="blue" shape="box" x="0.55" y="-0.05" z="0.63" size="0.04"/>
  <object id="6" name="card" color="blue" shape="box" x="0.60" y="-0.20" z="0.63" size="0.04"/>
  <object id="7" name="tray" color="green" shape="box" x="0.40" y="0.46" z="0.65" size="0.28"/>
  <object id="8" name="box" color="orange" shape="box" x="0.40" y="-0.46" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip
TRAY, BOX = 7, 8


@pytest.fixture(scope="module")
def bag() -> SemanticMap:
    return parse_map(_BAG)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("黑相机带放绿托盘里", {1}, TRAY),
        ("把白镜头盖放进橙盒子", {2}, BOX),
        ("黑色的镜头盖放托盘里", {3}, TRAY),
        ("银镜头放盒子里", {4}, BOX),
    ],
)
def test_camera_gear_is_found_by_its_chinese_name(
    session_zh: SessionFactory, bag: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=bag), moved, to)


@pytest.mark.parametrize("say", ["蓝卡片都在哪嘎达", "那俩蓝卡片都搁哪旮旯呢"])
def test_northeastern_where_word_asks_where(
    session_zh: SessionFactory, bag: SemanticMap, say: str
) -> None:
    (reply,) = talk(session_zh, say, scene=bag)
    assert reply.act == "inform" and "右" in reply.text, (reply.act, reply.text)
    assert "嘎达" not in reply.text and "旮旯" not in reply.text, reply.text


#: A print shop's counter of our own, Chinese-valued: 1 a red memory card (存储卡), 2 a black
#: photo frame (相框); a white basket (3, left), a grey box (4, right).
_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="存储卡" color="红色" shape="箱形" x="0.40" y="0.10" z="0.63" size="0.04"/>
  <object id="2" name="相框" color="黑色" shape="箱形" x="0.55" y="-0.10" z="0.67" size="0.16"/>
  <object id="3" name="篮子" color="白色" shape="箱形" x="0.40" y="0.46" z="0.65" size="0.28"/>
  <object id="4" name="盒子" color="灰色" shape="箱形" x="0.40" y="-0.46" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip


@pytest.fixture(scope="module")
def counter() -> SemanticMap:
    return parse_map(_COUNTER)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("红存贮卡搁盒子里", {1}, 4),
        ("把那个黑像框放篮子里", {2}, 3),
        ("黑镜框放进灰盒子", {2}, 4),
    ],
)
def test_a_variant_spelling_of_a_name_finds_the_thing(
    session_zh: SessionFactory, counter: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=counter), moved, to)


@pytest.mark.parametrize("answer", ["整俩", "弄俩", "整仨"])
def test_a_northern_verb_and_a_bare_count_answers_how_many(
    session_zh: SessionFactory, bag: SemanticMap, answer: str
) -> None:
    """整俩 "get two": jieba keeps the verb and the count as one word, which names nothing."""
    asked, answered = talk(session_zh, "黑镜头盖", answer, scene=bag)
    assert asked.act == "ask", asked.text
    assert "还需要知道" not in answered.text and "几个" not in answered.text, answered.text
