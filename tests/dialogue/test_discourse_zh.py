"""Chinese discourse of issue 9 §1 on the rows scene (a front row of three red apples, a back
row of two green apples and an orange; a brown basket left, a green basket right, an orange
box at the back), with sentences of our own."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把右后方的东西放进盒子", [6]),  # a corner: one thing
        ("前排靠右的苹果放到左边篮子里", [3]),  # a side within a row
        ("第一排偏左的红苹果搁盒子里", [1]),
    ],
)
def test_a_place_that_names_one_position_is_one_object(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: list[int]
) -> None:
    first, done = talk(session_zh, say, "是的", scene=rows)
    assert first.act == "confirm", first.text  # no "how many?"
    assert done.intention is not None and list(done.intention.objects) == moved


def test_a_place_with_that_one_is_one_object(session_zh: SessionFactory, rows: SemanticMap) -> None:
    s = session_zh(scene=rows)
    assert s.language.parse("后排靠左的那个", s.vocab).qty == 1
    assert s.language.parse("前面一排右边这个", s.vocab).qty == 1


@pytest.mark.parametrize(
    ("lines", "count"),
    [
        (("把一个红苹果放进盒子", "哪个红苹果都行"), 1),
        (("两个红苹果放进盒子里", "随便哪两个"), 2),
        (("给我挑个红苹果放盒子里", "不管哪个都可以"), 1),
    ],
)
def test_a_wh_word_with_dou_is_a_free_choice(
    session_zh: SessionFactory, rows: SemanticMap, lines: tuple[str, ...], count: int
) -> None:
    *_, r = talk(session_zh, *lines, scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and len(r.intention.objects) == count
    assert set(r.intention.objects) <= {1, 2, 3}


def test_that_one_answering_where_is_the_container(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    asked, r = talk(session_zh, "前排的苹果都收起来", "绿色的那个", scene=rows)
    assert asked.act == "ask" and "Des_name" in asked.slots
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [1, 2, 3]
    assert r.intention.to == 8


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("两个绿苹果里大一点的那个放进盒子", [5]),  # the group's count is not the quantity
        ("这两个绿苹果中靠左的放到盒子里", [4]),
        ("把两个绿苹果里离机器人远一点的那个搁到盒子里", [4]),  # distance, not x
        ("后排的苹果里面小的那个放盒子里", [4]),
    ],
)
def test_a_partitive_picks_one_of_the_group(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: list[int]
) -> None:
    first, done = talk(session_zh, say, "是的", scene=rows)
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == moved
    assert done.intention.to == 9


def test_a_container_with_li_is_no_partitive(session_zh: SessionFactory, rows: SemanticMap) -> None:
    s = session_zh(scene=rows)
    p = s.language.parse("两个红苹果放到左边的篮子里", s.vocab)
    assert p.qty == 2 and p.dest.name == "basket"
    p = s.language.parse("离你最近的那个苹果", s.vocab)
    assert p.obj.location == "nearest" and not p.unknown


def test_the_other_one_after_no_is_the_other_object(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    first, no, changed = talk(
        session_zh, "把大的绿苹果放进盒子", "不对", "盒子是对的，我要的是另外一个绿苹果", scene=rows
    )
    assert first.intention is not None and list(first.intention.objects) == [5]
    assert no.act == "ask"
    assert changed.act == "confirm" and changed.intention is not None
    assert list(changed.intention.objects) == [4] and changed.intention.to == 9


_ORCHARD = """<semantic_map frame="robot">
  <object id="1" name="pear" color="green" shape="sphere" x="0.35" y="0.15" z="0.66" size="0.07"/>
  <object id="2" name="pear" color="green" shape="sphere" x="0.35" y="0.00" z="0.66" size="0.07"/>
  <object id="3" name="lime" color="green" shape="sphere" x="0.43" y="-0.25" z="0.66" size="0.05"/>
  <object id="4" name="pear" color="yellow" shape="sphere" x="0.50" y="0.15" z="0.66" size="0.07"/>
  <object id="5" name="pear" color="yellow" shape="sphere" x="0.50" y="0.00" z="0.66" size="0.07"/>
  <object id="6" name="plum" color="purple" shape="sphere" x="0.62" y="-0.20" z="0.66" size="0.05"/>
  <object id="7" name="bowl" color="white" shape="box" x="0.45" y="0.45" z="0.65" size="0.25"/>
