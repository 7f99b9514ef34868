"""An answer to the robot, then a command of its own, in one reply (issue 9 §1 echo then
replacement, §2 several commands): "no grey one? then the blue one, and the bottles to the
basket" takes the blue mug for the part discussed and adds the bottles as a part of their
own, confirmed together, instead of folding the two into one request and losing the mug. A
place said of the object ("… the one on the table") or "put it in …" is no command of its own."""

from __future__ import annotations

import pytest

from sortbot.scene import SemanticMap, parse_map
from tests.dialogue.conftest import SessionFactory, moves, talk
from tests.dialogue.test_row_ranks_en import _SHELF, BASKET, TRAY


@pytest.fixture(scope="module")
def shelf() -> SemanticMap:
    return parse_map(_SHELF)


@pytest.mark.parametrize(
    ("say", "answer", "done"),
    [
        (
            "put the grey mug in the tray",
            "no grey one? then the blue one, and the green bottles to the basket",
            [({4}, {TRAY}), ({6, 9}, {BASKET})],
        ),
        (
            "Put the grey mug in the tray.",
            "no grey mug? ok the blue one then, and put the brown bottle in the basket",
            [({4}, {TRAY}), ({8}, {BASKET})],
        ),
        (
            "grey mug into the tray",
            "there's no grey mug? then the blue one, and the bottles go in the basket",
            [({4}, {TRAY}), ({6, 7, 8, 9}, {BASKET})],
        ),
        (
            "put the red mug in the box",
            "no box? the tray then, and the white bottle to the basket",
            [({2}, {TRAY}), ({7}, {BASKET})],
        ),
        (
            "put the mug in the tray",
            "the blue one, and the brown bottle goes in the basket",
            [({4}, {TRAY}), ({8}, {BASKET})],
        ),
    ],
)
def test_the_answer_and_a_new_part(
    session_en: SessionFactory,
    shelf: SemanticMap,
    say: str,
    answer: str,
    done: list[tuple[set[int], set[int]]],
) -> None:
    _, proposal, executed = talk(session_en, say, answer, "yes", scene=shelf)
    assert proposal.act == "confirm", proposal.text
    assert executed.act == "execute"
    assert [({*i.objects}, {i.to}) for i in executed.intentions] == done


def test_put_it_there_changes_the_part_discussed(
    session_en: SessionFactory, shelf: SemanticMap
) -> None:
    said = (
        "put the grey mug in the tray",
        "no grey one? then the blue one, and put it in the basket",
    )
    _, _, executed = talk(session_en, *said, "yes", scene=shelf)
    assert moves(executed) == ({4}, {BASKET})
