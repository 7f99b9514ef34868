"""A homophone a pinyin input method slipped in is read as the word meant (issue 9 §1: typos a
keyboard user makes; heldout16 showed 灌 for 罐, 做 for 左, 摇 for 遥). Scene, words and
sentences of our own; the pure rules on made-up sounds, the whole loop on CC-CEDICT's."""

from __future__ import annotations

import pytest

from sortbot.language.zh.homophones import Words, repair
from sortbot.language.zh.pinyin import load_pinyin, toneless
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

_CURATED = {"橡子"}  # an acorn: a word of its own, though 箱子 sounds the same
_SOUNDS = {
    "橡": "箱象",
    "快": "筷块",
    "拖": "托脱",
    "和": "盒河",
    "李": "梨理",
    "做": "左作",
    "色": "塞",
}


def _fixed(text: str, words: set[str], freq: dict[str, int] | None = None) -> str:
    counts = freq or {}
    sounds = Words(
        words.__contains__,
        lambda w: counts.get(w, 0),
        lambda ch: frozenset(_SOUNDS.get(ch, "")),
        lambda w: w in _CURATED,
    )
    return repair(text, sounds)[0]


def test_a_slip_is_read_as_the_one_word_it_sounds_like() -> None:
    assert _fixed("把快子放拖盘上", {"筷子", "托盘"}) == "把筷子放托盘上"


def test_known_words_stay_as_typed() -> None:
    # 李子 and 梨子 sound alike and are both ours: each means itself
    assert _fixed("拿李子和梨子", {"李子", "梨子", "和"}) == "拿李子和梨子"


def test_a_character_that_is_our_word_by_itself_stays() -> None:
    # 和子 is no word, but 和 is one of ours ("and"): 盒子 is not read into it
    assert _fixed("苹果和子", {"盒子", "和", "苹果"}) == "苹果和子"


def test_a_word_of_ours_before_a_nominal_suffix_may_be_a_slip() -> None:
    # 色 is ours (a colour) but 色子 is no noun of a colour: the stopper 塞子 was meant
    sounds = Words(
        {"塞子", "色"}.__contains__,
        lambda w: 0,
        lambda ch: frozenset(_SOUNDS.get(ch, "")),
        suffix=lambda ch: ch in "子儿",
    )
    assert repair("拿色子", sounds)[0] == "拿塞子"
    assert _fixed("拿色子", {"塞子", "色"}) == "拿色子"  # without the suffix rule it stays


def test_a_run_across_a_word_is_not_read_again() -> None:
    # 色子 would be 塞子 (a stopper), but 色 ends 蓝色 here
    assert _fixed("蓝色子", {"塞子", "蓝色"}) == "蓝色子"


def test_a_run_whose_end_a_word_glued_to_a_postposition_is_read_again() -> None:
    # 子头 is a dictionary word here, but it is 子 and the 头 ("in") said after 盒子
    counts = {"子头": 5}
    sounds = Words(
        {"盒子"}.__contains__,
        lambda w: counts.get(w, 0),
        lambda ch: frozenset(_SOUNDS.get(ch, "")),
        tail=lambda w: w in ("头", "里"),
    )
    assert repair("放和子头", sounds)[0] == "放盒子头"
    no_tail = Words(sounds.known, sounds.freq, sounds.homophones)
    assert repair("放和子头", no_tail)[0] == "放和子头"


def test_a_word_of_the_dictionary_is_no_slip() -> None:
    assert _fixed("两个橡子", {"箱子", "两个"}, {"橡子": 25, "箱子": 721}) == "两个橡子"


def test_two_words_it_could_be_leave_it_as_typed() -> None:
    assert _fixed("做边", {"左边", "作边"}) == "做边"


def test_a_rare_dictionary_word_gives_way_to_a_far_commoner_homophone() -> None:
    words = {"托盘"}
    assert _fixed("拖盘", words, {"拖盘": 3, "托盘": 300}) == "托盘"
    assert _fixed("拖盘", words, {"拖盘": 100, "托盘": 300}) == "拖盘"


def test_readings_come_without_tones() -> None:
    assert toneless("zuo3") == toneless("zuo4") == "zuo"
    pinyin = load_pinyin()
    assert "左" in pinyin.homophones("做") and "罐" in pinyin.homophones("灌")
    assert "做" not in pinyin.homophones("做")


# A lunch table, Chinese-valued: red chopsticks (1) and blue ones (2), a box (箱子, 3)
# on the left, a tray (托盘, 4) on the right; English-valued: chopsticks (1) and a tray (2).
_LUNCH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="筷子" color="红色" shape="圆柱" x="0.35" y="0.05" z="0.61" size="0.22"/>
  <object id="2" name="筷子" color="蓝色" shape="圆柱" x="0.45" y="-0.10" z="0.61" size="0.22"/>
  <object id="3" name="箱子" color="白色" shape="箱形" x="0.40" y="0.50" z="0.65" size="0.26"/>
  <object id="4" name="托盘" color="灰色" shape="箱形" x="0.40" y="-0.50" z="0.62" size="0.30"/>
</semantic_map>
"""
_LUNCH_EN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="chopsticks" color="red" shape="cylinder" x="0.35" y="0.05" z="0.61" size="0.22"/>
  <object id="2" name="tray" color="gray" shape="box" x="0.40" y="-0.50" z="0.62" size="0.30"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def lunch() -> SemanticMap:
    return parse_map(_LUNCH)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("把红色的快子放到拖盘里", {1}, 4),
        ("蓝筷子放做边的箱子里", {2}, 3),
        ("红筷子放左边的相子里", {1}, 3),
    ],
)
def test_a_request_with_slips_is_understood(
    session_zh: SessionFactory, lunch: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=lunch), moved, to)


def test_a_slip_in_an_english_valued_name(session_zh: SessionFactory) -> None:
    # 筷子 is CC-CEDICT's word for "chopsticks": 快子 is read as it
    confirmed(talk(session_zh, "把快子放到托盘上", scene=parse_map(_LUNCH_EN)), {1}, 2)
