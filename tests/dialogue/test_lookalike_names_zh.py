"""Look-alike names the lexicon merges (issue 9 §1): 橙子 and 橘子 are both ``orange`` in the
lexicon; a scene whose own values hold both keeps them apart, each word naming its own objects,
while a scene with only one of them still takes either word (and 水果 still covers both)."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, talk

_BOTH = """<semantic_map frame="robot">
  <object id="1" name="橙子" color="橙色" shape="球形" x="0.40" y="0.20" z="0.67" size="0.09"/>
  <object id="2" name="橘子" color="橙色" shape="球形" x="0.40" y="0.00" z="0.66" size="0.06"/>
  <object id="3" name="橘子" color="绿色" shape="球形" x="0.55" y="-0.10" z="0.66" size="0.06"/>
  <object id="4" name="苹果" color="红色" shape="球形" x="0.55" y="0.15" z="0.66" size="0.08"/>
  <object id="5" name="盒子" color="白色" shape="箱形" x="0.30" y="0.55" z="0.65" size="0.26"/>
  <object id="6" name="碗" color="蓝色" shape="圆柱" x="0.30" y="-0.55" z="0.65" size="0.22"/>
</semantic_map>"""

_ONE = """<semantic_map frame="robot">
  <object id="1" name="橙子" color="橙色" shape="球形" x="0.40" y="0.20" z="0.67" size="0.09"/>
  <object id="2" name="苹果" color="红色" shape="球形" x="0.40" y="0.00" z="0.66" size="0.08"/>
  <object id="5" name="盒子" color="白色" shape="箱形" x="0.30" y="0.55" z="0.65" size="0.26"/>
</semantic_map>"""


@pytest.fixture(scope="module")
def both() -> SemanticMap:
    return parse_map(_BOTH)


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        ("两个橘子都放碗里", [2, 3], 6),
        ("把橙子放进盒子", [1], 5),
        ("帮我把绿的橘子放到碗里", [3], 6),
        ("把水果都放进盒子", [1, 2, 3, 4], 5),
    ],
)
def test_each_word_names_its_own_value(
    session_zh: SessionFactory, both: SemanticMap, say: str, moved: list[int], to: int
) -> None:
    (r,) = talk(session_zh, say, scene=both)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == moved
    assert r.intention.to == to


@pytest.mark.parametrize(("say", "count"), [("橘子有几个？", 2), ("桌上有几个橙子？", 1)])
def test_how_many_counts_its_own_value(
    session_zh: SessionFactory, both: SemanticMap, say: str, count: int
) -> None:
    (r,) = talk(session_zh, say, scene=both)
    assert r.act == "inform" and r.answer == {"count": count}, r.text


def test_with_one_of_them_the_merge_still_helps(session_zh: SessionFactory) -> None:
    (r,) = talk(session_zh, "把橘子放进盒子", scene=parse_map(_ONE))
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [1]
