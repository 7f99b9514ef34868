"""South-western (Sichuan/Chongqing) colloquial Mandarin and busy parents (issue 9 §1;
heldout25): a word said to a child between dashes (——幺儿莫动！——, ——宝宝你莫抓——) is no part of
the request; 拿切 (拿去), 收一哈 (收一下), 除开 (除了) and the formal 除…以外 are read; a
self-repair between dashes (那个A——哦不，那个B——) keeps B only; and the everyday Chinese words
for things an English-valued map names (牙胶 teether, 多肉 succulent, 麻绳 twine, 车座 saddle)
find them. Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A kitchen table, Chinese-valued: bowls of fruit... three 桔子 (orange 1, 2, green 3), a big and
# a small 勺子 (4, 5), a red 杯子 (6); a 篮子 (7) on the left, a 盘子 (8) on the right.
_KITCHEN = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="桔子" color="橙色" shape="球体" x="0.30" y="0.20" z="0.66" size="0.07"/>
  <object id="2" name="桔子" color="橙色" shape="球体" x="0.30" y="0.05" z="0.66" size="0.07"/>
  <object id="3" name="桔子" color="绿色" shape="球体" x="0.30" y="-0.10" z="0.66" size="0.07"/>
  <object id="4" name="勺子" color="白色" shape="长方体" x="0.50" y="0.15" z="0.64" size="0.16"/>
  <object id="5" name="勺子" color="白色" shape="长方体" x="0.50" y="-0.05" z="0.64" size="0.10"/>
  <object id="6" name="杯子" color="红色" shape="圆柱体" x="0.60" y="-0.20" z="0.68" size="0.09"/>
  <object id="7" name="篮子" color="棕色" shape="长方体" x="0.40" y="0.50" z="0.65" size="0.28"/>
  <object id="8" name="盘子" color="白色" shape="圆柱体" x="0.40" y="-0.50" z="0.65" size="0.26"/>
</semantic_map>
"""  # fmt: skip
BASKET, PLATE = 7, 8

# A garden shed, English-valued: a purple and a green succulent (1, 2), brown twine (3), a
# black saddle (4), a blue teether (5); a grey bin (6, left), a red bucket (7, right).
_SHED = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="succulent" color="purple" shape="sphere" x="0.30" y="0.20" z="0.67" size="0.09"/>
  <object id="2" name="succulent" color="green" shape="sphere" x="0.30" y="0.00" z="0.67" size="0.09"/>
  <object id="3" name="twine" color="brown" shape="cylinder" x="0.50" y="0.15" z="0.66" size="0.08"/>
  <object id="4" name="saddle" color="black" shape="box" x="0.50" y="-0.10" z="0.68" size="0.18"/>
  <object id="5" name="teether" color="blue" shape="box" x="0.65" y="0.05" z="0.64" size="0.06"/>
  <object id="6" name="bin" color="grey" shape="cylinder" x="0.40" y="0.48" z="0.65" size="0.26"/>
  <object id="7" name="bucket" color="red" shape="cylinder" x="0.40" y="-0.48" z="0.65" size="0.24"/>
</semantic_map>
"""  # fmt: skip
BIN, BUCKET = 6, 7


@pytest.fixture(scope="module")
def kitchen() -> SemanticMap:
    return parse_map(_KITCHEN)


@pytest.fixture(scope="module")
def shed() -> SemanticMap:
    return parse_map(_SHED)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("那个红杯子——幺儿莫动！——放到盘子里", {6}, PLATE),
        ("那个大勺子——宝宝你莫抓——放篮子头", {4}, BASKET),
        ("绿色的桔子——娃儿乖，莫哭——放到盘子里", {3}, PLATE),
    ],
)
def test_a_word_to_a_child_between_dashes(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    replies = talk(session_zh, say, scene=kitchen)
    confirmed(replies, moved, to)
    assert "幺" not in replies[-1].text and "宝宝" not in replies[-1].text, replies[-1].text


def test_a_clause_to_a_child_that_names_a_thing_is_no_aside(
    session_zh: SessionFactory, kitchen: SemanticMap
) -> None:
    # the child's name opens it, but it names the cup: part of what is asked
    confirmed(talk(session_zh, "宝宝，红杯子放到盘子里", scene=kitchen), {6}, PLATE)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("那个小勺子，拿切放篮子头", {5}, BASKET),
        ("除开绿色那个，桔子都放到盘子里", {1, 2}, PLATE),
        ("桔子除绿色那个以外，全部放入盘子", {1, 2}, PLATE),
    ],
)
def test_southwestern_verbs_and_exclusions(
    session_zh: SessionFactory, kitchen: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=kitchen), moved, to)


def test_a_lone_chu_opens_no_exclusion(session_zh: SessionFactory, kitchen: SemanticMap) -> None:
    # 除 frames an exclusion only when 以外/之外 closes it in the clause
    from sortbot.dialogue.discourse import exclusion_markers, markers

    m = markers("zh")
    assert exclusion_markers("桔子除绿色那个以外都放盘子", m)
    assert not exclusion_markers("删除那个记录", m)


def test_a_self_repair_between_dashes_keeps_the_later_thing(
    session_zh: SessionFactory, kitchen: SemanticMap
) -> None:
    replies = talk(
        session_zh, "那个红杯子——哦不，那个绿色的桔子——你帮我收一哈", "放篮子里", scene=kitchen
    )
    confirmed(replies, {3}, BASKET)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("那个紫色的多肉放到红色的桶里", {1}, BUCKET),
        ("那个麻绳放进垃圾桶", {3}, BIN),
        ("把那个车座放进垃圾桶", {4}, BIN),
        ("那个蓝色的牙胶放到红色的桶里", {5}, BUCKET),
    ],
)
def test_everyday_words_for_english_valued_things(
    session_zh: SessionFactory, shed: SemanticMap, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=shed), moved, to)
