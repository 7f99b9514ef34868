"""The reasoning node sends a confirmed intention again until its outcome comes: on a lossy
link a reliable sample can stall, and the user would wait for ever (issue 13's lossy link)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from itertools import pairwise

import pytest

from sortbot import data_dir
from sortbot.nodes import topics as T
from sortbot.nodes.bus import LocalBus
from sortbot.nodes.convert import map_to_msg
from sortbot.nodes.graph import reasoning
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.scene.xml_io import read_map


class Clock:
    def __init__(self) -> None:
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now


@dataclass
class Rig:
    node: reasoning.ReasoningNode
    clock: Clock
    sent: list[rm.Intention] = field(default_factory=list)


@pytest.fixture
def rig(monkeypatch: pytest.MonkeyPatch) -> Rig:
    clock = Clock()
    monkeypatch.setattr(time, "monotonic", clock)  # no thread runs: the node is driven here
    bus = LocalBus()
    r = Rig(reasoning.ReasoningNode(bus, {"no_learn": True}), clock)
    bus.taps.append(lambda topic, msg: r.sent.append(msg) if topic is T.INTENTION else None)
    r.node.start()
    scene = read_map(data_dir() / "scenes" / "platform.xml")
    r.node._map(map_to_msg(scene, std.Header.now("robot"), look=1))
    return r


def _confirmed(n: reasoning.ReasoningNode) -> str:
    for line in ("Take two small green apples", "Put them into the right basket", "Yes"):
        n._utterance(std.String(line))
    assert n.awaited is not None, "no intention was confirmed"
    return n.awaited.id


def test_an_intention_without_outcome_is_sent_again_less_and_less_often(rig: Rig) -> None:
    waiting = _confirmed(rig.node)
    times = []
    for _ in range(400):  # 200 s in half-second ticks
        rig.clock.now += 0.5
        before = len(rig.sent)
        rig.node.tick()
        if len(rig.sent) > before:
            times.append(rig.clock.now)
    assert {m.id for m in rig.sent} == {waiting}  # always the same id: done once
    gaps = [b - a for a, b in pairwise(times)]
    assert len(times) >= 4 and gaps == sorted(gaps), times  # backs off
    assert max(gaps) <= reasoning.RESEND_MAX


def test_no_more_sends_once_the_outcome_is_told(rig: Rig) -> None:
    waiting = _confirmed(rig.node)
    rig.node._outcome(rm.Outcome(std.Header.now("robot"), waiting, "failed", text="test"))
    count = len(rig.sent)
    for _ in range(200):
        rig.clock.now += 0.5
        rig.node.tick()
    assert len(rig.sent) == count == 1
