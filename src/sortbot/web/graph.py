"""The robot behind the console as the node graph (``sortbot serve --launch``): the page is the
user's side of the graph, in place of the speech recognition node. A turn typed in a browser
goes out on ``speech_to_text``; the replies, the maps, the camera frames, the arm's joints and
the outcomes come back from the topics, so the page shows the same robot whether it runs in one
process or as processes on several hosts.

:class:`GraphBridge` can start the graph itself (every node but ``speech_recognition``, under
the launch supervisor: a node that dies is restarted) or join one launched elsewhere.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from sortbot.dialogue.reply import Reply
from sortbot.nodes import topics as T
from sortbot.nodes.bus import Bus
from sortbot.nodes.config import LaunchConfig
from sortbot.nodes.convert import msg_to_reply
from sortbot.nodes.launch import FINISHER, Supervisor
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Direct
from sortbot.nodes.talk import say_line, wait_for
from sortbot.web.errors import WebError
from sortbot.web.protocol import Emit, Message, objects_message, outcome_message, reply_message
from sortbot.web.voice import VoicedBridge, WebVoice

#: Seconds the graph may take to greet (processes start, the first look is perceived).
START_TIMEOUT = 300.0
#: Seconds a turn waits for its answer, and an execution for its outcome.
ANSWER_TIMEOUT = 300.0
CLOUD_MARGIN = 0.10  # m around the table whose points the 3-D view still shows


def without_user_side(config: LaunchConfig) -> LaunchConfig:
    """The graph with the page as its user's side: no speech recognition node."""
    return LaunchConfig(tuple(n for n in config.nodes if n.name != FINISHER), config.discovery)


