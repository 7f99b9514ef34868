"""The paper's example dialogue (Section IV-F), turn by turn, in English and in Chinese."""

from __future__ import annotations

from sortbot.dialogue.session import Session
from tests.dialogue.conftest import SessionFactory


def _turn(s: Session, text: str, act: str, slots: tuple[str, ...] = ()) -> dict[str, object]:
    reply = s.step(text)
    assert reply.act == act, (text, reply)
    if slots:
        assert reply.slots[: len(slots)] == slots, (text, reply)
    return reply.to_json()


def test_papers_dialogue_in_english(session_en: SessionFactory) -> None:
    s = session_en()
    assert s.greet().text == "I am Wuster, what can I do for you?"
    r = _turn(s, "What is that on the production line?", "inform")
    assert r["answer"] == {"objects": [1, 2, 3, 4, 5]}
    assert r["text"] == (
        "There is a big red apple, two small red apples, and two small green apples "
        "on the platform."
    )
    r = _turn(s, "I want small green apples", "ask", ("Obj_qty",))
    assert r["text"] == "How many small green apples do you want to grab?"
    r = _turn(s, "Grab three", "mismatch", ("Obj_qty",))
    assert str(r["text"]).startswith("There are not enough small green apples in the scene")
    r = _turn(s, "How many small green apples in the scene?", "inform")
    assert r["answer"] == {"count": 2}
    assert r["text"] == "There are two small green apples."
    r = _turn(s, "Take two small green apples", "ask", ("Des_name", "Des_location"))
    assert r["text"] == "Okay, where are you going to put them?"
    r = _turn(s, "Put them into the right basket", "confirm")
    assert r["text"] == (
        "Okay, grab two small green apples and put them into the right basket, correct?"
    )
    intention = r["intention"]
    assert isinstance(intention, dict)
    assert sorted(intention["objects"]) == [4, 5] and intention["to"] == 7
    r = _turn(s, "Yes.", "execute")
    assert str(r["text"]).startswith("Okay")
    assert r["intention"] == intention


def test_papers_dialogue_in_chinese(session_zh: SessionFactory) -> None:
    s = session_zh()
    assert s.greet().act == "greet"
    r = _turn(s, "生产线上是什么？", "inform")
    assert r["answer"] == {"objects": [1, 2, 3, 4, 5]}
    assert "一个大红苹果" in str(r["text"]) and "两个小绿苹果" in str(r["text"])
    r = _turn(s, "我要小的青苹果", "ask", ("Obj_qty",))
    assert "几个" in str(r["text"])
    _turn(s, "拿三个", "mismatch", ("Obj_qty",))
    r = _turn(s, "平台上有几个小青苹果？", "inform")
    assert r["answer"] == {"count": 2}
    _turn(s, "拿两个小青苹果", "ask", ("Des_name", "Des_location"))
    r = _turn(s, "把它们放到右边的篮子里", "confirm")
    intention = r["intention"]
    assert isinstance(intention, dict)
    assert sorted(intention["objects"]) == [4, 5] and intention["to"] == 7
    assert "右边的篮子" in str(r["text"])
    r = _turn(s, "是的", "execute")
    assert r["intention"] == intention


def test_solution_is_the_papers_action_sequence(session_en: SessionFactory) -> None:
    s = session_en()
    r = s.step("grab two small green apples and put them into the right basket")
    assert r.act == "confirm" and r.intention is not None
    ops = [a.op for a in r.intention.solution]
    per_object = ["move", "open", "move", "close", "move", "move", "open", "home"]
    assert ops == per_object * 2
    first = r.intention.solution[0].xyz
    apple = s.belief.get(r.intention.objects[0]).xyz
    assert first[2] == round(apple[2] + 0.1, 6) and first[:2] == apple[:2]
    assert r.intention.solution[2].xyz == apple
    assert r.intention.solution[-1].xyz == s.cases.home
