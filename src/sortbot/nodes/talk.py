"""A user's line through the node graph, as the terminal's speech node and the web console's
graph both say it: published on ``speech_to_text`` and said again until the robot answers it
(a robot restarted before it heard the line, or one that could not see the table, answers
nothing to it); an ``execute`` is answered once its outcome is told too."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from sortbot.nodes.bus import Publisher
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std

#: The next reply of the robot before a deadline (``time.monotonic()`` seconds), or None.
NextReply = Callable[[float], rm.Reply | None]


@dataclass(frozen=True)
class Answer:
    """The robot's reply to a line; ``told``: for an ``execute``, its outcome was told too."""

    reply: rm.Reply
    told: bool


def wait_for(next_reply: NextReply, events: tuple[str, ...], timeout: float) -> rm.Reply | None:
    """The first reply within ``timeout`` s that is about one of ``events`` ("greeting",
    "map_back", "outcome"), the others passed over; None when none comes."""
    deadline = time.monotonic() + timeout
    while (reply := next_reply(deadline)) is not None:
        if reply.event in events:
            return reply
    return None


#: s between looks at whether the robot's ear has been discovered yet
HEARD_POLL = 0.05


def heard_by_someone(say: Publisher, deadline: float) -> bool:
    """Wait until a message on ``say`` reaches a reader (``time.monotonic()`` deadline).
    ``speech_to_text`` is volatile: a line published before discovery has matched the
    reasoning node's reader reaches no one and is never retransmitted. The robot's greeting
    comes on a transient-local topic, so it can arrive before that match is made (one lossy
    link is enough to delay it)."""
    while say.readers() == 0:
        if time.monotonic() >= deadline:
            return False
        time.sleep(HEARD_POLL)
    return True


def say_line(line: str, say: Publisher, next_reply: NextReply, timeout: float) -> Answer | None:
    """Say ``line`` until the robot answers it, each wait at most ``timeout`` s; None when it
    never does (nor sees the table again after it could not, nor listens at all)."""
    deadline = time.monotonic() + timeout
    if not heard_by_someone(say, deadline):
        return None
    say.publish(std.String(line))
    while (reply := next_reply(deadline)) is not None:
        if reply.event == "resumed" and reply.heard != line:
            say.publish(std.String(line))  # restarted before it heard this line
            continue
        if reply.heard != line:
            continue
        if reply.event == "stale_map":
            if wait_for(next_reply, ("map_back",), timeout) is None:
                return None
            say.publish(std.String(line))
            continue
        if reply.act == "execute":
            return Answer(reply, wait_for(next_reply, ("outcome",), timeout) is not None)
        return Answer(reply, True)
    return None
