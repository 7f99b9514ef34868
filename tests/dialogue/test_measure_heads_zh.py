"""Every Chinese noun a reply says is counted with its own measure word (issue 9 §1): the
lexicon's (化妆棉: 片; a 麻将 tile: 张, not CEDICT's 副 of a set), else CC-CEDICT's, else its
head's (麻绳: 绳 -> 根; 丝带: 带 -> 条; 药瓶: a container, 个), else 个 — in a list, a count, a
"which one" and a question. Scenes and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.dialogue.wording import Phrase, wording_for
from sortbot.language.lexicon import Lexicon
from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

# a craft table: twine (brown, white), cotton pads, ribbons (red, blue), mahjong tiles;
# a green basket left, a white box right
_CRAFT = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="麻绳" color="棕色" shape="圆柱" x="0.30" y="0.25" z="0.66" size="0.12"/>
  <object id="2" name="麻绳" color="白色" shape="圆柱" x="0.30" y="0.08" z="0.66" size="0.12"/>
  <object id="3" name="化妆棉" color="白色" shape="圆柱" x="0.30" y="-0.10" z="0.66" size="0.06"/>
  <object id="4" name="化妆棉" color="白色" shape="圆柱" x="0.30" y="-0.28" z="0.66" size="0.06"/>
  <object id="5" name="丝带" color="红色" shape="箱形" x="0.45" y="0.25" z="0.66" size="0.10"/>
  <object id="6" name="丝带" color="蓝色" shape="箱形" x="0.45" y="0.10" z="0.66" size="0.10"/>
  <object id="7" name="麻将" color="白色" shape="箱形" x="0.45" y="-0.10" z="0.66" size="0.03"/>
  <object id="8" name="麻将" color="绿色" shape="箱形" x="0.45" y="-0.25" z="0.66" size="0.03"/>
  <object id="14" name="篮子" color="绿色" shape="箱形" x="0.35" y="0.56" z="0.65" size="0.28"/>
  <object id="15" name="盒子" color="白色" shape="箱形" x="0.35" y="-0.56" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    return Lexicon.load()


@pytest.fixture(scope="module")
def craft() -> SemanticMap:
    return parse_map(_CRAFT)


def test_the_platform_is_listed_with_each_nouns_measure_word(
    session_zh: SessionFactory, craft: SemanticMap
) -> None:
    (reply,) = talk(session_zh, "平台上有什么？", scene=craft, learn=False)
    for counted in ("一根棕麻绳", "两片白化妆棉", "一条红丝带", "一张白麻将"):
        assert counted in reply.text, reply.text
    assert "个" not in reply.text, reply.text


@pytest.mark.parametrize(
    ("line", "measure", "noun"),
    [
        ("把麻绳放到篮子里", "根", "麻绳"),
        ("把化妆棉放到盒子里", "片", "化妆棉"),
        ("把丝带放进篮子", "条", "丝带"),
        ("把麻将放到盒子里", "张", "麻将"),
    ],
)
def test_which_one_and_how_many_take_the_nouns_measure_word(
    session_zh: SessionFactory, craft: SemanticMap, line: str, measure: str, noun: str
) -> None:
    (reply,) = talk(session_zh, line, scene=craft, learn=False)
    assert f"哪{measure}" in reply.text, reply.text
    assert f"两{measure}都要" in reply.text, reply.text


def test_a_count_and_a_tie_take_the_nouns_measure_word(
    session_zh: SessionFactory, craft: SemanticMap
) -> None:
    confirm, _ = talk(session_zh, "把两根麻绳放到篮子里", "是的", scene=craft, learn=False)
    assert "两根麻绳" in confirm.text, confirm.text
    (tie,) = talk(session_zh, "把中间的丝带放到盒子里", scene=craft, learn=False)
    assert "哪条丝带" in tie.text, tie.text


@pytest.mark.parametrize(
    ("noun", "measure"),
    [
        ("麻绳", "根"),  # 绳
        ("跳绳", "根"),
        ("丝带", "条"),  # 带
        ("卫生纸", "张"),  # 纸
        ("水彩笔", "支"),  # 笔
        ("药瓶", "个"),  # a container is counted with 个, not with itself
        ("胶水瓶", "个"),
        ("化妆棉", "片"),  # the lexicon's
        ("麻将", "张"),  # the lexicon's, not CEDICT's 副 (a set)
        ("香蕉", "根"),  # CEDICT's
        ("线轴", "个"),  # nothing fits: 个
    ],
)
def test_measure_of_a_noun_comes_from_the_lexicon_cedict_or_its_head(
    lexicon: Lexicon, noun: str, measure: str
) -> None:
    w = wording_for("zh", lexicon)
    assert w.measure(Phrase(None, noun=noun)) == measure
