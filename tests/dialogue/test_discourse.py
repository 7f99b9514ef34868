"""Discourse kinds of issue 9 §1 and the wrong actions of issue 10, in both languages."""

from __future__ import annotations

from collections import Counter

import pytest

from sortbot.dialogue.reply import Reply
from sortbot.scene import SemanticMap
from tests.dialogue.conftest import SessionFactory, talk

# -- issue 10: read numbers only where they are numbers -------------------------------------


@pytest.mark.parametrize("junk", ["{{7*7}}", "-2", "3/4", "#5"])
def test_code_like_numbers_are_no_quantity(session_en: SessionFactory, junk: str) -> None:
    (r,) = talk(session_en, f"put {junk} green apples in the left basket")
    assert r.act == "ask" and r.intention is None
    assert junk in r.text  # said back, not read as a number


@pytest.mark.parametrize("junk", ["{{7*7}}", "-2"])
def test_code_like_numbers_zh(session_zh: SessionFactory, junk: str) -> None:
    (r,) = talk(session_zh, f"把{junk}个绿苹果放到左边的篮子里")
    assert r.act == "ask" and junk in r.text


def test_terminal_escapes_are_stripped(session_en: SessionFactory) -> None:
    (r,) = talk(session_en, "put \x1b[31mtwo\x1b[0m green apples in the left \x1b]0;x\x07basket")
    assert r.act == "confirm" and r.intention is not None
    assert sorted(r.intention.objects) == [4, 5]
    assert "31" not in r.text


def test_right_away_is_no_place(session_en: SessionFactory) -> None:
    (r,) = talk(session_en, "put the big apple in the left basket right away")
    assert r.act == "confirm" and r.intention is not None and r.intention.to == 6


@pytest.mark.parametrize("digit", ["❽", "⑧", "８", "²", "٣", "½", "Ⅷ", "𝟕"])
def test_every_digit_form_is_a_number_or_unknown(
    session_en: SessionFactory, session_zh: SessionFactory, digit: str
) -> None:
    for r in (
        *talk(session_en, f"put {digit} apples in the left basket", "yes"),
        *talk(session_zh, f"把{digit}个苹果放到左边的篮子里", "是的"),
    ):
        assert r.act in ("ask", "mismatch", "confirm", "execute")


def test_unicode_digits_read_as_numbers(session_en: SessionFactory) -> None:
    (r,) = talk(session_en, "put ② green apples in the left basket")
    assert r.act == "confirm" and r.intention is not None and len(r.intention.objects) == 2


# -- issue 10: a chain of corrections keeps what it does not contradict ---------------------


def test_correction_chain_keeps_the_colour(session_en: SessionFactory) -> None:
    replies = talk(
        session_en,
        "put two small green apples in the left basket",
        "no, the big ones",
        "no, the small ones",
        "yes",
    )
    assert "big instead of small" in replies[1].text
    last = replies[-1]
    assert last.act == "execute" and last.intention is not None
    assert sorted(last.intention.objects) == [4, 5]  # still the green ones


def test_correction_chain_keeps_the_colour_zh(session_zh: SessionFactory) -> None:
    replies = talk(
        session_zh, "把两个小青苹果放到左边的篮子里", "不对，要大的", "不对，要小的", "是的"
    )
    last = replies[-1]
    assert last.act == "execute" and last.intention is not None
    assert sorted(last.intention.objects) == [4, 5]


def test_i_said_one_changes_the_quantity(session_en: SessionFactory) -> None:
    replies = talk(session_en, "put two small green apples in the left basket", "I said one")
    assert "one instead of two" in replies[1].text


# -- issue 9 §1: never stuck, and the robot's own wording -----------------------------------


@pytest.mark.parametrize(
    ("factory", "first", "unhelpful"),
    [
        ("session_en", "put a red apple in the left basket", "hmm, dunno"),
        ("session_zh", "把一个红苹果放到左边的篮子里", "我也不知道"),
    ],
)
def test_never_repeats_a_sentence_more_than_twice(
    request: pytest.FixtureRequest, factory: str, first: str, unhelpful: str
) -> None:
    make: SessionFactory = request.getfixturevalue(factory)
    session = make()
    replies = [session.step(first)]
    while replies[-1].act != "fail" and len(replies) < 12:
        replies.append(session.step(unhelpful))
    assert replies[-1].act == "fail"  # says plainly it cannot tell, and acts on nothing
    said = Counter(r.text for r in replies)
    assert max(said.values()) <= 2
    asked = [r.slots for r in replies if r.act in ("ask", "mismatch")]
    assert len({s[0] for s in asked if s}) > 1  # another slot was asked


def test_unclear_confirmation_is_not_repeated_verbatim(session_en: SessionFactory) -> None:
    replies = talk(session_en, "put the big apple in the left basket", *["dunno"] * 3)
    assert max(Counter(r.text for r in replies).values()) <= 2
    assert all(r.act != "execute" for r in replies)


