"""Names neither the lexicon nor Cilin ties across the languages (issue 9, "generalise, don't
tune"), through CC-CEDICT: a Chinese user on a table whose names are English words that
``concepts.json`` lacks (envelope, lantern, acorn, mirror, stamp), an English user on the same
table named in Chinese, and the robot's replies naming the things in the user's language."""

from __future__ import annotations

import pytest

from sortbot.language.lexicon import Lexicon
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_NAMES = ("envelope", "lantern", "acorn", "mirror", "stamp")
#: A craft table: 1 white envelope, 2 red lantern, 3 yellow lantern, 4 and 5 brown acorns,
#: 6 silver mirror, 7 blue stamp; a grey box (8, left) and a white tray (9, right).
_CRAFT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="{envelope}" color="white" shape="box" x="0.30" y="0.25" z="0.64" size="0.16"/>
  <object id="2" name="{lantern}" color="red" shape="cylinder" x="0.30" y="0.05" z="0.68" size="0.12"/>
  <object id="3" name="{lantern}" color="yellow" shape="cylinder" x="0.30" y="-0.15" z="0.68" size="0.12"/>
  <object id="4" name="{acorn}" color="brown" shape="sphere" x="0.50" y="0.20" z="0.64" size="0.03"/>
  <object id="5" name="{acorn}" color="brown" shape="sphere" x="0.50" y="0.10" z="0.64" size="0.03"/>
  <object id="6" name="{mirror}" color="silver" shape="box" x="0.50" y="-0.10" z="0.64" size="0.12"/>
  <object id="7" name="{stamp}" color="blue" shape="box" x="0.65" y="0.00" z="0.63" size="0.03"/>
  <object id="8" name="{box}" color="grey" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
  <object id="9" name="{tray}" color="white" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
</semantic_map>
"""
BOX, TRAY = 8, 9
_ENGLISH = {n: n for n in (*_NAMES, "box", "tray")}
_CHINESE = {
    "envelope": "信封", "lantern": "灯笼", "acorn": "橡子", "mirror": "镜子", "stamp": "邮票",
    "box": "盒子", "tray": "托盘",
}  # fmt: skip


@pytest.fixture(scope="module")
def english_table() -> SemanticMap:
    return parse_map(_CRAFT.format(**_ENGLISH))


@pytest.fixture(scope="module")
def chinese_table() -> SemanticMap:
    return parse_map(_CRAFT.format(**_CHINESE))


def test_the_names_are_not_in_the_lexicon() -> None:
    lexicon = Lexicon.load()
    for name in _NAMES:
        assert lexicon.concept("names", name) is None, name
        assert not lexicon.lookup(_CHINESE[name], "zh"), name


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把信封放到盒子里", {1}, BOX),
        ("请把那面镜子放进托盘", {6}, TRAY),
        ("把两个橡子都放到右边的托盘里", {4, 5}, TRAY),
        ("把红灯笼放进盒子", {2}, BOX),  # the colour said inside the word is kept
        ("邮票放托盘上", {7}, TRAY),
    ],
)
def test_chinese_words_for_english_names(
    session_zh: SessionFactory, english_table: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    reply = confirmed(talk(session_zh, say, scene=english_table), moved, to)
    assert not any(n in reply.text for n in _NAMES), reply.text


def test_chinese_replies_name_english_valued_things_in_chinese(
    session_zh: SessionFactory, english_table: SemanticMap
) -> None:
    (missing,) = talk(session_zh, "把蓝色的灯笼放进盒子", scene=english_table)
    assert missing.act == "mismatch", missing.text
    assert "灯笼" in missing.text and "lantern" not in missing.text, missing.text
    (listing,) = talk(session_zh, "桌子上有什么？", scene=english_table)
    for name in _NAMES:
        assert name not in listing.text and _CHINESE[name] in listing.text, listing.text


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("put the envelope in the box", {1}, BOX),
        ("put both acorns on the tray", {4, 5}, TRAY),
        ("the red lantern goes into the box", {2}, BOX),
        ("move the mirror to the tray", {6}, TRAY),
    ],
)
def test_english_words_for_chinese_names(
    session_en: SessionFactory, chinese_table: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    reply = confirmed(talk(session_en, say, scene=chinese_table), moved, to)
    assert not any(z in reply.text for z in ("信封", "橡子", "灯笼", "镜子")), reply.text


def test_a_word_whose_gloss_has_another_head_is_not_taken(
    session_zh: SessionFactory,
) -> None:
    """红薯 is a sweet potato, and WordNet keeps it apart from the potato: on a table with
    potatoes only it is reported missing, not taken for a potato."""
    table = parse_map(
        _CRAFT.format(**{**_ENGLISH, "acorn": "spool"}).replace('name="envelope"', 'name="potato"')
    )
    (reply,) = talk(session_zh, "把线轴放进盒子", scene=table)
    assert reply.act in ("confirm", "ask"), reply.text  # 线轴 "thread spool" is a spool
    (reply,) = talk(session_zh, "把红薯放进盒子", scene=table)
    assert reply.act == "mismatch", reply.text


#: A fruit bowl: 1 and 2 yellow bananas, 3 red apple, 4 blue pencil; a white bowl (5).
_BOWL = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="banana" color="yellow" shape="box" x="0.30" y="0.20" z="0.66" size="0.18"/>
  <object id="2" name="banana" color="yellow" shape="box" x="0.30" y="-0.05" z="0.66" size="0.18"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.50" y="0.10" z="0.66" size="0.08"/>
  <object id="4" name="pencil" color="blue" shape="box" x="0.50" y="-0.15" z="0.64" size="0.15"/>
  <object id="5" name="bowl" color="white" shape="cylinder" x="0.40" y="0.55" z="0.65" size="0.24"/>
</semantic_map>
"""


