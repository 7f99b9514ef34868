"""Retrieval's shortlist: with more cases than it fully scores, the index still finds the case a
full scan would, keeps to the topics asked for, and scores no more than ``SHORTLIST`` cases."""

from __future__ import annotations

import pytest

from sortbot.language.base import Language
from sortbot.language.registry import load_language
from sortbot.reasoning.cases import PICK_AND_PLACE
from sortbot.reasoning.learning import CaseBase
from sortbot.reasoning.retrieval import SENTENCE_WEIGHT, SHORTLIST, CaseIndex, state_similarity

FRUIT = ["lemon", "pear", "plum", "peach", "mango", "orange", "banana", "tomato"]
PLACES = ["box", "tray", "bin", "crate", "bowl"]


@pytest.fixture(scope="module")
def english() -> Language:
    return load_language("en")


@pytest.fixture(scope="module")
def grown(english: Language) -> CaseIndex:
    """The 15 basic cases and 40 learned ones about other fruit and containers."""
    cases = CaseBase.load(english)
    for i, (fruit, place) in enumerate((f, p) for f in FRUIT for p in PLACES):
        state = {"Obj_name": fruit, "Des_name": place, "Obj_qty": str(1 + i % 3)}
        cases.retain(
            "sort", f"move {1 + i % 3} {fruit}s into the {place}", state, PICK_AND_PLACE, {}
        )
    assert len(cases.index) > 2 * SHORTLIST
    return cases.index


def _full_scan(index: CaseIndex, english: Language, text: str, state: dict[str, str]) -> str:
    query = english.analyse(text)
    scored = [
        (
            SENTENCE_WEIGHT * english.sentence_similarity(query, sentence)
            + (1.0 - SENTENCE_WEIGHT) * state_similarity(state, case.initial_state),
            case.id,
        )
        for case, sentence in index.analysed
        if case.topic in ("ask", "sort")
    ]
    return min(scored, key=lambda s: (-s[0], s[1]))[1]


@pytest.mark.parametrize(
    ("text", "state"),
    [
        ("grab two small green apples", {"Obj_name": "apple", "Obj_qty": "2"}),
        ("move a plum into the crate", {"Obj_name": "plum", "Des_name": "crate", "Obj_qty": "1"}),
        ("how many red apples are on the table", {"interrogative": "how many"}),
        ("put three mangos in the bowl", {"Obj_name": "mango", "Des_name": "bowl"}),
    ],
)
def test_the_shortlist_keeps_the_best_case(
    grown: CaseIndex, english: Language, text: str, state: dict[str, str]
) -> None:
    ranked = grown.retrieve(english.analyse(text), state)
    assert 0 < len(ranked) <= SHORTLIST  # only the shortlist is fully scored
    assert ranked[0].case.id == _full_scan(grown, english, text, state)


def test_the_shortlist_keeps_to_the_topics(grown: CaseIndex, english: Language) -> None:
    sentence = english.analyse("move two pears into the tray")
    only_ask = grown.retrieve(sentence, {}, ("ask",))
    assert only_ask and all(r.case.topic == "ask" for r in only_ask)
    sort = grown.retrieve(sentence, {"Obj_name": "pear", "Des_name": "tray"}, ("sort",))
    assert all(r.case.topic == "sort" for r in sort)
    assert "pear" in sort[0].case.problem and "tray" in sort[0].case.problem


def test_a_small_index_scores_every_case_of_the_topic(english: Language) -> None:
    index = CaseBase.load(english).index
    assert len(index) <= SHORTLIST
    ranked = index.retrieve(english.analyse("grab an apple"), {}, ("sort",))
    assert {r.case.id for r in ranked} == {c.id for c in index.cases if c.topic == "sort"}