</semantic_map>"""


def test_a_row_without_a_kind_asks_what_it_is(session_zh: SessionFactory) -> None:
    from sortbot.scene import parse_map

    first, named, done = talk(
        session_zh, "后面那排右数第二个放碗里", "梨", "是的", scene=parse_map(_ORCHARD)
    )
    assert first.act == "mismatch" and first.slots[0] == "Obj_name"
    assert named.act == "confirm", named.text
    assert named.intention is not None and list(named.intention.objects) == [4]
    assert done.act == "execute"


def test_a_new_description_after_no_such_object_drops_the_questioned_colour(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    none, r = talk(
        session_zh, "把后排的红苹果放进盒子", "后面是绿的啊？那就拿后排最左边那个吧", scene=rows
    )
    assert none.act == "mismatch" and "Obj_color" in none.slots
    assert r.act == "confirm", r.text
    assert r.intention is not None and list(r.intention.objects) == [4]


def test_a_restated_colour_is_kept(session_zh: SessionFactory, rows: SemanticMap) -> None:
    _, r = talk(session_zh, "把后排的红苹果放进盒子", "红的，后排最左边那个", scene=rows)
    assert r.act == "mismatch"  # still no red apple there: said back, not silently dropped


@pytest.mark.parametrize(
    ("say", "moved"),
    [
        ("把右后角那个水果放进盒子", [6]),  # a corner
        ("最靠近你的那个绿苹果搁盒子里", [5]),  # nearest the robot
        ("后排中间那个放进盒子", [5]),  # a place-only topic before its verb is the object
        ("右边第二个红苹果放到盒子里", [2]),
        ("把红苹果中间的那个放进盒子", [2]),  # the noun first, then which one of them
    ],
)
def test_more_places(
    session_zh: SessionFactory, rows: SemanticMap, say: str, moved: list[int]
) -> None:
    first, done = talk(session_zh, say, "是的", scene=rows)
    assert first.act == "confirm", first.text
    assert done.intention is not None and list(done.intention.objects) == moved


def test_an_excluded_place_leaves_out_one(session_zh: SessionFactory, rows: SemanticMap) -> None:
    (r,) = talk(session_zh, "除了最右边的，别的红苹果都放到盒子里", scene=rows)
    assert r.act == "confirm", r.text
    assert r.intention is not None and sorted(r.intention.objects) == [1, 2]


def test_which_basket_lists_baskets_not_objects(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    *_, r = talk(session_zh, "把一个红苹果放进篮子里", "左边的", "不知道", "不知道", scene=rows)
    assert r.slots and all(s.startswith("Des_") for s in r.slots)
    assert "篮子" in r.text and "苹果" not in r.text


_STALL = """<semantic_map frame="robot">
  <object id="1" name="orange" color="orange" shape="sphere" x="0.32" y="0.10" z="0.66" size="0.08"/>
  <object id="2" name="orange" color="green" shape="sphere" x="0.45" y="0.10" z="0.66" size="0.07"/>
  <object id="3" name="pear" color="yellow" shape="sphere" x="0.35" y="-0.15" z="0.66" size="0.10"/>
  <object id="4" name="pear" color="yellow" shape="sphere" x="0.50" y="-0.15" z="0.66" size="0.07"/>
  <object id="5" name="box" color="white" shape="box" x="0.75" y="0.00" z="0.65" size="0.24"/>
  <object id="6" name="pear" color="yellow" shape="sphere" x="0.75" y="0.03" z="0.66" size="0.07"/>
