"""Kinds of heldout30's Chinese failures (Shanghai-flavoured Putonghua, terse experts), on a
cup table of our own:

- 都 (Wu 侪) before 在 and a where-word asks where each of them is (红杯子侪在啥地方？): all of
  them; only 都在 said as a statement (梨都在前排) is no "all".
- Wu 个 after a colour, size or place with no noun after it (红个, 当中个, 左面个) is "that one":
  one thing, asked which when several fit, never "how many?".
- Wu 脱 glued after a verb is 掉 (收脱 = 收掉); 侬 glued to the word before it (离侬) is 你;
  Cantonese 几多 cut across its measure word (几|多只) is 多少.
"""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk

#: a front row of cups (red 1 leftmost, red 2, red 3, white 4 rightmost), a back row of
#: spoons (red 5 left, white 6 right); two bowls on the left, one near (20) and one far
#: (21); a tray on the right (22) holding a red cup (7).
_CUPS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.25" z="0.67" size="0.08"/>
  <object id="2" name="杯子" color="红色" shape="圆柱" x="0.35" y="0.08" z="0.67" size="0.08"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.35" y="-0.09" z="0.67" size="0.08"/>
  <object id="4" name="杯子" color="白色" shape="圆柱" x="0.35" y="-0.26" z="0.67" size="0.08"/>
  <object id="5" name="勺子" color="红色" shape="长条" x="0.58" y="0.15" z="0.64" size="0.12"/>
  <object id="6" name="勺子" color="白色" shape="长条" x="0.58" y="-0.15" z="0.64" size="0.12"/>
  <object id="20" name="碗" color="白色" shape="圆柱" x="0.30" y="0.50" z="0.65" size="0.18"/>
  <object id="21" name="碗" color="白色" shape="圆柱" x="0.75" y="0.50" z="0.65" size="0.18"/>
  <object id="22" name="托盘" color="黑色" shape="箱形" x="0.55" y="-0.50" z="0.65" size="0.24"/>
  <object id="7" name="杯子" color="红色" shape="圆柱" x="0.55" y="-0.50" z="0.67" size="0.08"/>
</semantic_map>
"""
NEAR_BOWL, FAR_BOWL, TRAY = 20, 21, 22


@pytest.fixture(scope="module")
def cups() -> SemanticMap:
    return parse_map(_CUPS)


@pytest.mark.parametrize(
    "say", ["红杯子侪在啥地方？", "红杯子都在什么地方？", "红杯子都辣啥地方？"]
)
def test_all_asked_where(session_zh: SessionFactory, cups: SemanticMap, say: str) -> None:
    (reply,) = talk(session_zh, say, scene=cups)
    assert reply.act == "inform", reply.text
    assert reply.answer is not None and set(reply.answer["objects"]) == {1, 2, 3, 7}, reply.text


@pytest.mark.parametrize(
    ("lines", "objects", "to"),
    [
        (("红个摆托盘里", "勺子"), {5}, TRAY),
        (("白色个放托盘里", "杯子"), {4}, TRAY),
        (("红个", "杯子，左面个", "托盘"), {1}, TRAY),
        (("红杯子，当中个，摆托盘里",), {2}, TRAY),
    ],
)
def test_ge_alone_is_one(
    session_zh: SessionFactory,
    cups: SemanticMap,
    lines: tuple[str, ...],
    objects: set[int],
    to: int,
) -> None:
    replies = talk(session_zh, *lines, scene=cups)
    assert all("Obj_qty" not in r.slots for r in replies), [r.text for r in replies]
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert moves(replies[-1]) == (objects, {to}), replies[-1].text


def test_ge_before_noun_is_de(session_zh: SessionFactory, cups: SemanticMap) -> None:
    (reply,) = talk(session_zh, "白色个勺子摆前面个碗里", scene=cups)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == ({6}, {NEAR_BOWL}), reply.text


def test_verb_tuo_is_diao(session_zh: SessionFactory, cups: SemanticMap) -> None:
    replies = talk(session_zh, "白勺子帮我收脱", "托盘", scene=cups)
    assert replies[0].act == "ask" and "Des_name" in replies[0].slots, replies[0].text
    assert moves(replies[-1]) == ({6}, {TRAY}), replies[-1].text


def test_nong_glued_is_you(session_zh: SessionFactory, cups: SemanticMap) -> None:
    replies = talk(session_zh, "白勺子", "离侬近一眼个碗", scene=cups)
    assert replies[-1].act == "confirm", [r.text for r in replies]
    assert moves(replies[-1]) == ({6}, {NEAR_BOWL}), replies[-1].text


#: two collars and a bowl: 多条 (jieba's "several strips") was read as a name and matched to
#: the collars, so 有几多条狗绳 counted them.
_COLLARS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="项圈" color="红色" shape="圆环" x="0.40" y="0.10" z="0.66" size="0.10"/>
  <object id="2" name="项圈" color="蓝色" shape="圆环" x="0.40" y="-0.10" z="0.66" size="0.10"/>
  <object id="20" name="碗" color="白色" shape="圆柱" x="0.45" y="0.45" z="0.65" size="0.18"/>
</semantic_map>
"""


@pytest.mark.parametrize(("say", "count"), [("有几多条狗绳？", 0), ("几多个项圈？", 2)])
def test_jiduo_asks_how_many(session_zh: SessionFactory, say: str, count: int) -> None:
    (reply,) = talk(session_zh, say, scene=parse_map(_COLLARS))
    assert reply.act == "inform" and reply.answer == {"count": count}, reply.text


@pytest.mark.parametrize(
    ("say", "objects", "to"),
    [
        # a repair naming another container: the withdrawn one's place goes with it
        ("白勺子摆左手边碗里，哦不，摆托盘里", {6}, TRAY),
        ("白勺子放白色的碗里，不对，放托盘里", {6}, TRAY),
        # 算了，换到…: "move it to … instead"
        ("白勺子摆托盘里，算了，换到前面个碗", {6}, NEAR_BOWL),
        # a remark of someone else's doing after the command (Wu 阿拉 我们, 伊 他)
        ("白勺子摆托盘里，阿拉等伊收钞票", {6}, TRAY),
        # two ordinals joined by Wu 搭 "and", gathered by 侪 "both": one of each
        ("左数第二只杯子搭右数第一只，侪摆托盘里", {2, 4}, TRAY),
    ],
)
def test_terse_corrections_and_remarks(
    session_zh: SessionFactory, cups: SemanticMap, say: str, objects: set[int], to: int
) -> None:
    (reply,) = talk(session_zh, say, scene=cups)
    assert reply.act == "confirm", reply.text
    assert moves(reply) == (objects, {to}), reply.text
