"""Voice-typed, southwestern-flavoured Mandarin (issue 9 §1, heldout20): a phone's
speech-to-text leaves spaces for pauses and no punctuation, Sichuan/Chongqing words stand for
standard ones (啥子 什么, 没得 没有, 晓得 知道, 头 after a noun 里头, 前头/后头), tag questions
and 要得 are no requests. Scene and sentences of our own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, confirmed, talk

# A study desk valued in Chinese: notebooks red (1, left) and blue (2); two yellow pencils,
# 3 near the robot and 4 far; a white box on the left (5) with a pink eraser (6) in it; a
# grey tray at the front right (7) and a green basket at the back right (8).
_DESK = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="本子" color="红色" shape="箱形" x="0.35" y="0.20" z="0.63" size="0.20"/>
  <object id="2" name="本子" color="蓝色" shape="箱形" x="0.35" y="0.05" z="0.63" size="0.20"/>
  <object id="3" name="铅笔" color="黄色" shape="圆柱" x="0.30" y="-0.10" z="0.63" size="0.18"/>
  <object id="4" name="铅笔" color="黄色" shape="圆柱" x="0.50" y="-0.15" z="0.63" size="0.18"/>
  <object id="5" name="盒子" color="白色" shape="箱形" x="0.45" y="0.45" z="0.65" size="0.26"/>
  <object id="6" name="橡皮" color="粉色" shape="箱形" x="0.45" y="0.45" z="0.66" size="0.05"/>
  <object id="7" name="托盘" color="灰色" shape="箱形" x="0.35" y="-0.45" z="0.65" size="0.28"/>
  <object id="8" name="篮子" color="绿色" shape="箱形" x="0.70" y="-0.45" z="0.65" size="0.28"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def desk() -> SemanticMap:
    return parse_map(_DESK)


@pytest.mark.parametrize("say", ["盒子头有啥子", "盒子里头有啥子嘛", "那个盒子里有啥子东西"])
def test_shazi_asks_what(session_zh: SessionFactory, desk: SemanticMap, say: str) -> None:
    reply = talk(session_zh, say, scene=desk)[-1]
    assert reply.act == "inform" and reply.answer == {"objects": [6]}, reply.text


@pytest.mark.parametrize(
    ("lines", "moved", "to"),
    [
        # spaces for pauses, 头 after a noun for 里头 ("among the pencils", "into the tray")
        (("两支铅笔头 近一点那支 放到托盘头",), {3}, 7),
        (("铅笔头远一点的那支 放到后头那个篮子里 要得",), {4}, 8),
        # a homophone whose last character jieba glued to the 头 after it (拖 for 托)
        (("把蓝色的本子放到拖盘头",), {2}, 7),
        # 蓝 "blue" is ours, but 蓝子 is no noun of a colour: the basket (篮子)
        (("红本子放到后头的蓝子头",), {1}, 8),
        # a tag question before or after the request says nothing
        (("晓得不 红本子放到前头那个托盘里",), {1}, 7),
        (("蓝色的本子放盒子里 晓得了不",), {2}, 5),
        # the part after a pause is a clause of its own: 除了红的 | 本子都…
        (("除了红的 本子都放盒子里",), {2}, 5),
        (("本子 蓝色那个 放到篮子里",), {2}, 8),
        # 没得 is 没有: the echo of what is missing, then the substitute
        (("把绿色的本子放到盒子里", "没得绿的 那蓝的"), {2}, 5),
    ],
)
def test_voice_typed_southwestern_requests(
    session_zh: SessionFactory, desk: SemanticMap, lines: tuple[str, ...], moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, *lines, scene=desk), moved, to)


@pytest.mark.parametrize("answer", ["黄色的 远一点那支", "黄的，靠后的那支"])
def test_a_description_said_in_two_breaths_is_one_thing(
    session_zh: SessionFactory, desk: SemanticMap, answer: str
) -> None:
    # asked which pencil: colour, then after a pause the place, no destination
    confirmed(talk(session_zh, "那支铅笔放到盒子里", answer, scene=desk), {4}, 5)


def test_a_container_described_in_two_breaths(
    session_zh: SessionFactory, desk: SemanticMap
) -> None:
    # asked which container on the right: the same two breaths name the grey tray
    replies = talk(session_zh, "红本子放到右边那个", "灰色的 前面那个", scene=desk)
    confirmed(replies, {1}, 7)


@pytest.mark.parametrize(
    "say", ["红本子放盒子里 蓝本子放篮子里", "红本子放盒子里 然后蓝本子放篮子里 要得"]
)
def test_two_commands_said_with_a_pause_between(
    session_zh: SessionFactory, desk: SemanticMap, say: str
) -> None:
    # (蓝本子 is 蓝 + the scene's 本子, not jieba's 蓝本 "blueprint" + 子)
    reply = talk(session_zh, say, scene=desk)[-1]
    assert reply.act == "confirm", reply.text
    done = [(set(i.objects), i.to) for i in reply.intentions]
    assert done == [({1}, 5), ({2}, 8)], reply.text


@pytest.mark.parametrize("yes", ["要得", "得行", "莫得问题", "巴适"])
def test_southwestern_yes(session_zh: SessionFactory, desk: SemanticMap, yes: str) -> None:
    assert talk(session_zh, "蓝色的本子放盒子里", yes, scene=desk)[-1].act == "execute"


@pytest.mark.parametrize("no", ["不得行", "要不得"])
def test_southwestern_no(session_zh: SessionFactory, desk: SemanticMap, no: str) -> None:
    reply = talk(session_zh, "蓝色的本子放盒子里", no, scene=desk)[-1]
    assert reply.act == "ask" and reply.intention is None, reply.text


def test_tou_after_no_noun_is_no_inside(session_zh: SessionFactory, desk: SemanticMap) -> None:
    # 那头 "that end" and a 头 after a numeral are not 里头
    zh = session_zh(scene=desk).language
    vocab = session_zh(scene=desk).vocab
    assert zh._standard("放那头的篮子", vocab) == "放那头的篮子"  # type: ignore[attr-defined]
    assert zh._standard("篮子头有啥子", vocab) == "篮子里头有什么"  # type: ignore[attr-defined]


# A market crate, English-valued: red blocks 1 and 2, a red ball 3, a green net 4, green
# peppers 5 and 7, a red pepper 6; a blue bucket (8) on the left, a white bowl (9) on the right.
_CRATE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cube" color="red" shape="box" x="0.35" y="0.25" z="0.65" size="0.05"/>
  <object id="2" name="cube" color="red" shape="box" x="0.35" y="0.10" z="0.65" size="0.05"/>
  <object id="3" name="ball" color="red" shape="sphere" x="0.45" y="0.00" z="0.66" size="0.07"/>
  <object id="4" name="net" color="green" shape="box" x="0.45" y="-0.15" z="0.64" size="0.20"/>
  <object id="5" name="pepper" color="green" shape="sphere" x="0.30" y="-0.10" z="0.66" size="0.08"/>
  <object id="6" name="pepper" color="red" shape="sphere" x="0.30" y="0.00" z="0.66" size="0.08"/>
  <object id="7" name="pepper" color="green" shape="sphere" x="0.55" y="0.15" z="0.66" size="0.08"/>
  <object id="8" name="bucket" color="blue" shape="cylinder" x="0.40" y="0.50" z="0.65" size="0.28"/>
  <object id="9" name="bowl" color="white" shape="cylinder" x="0.40" y="-0.50" z="0.65" size="0.25"/>
</semantic_map>
"""


@pytest.mark.parametrize(
    ("say", "moved", "to"),
    [
        # 子 said after a noun CC-CEDICT lacks with it: the net (网)
        ("把网子放到碗里", {4}, 9),
        # 青椒 is a green pepper, 红椒 a red one: the colour is in the word
        ("两个青椒都放碗里", {5, 7}, 9),
        ("把红椒放到桶里", {6}, 8),
    ],
)
def test_names_said_with_a_suffix_or_a_colour(
    session_zh: SessionFactory, say: str, moved: set[int], to: int
) -> None:
    confirmed(talk(session_zh, say, scene=parse_map(_CRATE)), moved, to)