</semantic_map>"""


@pytest.fixture(scope="module")
def stall() -> SemanticMap:
    from sortbot.scene import parse_map

    return parse_map(_STALL)


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("成熟的橙子放进箱子", "是的"), [1]),  # ripe: not the green one
        (("把个头最大的梨搁箱子里", "是的"), [3]),  # a size superlative is one
        (("把黄色的东西放到箱子里", "梨", "大的", "是的"), [3]),  # a member refines 东西
    ],
)
def test_ripe_superlative_and_refined_kind(
    session_zh: SessionFactory, stall: SemanticMap, lines: tuple[str, ...], moved: list[int]
) -> None:
    *_, done = talk(session_zh, *lines, scene=stall)
    assert done.act == "execute", done.text
    assert done.intention is not None and list(done.intention.objects) == moved
    assert done.intention.to == 5


def test_the_one_on_the_table_answers_which(session_zh: SessionFactory, stall: SemanticMap) -> None:
    first, r = talk(session_zh, "小梨在哪里？", "桌上的那个", scene=stall)
    assert first.act == "mismatch"
    assert r.act == "inform" and r.answer == {"objects": [4]}


@pytest.mark.parametrize(
    ("lines", "to"),
    [
        (("把那个大梨放进装着梨的箱子", "是的"), 5),
        (("把橙色的橙子放到箱子里", "是的"), 5),
    ],
)
def test_a_container_told_by_what_it_holds(
    session_zh: SessionFactory, stall: SemanticMap, lines: tuple[str, ...], to: int
) -> None:
    *_, done = talk(session_zh, *lines, scene=stall)
    assert done.intention is not None and done.intention.to == to


def test_what_a_container_holds_is_no_object(session_zh: SessionFactory) -> None:
    from sortbot.scene import parse_map

    two = parse_map(
        _STALL.replace(
            "</semantic_map>",
            '  <object id="7" name="basket" color="brown" shape="box" x="0.40" y="0.45" z="0.65"'
            ' size="0.26"/>\n</semantic_map>',
        )
    )
    s = session_zh(scene=two)
    p = s.language.parse("把青的橙子放到梨所在的那个里面", s.vocab)
    assert p.obj.name == "orange" and p.dest.holds == frozenset({"pear"})
    _, r = talk(session_zh, "把青的橙子放进去", "有梨的那个", scene=two)
    assert r.intention is not None and r.intention.to == 5


@pytest.mark.parametrize(
    ("lines", "moved"),
    [
        (("把红苹果放进盒子", "一个就够了", "最右边那个", "是的"), [3]),  # 就够了 is no noun
        (("把红苹果放进盒子", "左边两个", "是的"), [1, 2]),  # a counted place is things
        (("把最靠后的苹果放进盒子", "大的", "是的"), [5]),  # 最靠后: a superlative
    ],
)
def test_counts_and_superlatives_in_answers(
    session_zh: SessionFactory, rows: SemanticMap, lines: tuple[str, ...], moved: list[int]
) -> None:
    *_, done = talk(session_zh, *lines, scene=rows)
    assert done.act == "execute", done.text
    assert done.intention is not None and sorted(done.intention.objects) == moved


def test_no_such_container_then_another(session_zh: SessionFactory, rows: SemanticMap) -> None:
    replies = talk(session_zh, "把橙子放进碗里", "哦没有碗，那就放盒子里吧", scene=rows)
    assert replies[0].act == "mismatch" and "Des_name" in replies[0].slots
    r = replies[-1]
    assert r.act == "confirm", r.text  # 没有碗 is no object named 碗
    assert r.intention is not None and list(r.intention.objects) == [6] and r.intention.to == 9


def test_a_lone_place_with_that_one_answers_how_many(
    session_zh: SessionFactory, rows: SemanticMap
) -> None:
    asked, r = talk(session_zh, "把红苹果放进盒子", "右边那个", scene=rows)
    assert asked.slots[0] == "Obj_qty"  # (which one, or how many?)
    assert r.act == "confirm" and r.intention is not None and list(r.intention.objects) == [3]


def test_put_with_a_colour_only_is_where(session_zh: SessionFactory, rows: SemanticMap) -> None:
    asked, _, done = talk(session_zh, "把红苹果放进篮子里", "放绿色那个", "都要", scene=rows)
    assert "Obj_qty" in asked.slots or "Des_location" in asked.slots
    assert done.intention is not None and done.intention.to == 8
    assert sorted(done.intention.objects) == [1, 2, 3]
