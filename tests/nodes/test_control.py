"""At-most-once execution and the safety stops of the manipulator control node."""

from __future__ import annotations

import json
import queue
import time
from pathlib import Path
from typing import Any

from sortbot.nodes import topics as T
from sortbot.nodes.bus import LocalBus
from sortbot.nodes.graph.control import ManipulatorControlNode
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Direct


def _tap(bus: LocalBus, *topics: Any) -> queue.Queue[tuple[str, Any]]:
    out: queue.Queue[tuple[str, Any]] = queue.Queue()

    def put(name: str) -> Any:
        return lambda m: out.put((name, m))

    for t in topics:
        bus.subscribe(t, Direct(), put(t.name))
    return out


def _next(q: queue.Queue[tuple[str, Any]], topic: str, timeout: float = 5.0) -> Any:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            name, msg = q.get(timeout=0.1)
        except queue.Empty:
            continue
        if name == topic:
            return msg
    raise AssertionError(f"nothing on {topic}")


def _sequence(intention: str, part: int = 0) -> rm.ControlSequence:
    return rm.ControlSequence(
        std.Header.now("robot"), intention, part, (rm.ControlStep("open", gripper="open"),)
    )


def test_a_sequence_runs_once_even_after_a_restart(tmp_path: Path) -> None:
    journal = tmp_path / "executed.json"
    bus = LocalBus()
    seen = _tap(bus, T.ARM_SEQUENCE, T.CONTROL_STATUS)
    send, arm = bus.publisher(T.CONTROL_SEQUENCE), bus.publisher(T.ARM_STATUS)
    with ManipulatorControlNode(bus, {"executed": str(journal)}):
        send.publish(_sequence("i-1"))
        assert _next(seen, T.ARM_SEQUENCE.name).intention_id == "i-1"
        assert json.loads(journal.read_text())["sequences"] == {"i-1/0": "started"}
        arm.publish(rm.ArmStatus(std.Header.now("robot"), "i-1", 0, 1, "done"))
        assert _next(seen, T.CONTROL_STATUS.name).state == "done"
        send.publish(_sequence("i-1"))  # a retransmission
        refused = _next(seen, T.CONTROL_STATUS.name)
        assert (refused.state, refused.kind) == ("refused", "duplicate")
    bus2 = LocalBus()
    seen2 = _tap(bus2, T.ARM_SEQUENCE, T.CONTROL_STATUS)
    with ManipulatorControlNode(bus2, {"executed": str(journal)}):
        bus2.publisher(T.CONTROL_SEQUENCE).publish(_sequence("i-1"))
        assert _next(seen2, T.CONTROL_STATUS.name).state == "refused"
        assert seen2.empty() or all(n != T.ARM_SEQUENCE.name for n, _ in list(seen2.queue))


def test_killed_mid_motion_is_reported_interrupted_not_redone(tmp_path: Path) -> None:
    journal = tmp_path / "executed.json"
    journal.write_text(json.dumps({"sequences": {"i-2/1": "started"}}))
    bus = LocalBus()
    seen = _tap(bus, T.ARM_SEQUENCE, T.CONTROL_STATUS)
    with ManipulatorControlNode(bus, {"executed": str(journal)}):
        status = _next(seen, T.CONTROL_STATUS.name)
        assert (status.intention_id, status.part, status.state) == ("i-2", 1, "interrupted")
        bus.publisher(T.CONTROL_SEQUENCE).publish(_sequence("i-2", 1))
        assert _next(seen, T.CONTROL_STATUS.name).state == "refused"
    assert json.loads(journal.read_text())["sequences"]["i-2/1"] == "interrupted"


def test_planner_lost_mid_motion_stops_the_arm(tmp_path: Path) -> None:
    bus = LocalBus()
    seen = _tap(bus, T.ARM_STOP)
    alive = bus.publisher(T.ALIVE)
    with ManipulatorControlNode(bus, {}) as node:
        node.planner.lease = 0.3
        alive.publish(std.Header.now("solution_parsing"))
        bus.publisher(T.CONTROL_SEQUENCE).publish(_sequence("i-3"))
        stop = _next(seen, T.ARM_STOP.name, timeout=5.0)  # no planner heartbeat since
        assert stop.frame_id == "manipulator_control"
