"""The liveliness watchdog judges a node lost only on evidence: others heard while it was
silent. A watcher that was itself starved does not stop the arm on its backlog."""

from __future__ import annotations

from sortbot.nodes.msgs import std
from sortbot.nodes.node import Liveliness


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def _beat(name: str) -> std.Header:
    return std.Header(std.Time(0, 0), name)


def test_a_silent_node_is_lost_while_others_beat() -> None:
    clock = Clock()
    live = Liveliness(1.0, clock)
    assert not live.lost("planner")  # never heard: not lost
    live.heard(_beat("planner"))
    for _ in range(6):  # the planner killed; the others beat every 0.2 s
        clock.now += 0.2
        live.heard(_beat("world"))
    assert live.lost("planner")
    assert not live.alive("planner")
    assert live.alive("world") and not live.lost("world")


def test_a_starved_watcher_does_not_judge_its_backlog() -> None:
    clock = Clock()
    live = Liveliness(1.0, clock)
    live.heard(_beat("control"))
    live.heard(_beat("planner"))
    clock.now += 1.5  # the watcher's process got no CPU for 1.5 s
    live.heard(_beat("planner"))  # the first of the backlog: the control's beats are behind it
    assert not live.lost("control")
    clock.now += 0.05
    live.heard(_beat("control"))
    assert live.alive("control")


def test_nothing_heard_at_all_is_no_verdict() -> None:
    clock = Clock()
    live = Liveliness(1.0, clock)
    live.heard(_beat("planner"))
    clock.now += 3.0  # the watcher's own tick, with no beat from anyone meanwhile
    assert not live.lost("planner")
    clock.now += 0.1  # beats flow again, none from the planner: lost a lease after that
    live.heard(_beat("world"))
    assert not live.lost("planner")
    for _ in range(6):
        clock.now += 0.2
        live.heard(_beat("world"))
    assert live.lost("planner")
