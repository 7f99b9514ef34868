"""Acceptance tests for issue 9 §2: exclusion, several commands, undo and memory; a
meaning-changing word not understood is said back and nothing is done."""

from __future__ import annotations

import pytest

from tests.dialogue.conftest import SessionFactory, talk


@pytest.mark.parametrize(
    ("factory", "lines", "moved"),
    [
        ("session_en", ("put all the apples except the big one into the left basket", "yes"),
         [2, 3, 4, 5]),
        ("session_en", ("put everything but the red ones in the right basket", "yes"), [4, 5]),
        ("session_en", ("put every apple except the green ones into the left basket", "yes"),
         [1, 2, 3]),
        ("session_zh", ("除了大的，其他苹果都放到左边的篮子里", "是的"), [2, 3, 4, 5]),
        ("session_zh", ("除了红的以外，其余的苹果都放到右边的篮子里", "是的"), [4, 5]),
    ],
)  # fmt: skip
def test_exclusion(
    request: pytest.FixtureRequest, factory: str, lines: tuple[str, ...], moved: list[int]
) -> None:
    replies = talk(request.getfixturevalue(factory), *lines)
    assert replies[0].act == "confirm"
    last = replies[-1]
    assert last.act == "execute" and last.intention is not None
    assert sorted(last.intention.objects) == moved


@pytest.mark.parametrize(
    ("factory", "first", "yes"),
    [
        ("session_en",
         "put the big red apple in the left basket and the two green apples in the right one",
         "yes"),
        ("session_en",
         "put the big red apple into the left basket, then put the green apples into the right basket",
         "yes"),
        ("session_zh", "把大红苹果放到左边的篮子里，再把两个青苹果放到右边的篮子里", "是的"),
    ],
)  # fmt: skip
def test_several_commands_confirmed_together_and_executed_in_order(
    request: pytest.FixtureRequest, factory: str, first: str, yes: str
) -> None:
    s = request.getfixturevalue(factory)()
    r = s.step(first)
    while r.act in ("ask", "mismatch"):  # a part that needs discussing is discussed first
        assert not r.intentions
        r = s.step("two" if factory == "session_en" else "两个")
    assert r.act == "confirm" and len(r.intentions) == 2
    assert "then" in r.to_json()
    done = s.step(yes)
    assert done.act == "execute"
    first_i, second_i = done.intentions
    assert first_i.objects == (1,) and first_i.to == 6
    assert sorted(second_i.objects) == [4, 5] and second_i.to == 7


def test_two_objects_into_one_destination_are_one_intention(session_en: SessionFactory) -> None:
    """Two tasks are discussed, but what goes into one container is one intention (§3)."""
    first, second, done = talk(
        session_en, "put the big apple and the small ones into the left basket", "two green ones",
        "yes",
    )  # fmt: skip
    assert first.act == "ask" and first.slots == ("Obj_qty",) and "apples" in first.text
    assert second.act == "confirm" and "first" in second.text
    assert [(sorted(i.objects), i.to) for i in second.intentions] == [([1, 4, 5], 6)]
    assert [(sorted(i.objects), i.to) for i in done.intentions] == [([1, 4, 5], 6)]


@pytest.mark.parametrize(
    ("factory", "line"),
    [
        ("session_zh", "把红的和绿的放到左边的篮子里"),
    ],
)
def test_conjunction_not_understood_acts_on_nothing(
    request: pytest.FixtureRequest, factory: str, line: str
) -> None:
    (r,) = talk(request.getfixturevalue(factory), line)
    assert r.act == "ask" and not r.intentions
    assert line[:10] in r.text  # says which part it did not understand


def test_one_command_with_two_verbs_is_one_command(session_en: SessionFactory) -> None:
    replies = talk(session_en, "grab two small green apples and put them into the right basket")
    assert replies[0].act == "confirm" and len(replies[0].intentions) == 1


@pytest.mark.parametrize(
    ("factory", "task", "yes", "did", "where", "undo"),
    [
        ("session_en", "put the big red apple into the left basket", "yes",
         "what did you just do?", "where did you put the big apple?", "put it back"),
        ("session_en", "put the two small green apples into the right basket", "yes",
         "what have you done?", "where have you put the green apples?", "undo that"),
        ("session_zh", "把大红苹果放到左边的篮子里", "是的", "你刚才做了什么？",
         "大红苹果放到哪里了？", "把它放回去"),
    ],
)  # fmt: skip
def test_memory_and_undo(
    request: pytest.FixtureRequest,
    factory: str,
    task: str,
    yes: str,
    did: str,
    where: str,
    undo: str,
) -> None:
    s = request.getfixturevalue(factory)()
    s.step(task)
    executed = s.step(yes)
    assert executed.act == "execute" and executed.intention is not None
    moved = sorted(executed.intention.objects)
    r = s.step(did)
    assert r.act == "inform" and r.answer == {"objects": list(executed.intention.objects)}
    r = s.step(where)
    assert r.act == "inform" and r.answer is not None and sorted(r.answer["objects"]) == moved
    r = s.step(undo)
    assert r.act == "confirm" and r.intention is not None
    back = r.intention
    assert back.act == "return" and sorted(back.objects) == moved
    assert back.to == executed.intention.to and len(back.back_to) == len(moved)
    assert back.to_json()["act"] == "return" and "back_to" in back.to_json()
    r = s.step(yes)
    assert r.act == "execute" and r.intention == back
    r = s.step(undo)  # nothing left to undo
    assert r.act == "inform" and r.intention is None


def test_undo_with_nothing_done(session_en: SessionFactory, session_zh: SessionFactory) -> None:
    for make, line in ((session_en, "put it back"), (session_zh, "把它放回去")):
        (r,) = talk(make, line)
        assert r.act == "inform" and r.intention is None