@pytest.mark.parametrize(
    ("factory", "request_", "no"),
    [
        ("session_en", "put the big apple in the left basket", "no"),
        ("session_zh", "把大苹果放到左边的篮子里", "不对"),
    ],
)
def test_no_sentence_a_third_time_even_apart(
    request: pytest.FixtureRequest, factory: str, request_: str, no: str
) -> None:
    """The same request, refused at each confirmation, said again and again: the proposal
    and the questions between come back, but none a third time in the task; in the end the
    robot says plainly that it cannot work it out, and nothing moves."""
    session = request.getfixturevalue(factory)(learn=False)
    replies = [session.step(request_)]
    while replies[-1].act != "fail" and len(replies) < 16:
        replies.append(session.step(no if len(replies) % 2 else request_))
    assert max(Counter(r.text for r in replies).values()) <= 2, [r.text for r in replies]
    assert "fail" in {r.act for r in replies}
    assert all(r.act != "execute" for r in replies)


def test_list_agrees_with_its_first_item(session_en: SessionFactory) -> None:
    (r,) = talk(session_en, "put the red apple in the left basket")
    assert r.text.startswith("There is a big red apple and two small red apples")


def _no_containers(scene: SemanticMap) -> SemanticMap:
    return SemanticMap(tuple(o for o in scene if o.name != "basket"))


def test_no_container_in_view_says_so(
    session_en: SessionFactory, session_zh: SessionFactory, platform_map: SemanticMap
) -> None:
    scene = _no_containers(platform_map)
    (en,) = talk(session_en, "put the big apple away", scene=scene)
    (zh,) = talk(session_zh, "把大苹果收起来", scene=scene)
    assert "container" in en.text and "big red apple" in en.text
    assert not en.text.rstrip().endswith(" .") and "into ." not in en.text
    assert "容器" in zh.text


# -- issue 9 §1: location that combines ----------------------------------------------------

_ROWS = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.35" y="0.05" z="0.66" size="0.07"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.35" y="-0.05" z="0.66" size="0.07"/>
  <object id="4" name="apple" color="green" shape="sphere" x="0.50" y="0.15" z="0.66" size="0.07"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.50" y="0.05" z="0.66" size="0.09"/>
  <object id="6" name="pear" color="green" shape="sphere" x="0.50" y="-0.05" z="0.66" size="0.08"/>
  <object id="7" name="basket" color="brown" shape="box" x="0.42" y="0.45" z="0.65" size="0.30"/>
  <object id="8" name="basket" color="green" shape="box" x="0.42" y="-0.45" z="0.65" size="0.30"/>
  <object id="9" name="box" color="blue" shape="box" x="0.75" y="0.0" z="0.65" size="0.20"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def rows_map() -> SemanticMap:
    from sortbot.scene import parse_map

    return parse_map(_ROWS)


def _moved(replies: list[Reply]) -> list[int]:
    last = replies[-1]
    assert last.act == "execute" and last.intention is not None, replies[-1].text
    return sorted(last.intention.objects)


@pytest.mark.parametrize(
    ("lines", "expected"),
    [
        (("put the leftmost red apple into the box", "yes"), [1]),
        (("put the red apple on the far left into the box", "yes"), [1]),
        (("put the second red apple from the left into the box", "yes"), [2]),
        (("put the red apple into the box", "the second from the right", "yes"), [2]),
        (("put the apple at the back left into the box", "yes"), [4]),
        (("put the front left apple into the box", "yes"), [1]),
        (("put an apple from the back row into the box", "the left one", "yes"), [4]),
        (("put the middle one of the red apples into the box", "yes"), [2]),
        (("put the middle one in the back row into the box", "yes"), [5]),
        (("put the apple in the front row, second from the right, into the box", "yes"), [2]),
    ],
)
def test_combined_locations_en(
    session_en: SessionFactory, rows_map: SemanticMap, lines: tuple[str, ...], expected: list[int]
) -> None:
    assert _moved(talk(session_en, *lines, scene=rows_map)) == expected


@pytest.mark.parametrize(
    ("lines", "expected"),
    [
        (("把最左边的红苹果放到盒子里", "是的"), [1]),
        (("把左边第二个红苹果放到盒子里", "是的"), [2]),
        (("把从右边数第二个红苹果放到盒子里", "是的"), [2]),
        (("把左后方的那个苹果放到盒子里", "是的"), [4]),
        (("把一个红苹果放到盒子里", "前面一排靠左的", "是的"), [1]),
        (("把后排中间的那个放到盒子里", "是的"), [5]),
        (("把第二排最左边的苹果放到盒子里", "是的"), [4]),
    ],
)
def test_combined_locations_zh(
    session_zh: SessionFactory, rows_map: SemanticMap, lines: tuple[str, ...], expected: list[int]
) -> None:
    assert _moved(talk(session_zh, *lines, scene=rows_map)) == expected


def test_a_place_that_ties_says_so_and_lists_the_choices(
    session_en: SessionFactory, rows_map: SemanticMap
) -> None:
    (r,) = talk(session_en, "put the apple closest to the robot into the box", scene=rows_map)
    assert r.act == "mismatch" and r.slots == ("Obj_location",)
    assert "cannot tell" in r.text and " or " in r.text
    assert "There is no" not in r.text


def test_colour_named_like_the_fruit_is_said_once(session_en: SessionFactory) -> None:
    from sortbot import data_dir
    from sortbot.scene import read_map

    (r,) = talk(
        session_en, "put a lemon in the box", scene=read_map(data_dir() / "scenes" / "rows.xml")
    )
    assert "an orange." in r.text and "orange orange" not in r.text
