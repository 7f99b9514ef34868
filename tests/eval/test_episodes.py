"""Episode files (contracts §3) and the simulated user's rules."""

from __future__ import annotations

import json
from pathlib import Path

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.eval.episodes import Expect, read_episodes
from sortbot.eval.user import answer_matches, play, satisfies
from sortbot.reasoning.intention import Intention

SCENE = str(data_dir() / "scenes" / "platform.xml")


def _line(**kw: object) -> str:
    base = {
        "id": "t-1",
        "lang": "en",
        "dataset": 1,
        "scene": SCENE,
        "say": "hi",
        "answers": {},
        "expect": {"act": "inform", "count": 2},
    }
    base.update(kw)
    return json.dumps(base)


def test_bad_lines_are_reported_with_their_number(tmp_path: Path) -> None:
    f = tmp_path / "e.jsonl"
    f.write_text(
        "\n".join(
            [
                _line(),
                "{not json",
                _line(dataset=7),
                _line(expect={"act": "sort", "count": 1}),
                "",
                _line(id="t-2", expect={"act": "sort", "count": 1, "from": [4], "to": 7}),
            ]
        ),
        encoding="utf-8",
    )
    good, bad = read_episodes(f)
    assert [e.id for e in good] == ["t-1", "t-2"]
    assert [(b.line, b.message.split(" ")[0]) for b in bad] == [
        (2, "malformed"),
        (3, "'dataset'"),
        (4, "a"),
    ]


def test_scoring_rules() -> None:
    it = Intention("sort", (4, 5), 7, ())
    assert satisfies(it, Expect("sort", 2, frozenset({4, 5}), 7))
    assert not satisfies(it, Expect("sort", 2, frozenset({4, 5}), 6))
    assert not satisfies(it, Expect("sort", 1, frozenset({4, 5}), 7))
    assert not satisfies(Intention("sort", (4, 4), 7, ()), Expect("sort", 2, frozenset({4, 5}), 7))
    assert answer_matches({"count": 2}, Expect("inform", 2))
    assert answer_matches({"objects": [2, 1]}, Expect("inform", objects=frozenset({1, 2})))
    assert not answer_matches({"objects": [1]}, Expect("inform", objects=frozenset({1, 2})))


class _Scripted:
    def __init__(self, replies: list[Reply]) -> None:
        self.replies = replies
        self.heard: list[str] = []

    def greet(self) -> Reply:
        return Reply("hello", "greet")

    def step(self, text: str) -> Reply:
        self.heard.append(text)
        return self.replies.pop(0)


def test_simulated_user_answers_the_first_slot_it_has(tmp_path: Path) -> None:
    f = tmp_path / "e.jsonl"
    f.write_text(
        _line(
            answers={"Des_location": "right", "Obj_qty": "two"},
            expect={"act": "sort", "count": 1, "from": [4], "to": 7},
        ),
        encoding="utf-8",
    )
    (ep,), _ = read_episodes(f)
    wrong, right = Intention("sort", (5,), 7, ()), Intention("sort", (4,), 7, ())
    robot = _Scripted(
        [
            Reply("?", "ask", ("Obj_name", "Obj_qty", "Des_location")),
            Reply("ok?", "confirm", (), wrong),
            Reply("ok?", "confirm", (), right),
            Reply("done", "execute", (), right),
        ]
    )
    result = play(ep, robot)
    assert result.correct and result.robot_turns == 4
    assert robot.heard == ["hi", "two", "no", "yes"]


def test_no_answer_for_the_slot_fails(tmp_path: Path) -> None:
    f = tmp_path / "e.jsonl"
    f.write_text(_line(), encoding="utf-8")
    (ep,), _ = read_episodes(f)
    result = play(ep, _Scripted([Reply("?", "ask", ("Obj_color",))]))
    assert not result.correct and "no answer" in result.reason
