"""merge_spec: what a new mention keeps of the old one (issue 9 §1, echo then replacement)."""

from __future__ import annotations

from sortbot.language.base import Mention
from sortbot.reasoning.desire import Change, merge_spec


def test_another_kind_drops_the_old_kinds_looks_and_every_word_of_place() -> None:
    # "the big red apple in the second row from the back, on the left? no apples? the pear then"
    old = Mention(
        name="apple",
        names=frozenset({"apple"}),
        color="red",
        size="big",
        location="left",
        row="back",
        row_rank=2,
    )
    changes: list[Change] = []
    merged = merge_spec(old, Mention(name="pear", names=frozenset({"pear"})), "Obj", changes)
    assert merged.name == "pear"
    assert (merged.color, merged.size, merged.location, merged.row, merged.row_rank) == (
        None,
        None,
        None,
        None,
        None,
    )
    assert [c.slot for c in changes] == ["Obj_name"]


def test_the_same_kind_keeps_what_was_said() -> None:
    old = Mention(name="apple", names=frozenset({"apple"}), color="red", row="back", row_rank=1)
    merged = merge_spec(old, Mention(size="small"), "Obj", [])
    assert (merged.name, merged.color, merged.size, merged.row, merged.row_rank) == (
        "apple",
        "red",
        "small",
        "back",
        1,
    )
