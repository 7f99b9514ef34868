"""The console's websocket messages: what a page may send (parsed and checked here) and what the
server sends (built here from the robot's values). JSON text frames, one object each, with a
``type``. Pure functions: the server and the tests share them.

Page -> server: ``{"type": "say", "text": "..."}``, or a binary message: one spoken turn as
16 kHz mono PCM16 (only when the console offers speech).
Server -> page: ``hello``, ``world``, ``scene``, ``camera``, ``arm``, ``turn``, ``reply``,
``outcome``, ``status``, ``refused`` (see :func:`refused`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

from sortbot.dialogue.reply import Reply
from sortbot.reasoning.belief import Belief
from sortbot.web.security import MAX_MESSAGE_BYTES, MAX_TEXT_BYTES, MAX_TURN_CHARS
from sortbot.web.voice import MAX_SECONDS, RATE, audio_ok

#: Why a page's message or turn was not taken; each has a sentence in the console phrasebook.
RefusalKind = Literal[
    "malformed",  # not a JSON object with a known type and the fields it needs
    "too_long",  # over the message or turn size limit
    "rate",  # too many messages in a short time
    "starting",  # the robot has not finished starting
    "busy",  # the robot is still carrying out a turn
    "floor",  # the robot is in a discussion with another browser
    "empty",  # nothing to say
    "no_voice",  # audio sent to a console without a recogniser
    "not_heard",  # the recogniser could not make out the words
]

Message = dict[str, Any]
#: Sends one message to every page (thread-safe: the console hands it to its event loop).
Emit = Callable[[Message], None]


@dataclass(frozen=True)
class Say:
    """A user's turn typed in the page."""

    text: str


@dataclass(frozen=True)
class Hear:
    """A user's spoken turn: 16 kHz mono PCM16 from the page's microphone."""

    pcm16: bytes


class Refusal(Exception):
    """A page's message is refused; ``kind`` names why."""

    def __init__(self, kind: RefusalKind) -> None:
        super().__init__(kind)
        self.kind: RefusalKind = kind


def parse_client(raw: str | bytes) -> Say | Hear:
    """One page message to a value, or :class:`Refusal`.

    >>> parse_client('{"type": "say", "text": " put the apple away "}')
    Say(text='put the apple away')
    >>> parse_client('{"type": "say"}')
    Traceback (most recent call last):
    ...
    sortbot.web.protocol.Refusal: malformed
    """
    if isinstance(raw, bytes):
        if len(raw) > MAX_MESSAGE_BYTES or len(raw) > 2 * RATE * MAX_SECONDS:
            raise Refusal("too_long")
        if not audio_ok(raw):
            raise Refusal("malformed")
        return Hear(raw)
    if len(raw.encode("utf-8", errors="replace")) > MAX_TEXT_BYTES:
        raise Refusal("too_long")
    try:
        doc = json.loads(raw)
    except (ValueError, RecursionError):
        raise Refusal("malformed") from None
    if not isinstance(doc, dict) or doc.get("type") != "say":
        raise Refusal("malformed")
    text = doc.get("text")
    if not isinstance(text, str):
        raise Refusal("malformed")
    text = " ".join(text.split())  # no control characters or line breaks inside a turn
    if not text:
        raise Refusal("empty")
    if len(text) > MAX_TURN_CHARS:
        raise Refusal("too_long")
    return Say(text)


def refused(kind: RefusalKind, reason: str) -> Message:
    return {"type": "refused", "kind": kind, "reason": reason}


def turn_message(seq: int, client: str, text: str, spoken: bool = False) -> Message:
    return {"type": "turn", "seq": seq, "from": client, "text": text, "spoken": spoken}


def reply_message(seq: int, reply: Reply, produced_at: float) -> Message:
    """Contracts §2's reply plus its reasoning trace (what ``chat --explain`` prints)."""
    e = reply.explanation
    trace = {
        "case": e.case_id,
        "similarity": e.similarity,
        "topic": e.topic,
        "filled": [[k, v] for k, v in e.filled],
        "map_match": e.map_match,
        "missing": list(e.missing),
        "notes": list(e.notes),
    }
    return {
        "type": "reply",
        "seq": seq,
        "reply": reply.to_json(),
        "trace": trace,
        "t": round(produced_at * 1000.0, 1),  # ms since the epoch: the page measures delay
    }


def objects_message(belief: Belief) -> list[Message]:
    """The semantic map as the robot believes it: one row per object, containers flagged."""
    rows = []
    for t in belief.things:
        rows.append(
            {
                "id": t.id,
                "name": t.label or t.name,
                "color": t.color,
                "size_class": t.size_class,
                "size": round(t.size, 4),
                "xyz": [round(v, 4) for v in t.xyz],
                "container": t.container,
                "in": t.inside,
            }
        )
    return rows


def outcome_message(
    ok: bool, told: str, problem: str | None, placed: Sequence[int], disturbed: Sequence[int]
) -> Message:
    """What the world says an action did: the robot's words and the world's ids."""
    return {
        "type": "outcome",
        "ok": ok,
        "text": told,
        "problem": problem,
        "placed": list(placed),
        "disturbed": list(disturbed),
    }


def status_message(
    started: bool, busy: bool, floor: str | None, viewers: int, voice: dict[str, bool]
) -> Message:
    return {
        "type": "status",
        "started": started,
        "busy": busy,
        "floor": floor,
        "viewers": viewers,
        "voice": voice,
    }
