"""The paper's manipulator control node: control sequences to the arm, each at most once.

Every control sequence carries its intention's id and part. Before a sequence goes to the
arm, the node writes "started" for it in its journal (a JSON file, written atomically);
when the arm reports, it writes how it ended. A sequence already in the journal is refused
(a retransmission, a restarted planner, a replayed intention never moves an object twice);
one that was started but never ended (this node was killed mid-motion) is reported as
interrupted after the restart, not silently redone. While a sequence runs, the node watches
the planner's liveliness: lost, it stops the arm (which also holds by itself when this node
goes silent).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from sortbot.nodes import topics as T
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Liveliness, Node
from sortbot.scene.xml_io import write_text_atomic

log = logging.getLogger("sortbot.nodes")

PLANNER = "solution_parsing"
LEASE = 1.0  # s without the planner's heartbeat before the arm is stopped
ENDED = {"done", "failed", "interrupted"}


class ExecutedJournal:
    """Which control sequences were started and how they ended; persisted atomically."""

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self.entries: dict[str, str] = {}
        if path is not None and path.is_file():
            try:
                doc = json.loads(path.read_text(encoding="utf-8"))
            except (OSError, ValueError) as err:
                raise OSError(
                    f"{path}: the executed-intentions journal is unreadable ({err})"
                ) from None
            if isinstance(doc, dict):
                self.entries = {str(k): str(v) for k, v in doc.get("sequences", {}).items()}

    @staticmethod
    def key(intention_id: str, part: int) -> str:
        return f"{intention_id}/{part}"

    def mark(self, key: str, state: str) -> None:
        self.entries[key] = state
        if self.path is not None:
            doc = {"sequences": self.entries}
            write_text_atomic(self.path, json.dumps(doc, indent=1, sort_keys=True) + "\n")

    def unfinished(self) -> list[str]:
        return [k for k, v in self.entries.items() if v not in ENDED]


class ManipulatorControlNode(Node):
    name = "manipulator_control"

    def start(self) -> None:
        path = self.param("executed", None)
        self.journal = ExecutedJournal(Path(path) if path else None)
        self.planner = Liveliness(LEASE)
        self.current: str | None = None
        self.stop_sent = False
        self.pub_arm = self.publisher(T.ARM_SEQUENCE)
        self.pub_status = self.publisher(T.CONTROL_STATUS)
        self.pub_stop = self.publisher(T.ARM_STOP)
        self.watch(T.ALIVE, self.planner.heard)
        self.subscribe(T.CONTROL_SEQUENCE, self._sequence)
        self.subscribe(T.ARM_STATUS, self._arm)
        for key in self.journal.unfinished():  # killed mid-motion last time
            self.journal.mark(key, "interrupted")
            self._status(
                key, "interrupted", "restart", "the control node was restarted during this motion"
            )

    def _status(self, key: str, state: str, kind: str = "", text: str = "") -> None:
        intention_id, _, part = key.rpartition("/")
        self.pub_status.publish(
            rm.ArmStatus(std.Header.now("robot"), intention_id, int(part), 0, state, kind, text)
        )

    def _sequence(self, msg: rm.ControlSequence) -> None:
        key = ExecutedJournal.key(msg.intention_id, msg.part)
        if key in self.journal.entries:
            was = self.journal.entries[key]
            log.warning("control: refusing %s: already %s", key, was)
            self._status(key, "refused", "duplicate", f"already {was}")
            return
        if self.current is not None:
            self._status(key, "refused", "busy", f"the arm is running {self.current}")
            return
        self.journal.mark(key, "started")  # before the arm moves: at most once
        self.current, self.stop_sent = key, False
        self.pub_arm.publish(msg)

    def _arm(self, msg: rm.ArmStatus) -> None:
        key = ExecutedJournal.key(msg.intention_id, msg.part)
        if key != self.current or msg.state not in ENDED:
            return
        self.journal.mark(key, msg.state)
        self.current = None
        self.pub_status.publish(msg)

    def tick(self) -> None:
        if self.current is not None and not self.stop_sent and self.planner.lost(PLANNER):
            log.warning("control: the planner's liveliness is lost mid-motion: stopping the arm")
            self.stop_sent = True
            self.pub_stop.publish(std.Header.now(self.name))
