"""The paper's speech recognition and speech synthesis nodes.

Recognition publishes what the user says on ``speech_to_text``: typed lines from the terminal,
or the lines of a ``script`` file, one turn at a time as a person would say them (it waits for
the robot's answer to a line, and after an "execute" for the outcome; if the robot was
restarted before it answered, or could not see the table, it says the line again). Synthesis
speaks each ``text_to_speech`` line; without the speech extra it writes it on the terminal.
``transcript`` (recognition) writes every robot turn in the JSON of contracts §2.
"""

from __future__ import annotations

import json
import queue
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sortbot.nodes import topics as T
from sortbot.nodes.convert import reply_json
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Node
from sortbot.scene.xml_io import write_text_atomic

STOP_WORDS = {"quit", "exit", "bye", "再见", "退出"}
ANSWER_TIMEOUT = 120.0  # s a person waits for an answer before giving up


def _lines(script: str | None) -> Iterator[str]:
    if script is None:
        for line in sys.stdin:
            yield line.rstrip("\n")
        return
    yield from Path(script).read_text(encoding="utf-8", errors="replace").splitlines()


class SpeechRecognitionNode(Node):
    name = "speech_recognition"

    def start(self) -> None:
        self.replies: queue.Queue[rm.Reply] = queue.Queue()
        self.turns: list[dict[str, Any]] = []
        self.pub = self.publisher(T.SPEECH_TO_TEXT)
        self.watch(T.REPLY, self.replies.put)
        self.user = threading.Thread(target=self._converse, name="speech-user", daemon=True)
        self.user.start()

    def _next(self, deadline: float) -> rm.Reply | None:
        while not self.done.is_set():
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            try:
                reply = self.replies.get(timeout=min(left, 0.2))
            except queue.Empty:
                continue
            self.turns.append(reply_json(reply))
            return reply
        return None

    def _wait_for(self, *events: str) -> rm.Reply | None:
        deadline = time.monotonic() + ANSWER_TIMEOUT
        while (reply := self._next(deadline)) is not None:
            if reply.event in events:
                return reply
        return None

    def _converse(self) -> None:
        try:
            self._talk()
        except Exception as err:  # the user's side: say why it stopped
            self.finish(f"{type(err).__name__}: {err}")
            return
        self.finish(self.failed)

    def _talk(self) -> None:
        script = self.param("script", None)
        if self._wait_for("greeting", "resumed") is None:
            self.failed = "the robot never greeted"
            return
        for line in _lines(script):
            if line.strip().lower() in STOP_WORDS:
                break
            if not self._say(line):
                self.failed = f"no answer to {line!r}"
                return

    def _say(self, line: str) -> bool:
        """Say ``line`` until the robot has answered it (and, for an execute, told the outcome)."""
        self.pub.publish(std.String(line))
        deadline = time.monotonic() + ANSWER_TIMEOUT
        while (reply := self._next(deadline)) is not None:
            if reply.event == "resumed" and reply.heard != line:
                self.pub.publish(std.String(line))  # restarted before it heard this line
                continue
            if reply.heard != line:
                continue
            if reply.event == "stale_map":
                if self._wait_for("map_back") is None:
                    return False
                self.pub.publish(std.String(line))
                continue
            if reply.act == "execute":
                return self._wait_for("outcome") is not None
            return True
        return False

    def stop(self) -> None:
        out = self.param("transcript", None)
        if out:
            write_text_atomic(
                Path(out), json.dumps(self.turns, ensure_ascii=False, indent=1) + "\n"
            )


class SpeechSynthesisNode(Node):
    name = "speech_synthesis"

    def start(self) -> None:
        self.out = sys.stdout
        self.subscribe(T.TEXT_TO_SPEECH, self._speak)

    def _speak(self, msg: std.String) -> None:
        print(f"Robot: {msg.data}", file=self.out, flush=True)