def test_replies_count_with_the_noun_s_measure_word(session_zh: SessionFactory) -> None:
    bowl = parse_map(_BOWL)
    (qty,) = talk(session_zh, "香蕉放到碗里", scene=bowl)
    assert qty.act == "ask" and "几根香蕉" in qty.text, qty.text
    (which,) = talk(session_zh, "把香蕉放到碗里", scene=bowl)  # which one, or both?
    assert which.act == "ask" and "两根都要" in which.text, which.text
    (listing,) = talk(session_zh, "桌子上有什么？", scene=bowl)
    for said in ("两根黄香蕉", "一个红苹果", "一支蓝铅笔"):
        assert said in listing.text, listing.text
    confirm = talk(session_zh, "把两根香蕉放到碗里", scene=bowl)[-1]
    assert confirm.act == "confirm" and "两根" in confirm.text, confirm.text
    (where,) = talk(session_zh, "香蕉在哪里？", scene=bowl)
    assert "两根" in where.text and "两个" not in where.text, where.text


#: An electronics bench: 1 green chip, 2 blue resistor, 3 brown capacitor; a grey box (4).
_BENCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="chip" color="green" shape="box" x="0.30" y="0.20" z="0.63" size="0.03"/>
  <object id="2" name="resistor" color="blue" shape="cylinder" x="0.30" y="-0.05" z="0.63" size="0.02"/>
  <object id="3" name="capacitor" color="brown" shape="cylinder" x="0.50" y="0.10" z="0.63" size="0.03"/>
  <object id="4" name="box" color="grey" shape="box" x="0.40" y="0.55" z="0.65" size="0.26"/>
</semantic_map>
"""


def test_replies_word_a_name_in_the_scene_s_sense(session_zh: SessionFactory) -> None:
    # a chip among resistors and capacitors is the microchip (芯片), not a chip of wood (碎片)
    bench = parse_map(_BENCH)
    (listing,) = talk(session_zh, "桌子上有什么？", scene=bench)
    assert "芯片" in listing.text and "碎片" not in listing.text, listing.text
    (missing,) = talk(session_zh, "把红色的芯片放进盒子", scene=bench)
    assert missing.act == "mismatch" and "芯片" in missing.text, missing.text
