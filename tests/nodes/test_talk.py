"""A user's line through the graph (``nodes.talk``): said again until the robot answers it."""

from __future__ import annotations

import queue
import time
from typing import Any

import pytest

from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.talk import say_line, wait_for

LINE = "put the apple in the basket"


class Said:
    """The ``speech_to_text`` publisher: the lines said, in order."""

    def __init__(self, discovered_after: int = 0) -> None:
        self.lines: list[str] = []
        self.looks = 0
        self.discovered_after = discovered_after  # looks before the robot's reader is matched

    def publish(self, msg: Any) -> None:
        self.lines.append(msg.data)

    def readers(self) -> int:
        self.looks += 1
        return int(self.looks > self.discovered_after)


def _replies(*replies: rm.Reply) -> Any:
    """The robot's replies, one a call, then none (as if the deadline passed)."""
    left = list(replies)
    return lambda deadline: left.pop(0) if left else None


@pytest.mark.parametrize(
    ("replies", "said", "answer"),
    [
        ([rm.Reply(heard=LINE, act="ask")], 1, 0),
        # a robot restarted before it heard the line: said again
        ([rm.Reply(event="resumed"), rm.Reply(heard=LINE, act="ask")], 2, 1),
        # an answer to another line is no answer to this one
        ([rm.Reply(heard="hello", act="ask"), rm.Reply(heard=LINE, act="inform")], 1, 1),
        # the table out of sight: said again once it is seen
        (
            [
                rm.Reply(heard=LINE, event="stale_map"),
                rm.Reply(event="greeting"),
                rm.Reply(event="map_back"),
                rm.Reply(heard=LINE, act="confirm"),
            ],
            2,
            3,
        ),
    ],
)
def test_a_line_is_said_until_the_robot_answers_it(
    replies: list[rm.Reply], said: int, answer: int
) -> None:
    out = Said()
    got = say_line(LINE, out, _replies(*replies), 1.0)
    assert out.lines == [LINE] * said
    assert got is not None and got.reply is replies[answer] and got.told


def test_an_execute_is_answered_with_its_outcome() -> None:
    execute = rm.Reply(heard=LINE, act="execute")
    told = say_line(LINE, Said(), _replies(execute, rm.Reply(event="outcome")), 1.0)
    assert told is not None and told.reply is execute and told.told
    untold = say_line(LINE, Said(), _replies(execute), 1.0)
    assert untold is not None and untold.reply is execute and not untold.told


@pytest.mark.parametrize(
    "replies",
    [(), (rm.Reply(heard="hello"),), (rm.Reply(heard=LINE, event="stale_map"),)],
)
def test_no_answer_is_none(replies: tuple[rm.Reply, ...]) -> None:
    assert say_line(LINE, Said(), _replies(*replies), 1.0) is None


def test_waiting_passes_over_other_events_until_the_deadline() -> None:
    greeting = rm.Reply(event="greeting")
    assert wait_for(_replies(rm.Reply(event="outcome"), greeting), ("greeting",), 1.0) is greeting
    inbox: queue.Queue[rm.Reply] = queue.Queue()

    def next_reply(deadline: float) -> rm.Reply | None:
        try:
            return inbox.get(timeout=max(deadline - time.monotonic(), 0.0))
        except queue.Empty:
            return None

    assert wait_for(next_reply, ("greeting",), 0.05) is None  # nothing came in time


def test_a_line_waits_until_the_robot_listens() -> None:
    """Published before discovery matched the robot's reader, a line on the volatile topic
    would reach no one: it is said once the reader is there, and never said to no one."""
    late = Said(discovered_after=3)
    got = say_line(LINE, late, _replies(rm.Reply(heard=LINE, act="ask")), 1.0)
    assert got is not None and late.lines == [LINE] and late.looks == 4
    deaf = Said(discovered_after=10**9)
    assert say_line(LINE, deaf, _replies(rm.Reply(heard=LINE, act="ask")), 0.2) is None
    assert deaf.lines == []
