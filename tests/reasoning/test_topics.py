"""Topic trees: valid-state flags (eqs. 17-19) and guidance (eqs. 20-21)."""

from __future__ import annotations

from sortbot.reasoning.desire import Desire, ObjectSpec
from sortbot.reasoning.topics import ASKING, SORTING, Guidance, Leaf, TopicTree


def test_papers_incomplete_desire_needs_qty_then_destination() -> None:
    d = Desire(topic="sort", obj=ObjectSpec(name="apple", color="green", size="small"))
    assert SORTING.node_state(d) == (True, False, False, False)
    assert not SORTING.valid(d)
    assert SORTING.guidance(d) == Guidance("ask_qty", ("Obj_qty",))
    d2 = Desire(topic="sort", obj=d.obj, qty=2)
    assert SORTING.guidance(d2) == Guidance("ask_destination", ("Des_name", "Des_location"))
    d3 = Desire(topic="sort", obj=d.obj, qty=2, dest=ObjectSpec(name="basket"))
    assert SORTING.guidance(d3) == Guidance("ask_des_location", ("Des_location",))
    d4 = Desire(topic="sort", obj=d.obj, qty=2, dest=ObjectSpec(name="basket", location="right"))
    assert SORTING.valid(d4) and SORTING.guidance(d4) is None


def test_or_node_accepts_any_object_attribute() -> None:
    d = Desire(topic="sort", obj=ObjectSpec(color="red"), qty=1, dest_id=7)
    assert SORTING.valid(d)


def test_asking_tree() -> None:
    assert ASKING.guidance(Desire(topic="ask")) == Guidance("ask_question", ("interrogative",))
    assert ASKING.valid(Desire(topic="ask", interrogative="what"))
    assert not ASKING.valid(Desire(topic="ask", interrogative="where"))
    assert ASKING.valid(Desire(topic="ask", interrogative="where", obj=ObjectSpec(name="apple")))


def test_a_new_topic_is_one_more_tree() -> None:
    greet = TopicTree(
        "greet",  # type: ignore[arg-type]  # a topic the Topic literal does not know yet
        (Leaf("Obj_name", lambda d: d.obj.name is not None, lambda d: Guidance("x", ())),),
    )
    assert not greet.valid(Desire()) and greet.guidance(Desire()) == Guidance("x", ())