class GraphBridge(VoicedBridge):
    """Drives the node graph for the console: one turn at a time, the topics out as messages.

    ``launch``: start the graph's processes (else join a running graph); ``bus``: the bus to
    join (default: DDS with the configuration's discovery)."""

    def __init__(
        self, config: LaunchConfig, lang: str, launch: bool = True, bus: Bus | None = None
    ) -> None:
        self.config = without_user_side(config)
        self.lang = lang
        self.launch = launch
        self.bus = bus
        self._own_bus = bus is None
        self._emit: Emit = lambda _m: None
        self._replies: queue.Queue[rm.Reply] = queue.Queue()
        self._seq = 0
        self._lock = threading.Lock()
        self._frame: dict[str, Any] = {}
        self._outcome: rm.Outcome | None = None
        self._sup: Supervisor | None = None
        self._stop = threading.Event()
        self._poller: threading.Thread | None = None
        self._lexicon: Any = None
        self._cases: Any = None
        self._arm: Any = None
        self._workspace: tuple[tuple[float, float], tuple[float, float]] | None = None
        self._table_top: float | None = None
        self.voice = WebVoice()
        self._voice_opened = False
        self._voice_lock = threading.Lock()
        self._speech = ThreadPoolExecutor(1, thread_name_prefix="sortbot-speech")

    # -- the console's robot protocol --------------------------------------------------------
    def start(self, emit: Emit) -> None:
        """Start (or join) the graph; returns once the robot has greeted."""
        from sortbot.language.lexicon import Lexicon
        from sortbot.language.registry import load_language
        from sortbot.planning.arm import xarm6
        from sortbot.reasoning.learning import CaseBase
        from sortbot.web.scene3d import arm_message, table_message
        from sortbot.workcell.layout import WORKCELL

        self._emit = emit
        self._lexicon = Lexicon.load()
        self._cases = CaseBase.load(load_language(self.lang, self._lexicon))
        self._arm = xarm6()
        table = WORKCELL.table
        (x0, x1), (y0, y1) = table.x_range, table.y_range
        m = CLOUD_MARGIN
        self._workspace, self._table_top = ((x0 - m, x1 + m), (y0 - m, y1 + m)), table.top
        if self.bus is None:
            from sortbot.nodes.dds import DdsBus

            self.bus = DdsBus(self.config.discovery)
        bus = self.bus
        self._say = bus.publisher(T.SPEECH_TO_TEXT)
        bus.subscribe(T.REPLY, Direct(), self._on_reply)
        bus.subscribe(T.SEMANTIC_MAP, Direct(), self._on_map)
        bus.subscribe(T.OUTCOME, Direct(), self._on_outcome)
        bus.subscribe(T.JOINT_STATES, Direct(), self._on_joints)
        for topic in (T.COLOR, T.DEPTH, T.CAMERA_INFO, T.MOUNT):
            bus.subscribe(topic, Direct(), self._on_frame_part(topic.name))
        emit(table_message(table.centre[0], table.size, table.top, WORKCELL.arm.column))
        emit(arm_message(self._arm, (0.0,) * len(self._arm.joint_names)))
        if self.launch:
            self._sup = sup = Supervisor(self.config, start_method="fork")
            sup.start()
            self._poller = threading.Thread(
                target=self._supervise, args=(sup,), daemon=True, name="graph"
            )
            self._poller.start()
        if wait_for(self._next, ("greeting", "resumed"), START_TIMEOUT) is None:
            raise WebError(f"the node graph did not greet within {START_TIMEOUT:.0f} s", "graph")

    def say(self, text: str) -> Reply:
        """One user turn through the graph: its answer, and for an execution the outcome told
        (the line is said again if the robot was restarted before hearing it, or could not
        see the table)."""
        answer = say_line(text, self._say, self._next, ANSWER_TIMEOUT)
        if answer is None:
            raise WebError(f"the node graph did not answer {text!r}", "graph")
        return msg_to_reply(answer.reply)

    def stop(self) -> None:
        self._stop.set()
        if self._poller is not None:
            self._poller.join(timeout=5)
        if self._sup is not None:
            self._sup.stop()
        if self._own_bus and self.bus is not None:
            self.bus.close()
        self._speech.shutdown(wait=True)

    # -- the topics -> messages (on the bus's thread) ----------------------------------------
    def _supervise(self, sup: Supervisor) -> None:
        while not self._stop.wait(0.1):
            sup.poll()  # restarts a node that died (and says so)

    def _next(self, deadline: float) -> rm.Reply | None:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        try:
            return self._replies.get(timeout=left)
        except queue.Empty:
            return None

    def _on_reply(self, msg: rm.Reply) -> None:
        with self._lock:
            self._seq += 1
            seq = self._seq
        reply = msg_to_reply(msg)
        self._emit(reply_message(seq, reply, time.time()))
        if self.voice.listener is not None:  # the next turn is heard as an answer to this
            self.voice.listener.expect(reply)
        if self.voice.speaks:  # synthesised beside the graph, which goes on meanwhile
            self._speech.submit(self._speak, seq, msg.text)
        if msg.event == "outcome":
            self._emit(self._outcome_message(msg.text))
        self._replies.put(msg)

    def _outcome_message(self, told: str) -> Message:
        o = self._outcome
        ok = o is not None and o.status == "done"
        return outcome_message(
            ok,
            told,
            None if ok or o is None else o.status,
            [x.object_id for x in o.objects if x.placed] if o else [],
            list(o.disturbed) if o else [],
        )

    def _on_outcome(self, msg: rm.Outcome) -> None:
        self._outcome = msg

    def _on_map(self, msg: rm.SemanticMap) -> None:
        from sortbot.nodes.convert import msg_to_map
        from sortbot.reasoning.belief import build_belief

        scene = msg_to_map(msg)
        belief = build_belief(scene, self._lexicon, self._cases.destination_names(self._lexicon))
        self._emit({"type": "objects", "objects": objects_message(belief)})
        with self._voice_lock:
            if self._voice_opened:
                self.voice.update_scene(scene)
            else:  # the recogniser's words are the scene's: opened on the first map
                self.voice = WebVoice.open(self.lang, self._lexicon, self._cases, scene)
                self._voice_opened = True

    def _on_joints(self, msg: std.JointState) -> None:
        from sortbot.web.scene3d import arm_message

        self._emit(arm_message(self._arm, tuple(msg.position)))

    def _on_frame_part(self, name: str) -> Callable[[Any], None]:
        def take(msg: Any) -> None:
            with self._lock:
                self._frame[name] = msg
                parts = dict(self._frame)
            color, depth = parts.get(T.COLOR.name), parts.get(T.DEPTH.name)
            info = parts.get(T.CAMERA_INFO.name)
            if color is None or depth is None or info is None:
                return
            if color.header.stamp != depth.header.stamp or name not in (T.COLOR.name, T.DEPTH.name):
                return  # the pair of one exposure is not complete yet
            with self._lock:
                self._frame.pop(T.COLOR.name, None)
                self._frame.pop(T.DEPTH.name, None)
            self._show_frame(color, depth, info, parts.get(T.MOUNT.name))

        return take

    def _show_frame(self, color: Any, depth: Any, info: Any, mount: Any) -> None:
        from sortbot.nodes.convert import msg_to_mount, msgs_to_frame
        from sortbot.web.scene3d import camera_message, cloud_message

        frame = msgs_to_frame(color, depth, info, msg_to_mount(mount) if mount else None)
        self._emit(camera_message(frame.rgb))
        self._emit(cloud_message(frame, workspace=self._workspace, table_top=self._table_top))
