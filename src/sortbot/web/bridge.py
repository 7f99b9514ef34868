"""The robot behind the console: a :class:`sortbot.robot.Robot` (the same loop as
``sortbot run``) whose events become the console's messages. The only module of the console
that knows the robot's API.

It runs in one worker thread (the simulator is not shared between threads); ``emit`` is called
from that thread and must be thread-safe (the console hands it to its event loop).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING

from sortbot.dialogue.reply import Reply
from sortbot.web.protocol import Emit, objects_message, outcome_message, reply_message
from sortbot.web.scene3d import arm_message, camera_message, cloud_message, table_message
from sortbot.web.voice import VoicedBridge, WebVoice

if TYPE_CHECKING:
    from sortbot.robot import Event, Robot

#: Wall-clock seconds between two arm poses sent while it moves (30 a second).
ARM_PERIOD = 1.0 / 30.0
#: Metres around the table top whose points the 3-D view still shows (a basket on its edge).
CLOUD_MARGIN = 0.10


class RobotBridge(VoicedBridge):
    """Drives one robot for the console: set up, greet, one turn at a time, events out."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self._emit: Emit = lambda _m: None
        self._seq = 0
        self._last_arm = 0.0
        self._unsubscribe: Callable[[], None] | None = None
        self._workspace: tuple[tuple[float, float], tuple[float, float]] | None = None
        self._table_top: float | None = None
        self.voice = WebVoice()  # opened with the robot; nothing until then
        self._speech = ThreadPoolExecutor(1, thread_name_prefix="sortbot-speech")

    def start(self, emit: Emit) -> None:
        """Build the world and look (seconds); every message a new page needs is emitted."""
        from sortbot.workcell.layout import WORKCELL

        self._emit = emit
        self._unsubscribe = self.robot.subscribe(self._on_event)
        robot, table = self.robot, WORKCELL.table
        (x0, x1), (y0, y1) = table.x_range, table.y_range
        m = CLOUD_MARGIN
        self._workspace, self._table_top = ((x0 - m, x1 + m), (y0 - m, y1 + m)), table.top
        robot.setup()
        model = robot.arm.model
        emit(table_message(table.centre[0], table.size, table.top, WORKCELL.arm.column))
        emit(arm_message(model, robot.arm.read_joints().positions))
        self._emit_objects()  # the first look came before the session existed
        self.voice = WebVoice.open(
            robot.language.code, robot.lexicon, robot.cases, robot.session.scene
        )
        robot.greet()

    def say(self, text: str) -> Reply:
        """One user turn: the reply, and when it executes, the action, its outcome, a new look
        (all told through the robot's events)."""
        return self.robot.turn(text).reply

    def stop(self) -> None:
        if self._unsubscribe is not None:
            self._unsubscribe()
        self._speech.shutdown(wait=True)
        self.robot.shutdown()

    # -- events -> messages ------------------------------------------------------------------
    def _on_event(self, event: Event) -> None:
        from sortbot.robot import Acted, FrameSeen, JointsMoved, MapMade, ReplyGiven, Waiting

        match event:
            case FrameSeen(frame=frame):
                self._emit(camera_message(frame.rgb))
                cloud = cloud_message(frame, workspace=self._workspace, table_top=self._table_top)
                self._emit(cloud)
            case MapMade(look=look):
                self._emit_objects()
                self.voice.update_scene(look.perceived)
            case ReplyGiven(reply=reply):
                self._seq += 1
                self._emit(reply_message(self._seq, reply, time.time()))
                if self.voice.speaks:  # synthesised beside the robot, which goes on meanwhile
                    self._speech.submit(self._speak, self._seq, reply.text)
            case JointsMoved(positions=q):
                now = time.monotonic()
                if now - self._last_arm >= ARM_PERIOD:
                    self._last_arm = now
                    self._emit(arm_message(self.robot.arm.model, q))
            case Acted(result=result):
                self._emit(
                    arm_message(self.robot.arm.model, self.robot.arm.read_joints().positions)
                )
                outcome = result.outcome
                self._emit(
                    outcome_message(
                        result.ok,
                        result.told,
                        result.problem,
                        outcome.placed if outcome else (),  # the world's ids
                        outcome.disturbed if outcome else (),
                    )
                )
            case Waiting(what=what):
                self._emit({"type": "waiting", "text": what})

    def _emit_objects(self) -> None:
        from sortbot.robot import RobotError

        try:
            belief = self.robot.session.belief
        except RobotError:  # the session comes after the first look: sent once it exists
            return
        self._emit({"type": "objects", "objects": objects_message(belief)})
