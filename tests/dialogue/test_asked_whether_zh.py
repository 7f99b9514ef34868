"""还有没有苹果？, 仲有冇橙子？ (issue 9 §1, Cantonese-flavoured Putonghua): an adverb before a
yes-no question about things is no "still have" and "have not" (jieba's 还有 | 没有); it asks
whether there are any, as 有没有苹果？ does, and a request said after it (拎三个) is read. On the
rows scene (red apples 1-3, green apples 4 and 5, an orange 6; baskets 7 left and 8 right,
box 9)."""

from __future__ import annotations

import pytest

from sortbot import data_dir
from sortbot.scene import SemanticMap, read_map
from tests.dialogue.conftest import SessionFactory, talk


@pytest.fixture(scope="module")
def rows() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "rows.xml")


@pytest.mark.parametrize(
    ("say", "count"),
    [("还有没有苹果？", 5), ("仲有冇青苹果？", 2), ("还有冇橙子？", 1), ("也有没有红苹果？", 3)],
)
def test_an_adverb_before_a_yes_no_question_asks_it(
    session_zh: SessionFactory, rows: SemanticMap, say: str, count: int
) -> None:
    (r,) = talk(session_zh, say, scene=rows)
    assert r.act == "inform" and r.answer == {"count": count}, r.text


def test_a_request_after_it_is_read(session_zh: SessionFactory, rows: SemanticMap) -> None:
    r = talk(session_zh, "仲有冇红苹果？拎四个", scene=rows)[-1]
    assert r.act == "mismatch" and r.slots == ("Obj_qty",), r.text
