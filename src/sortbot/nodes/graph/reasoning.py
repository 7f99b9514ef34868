"""The paper's human-robot-environment interactive reasoning node.

It subscribes the speech-to-text topic and the semantic map, answers on the text-to-speech
topic (and ``reply``, contracts §2 as a message), and publishes each confirmed intention with
a fresh id on ``intention``. When the outcome comes back it says what happened (checked in
the world), learns the case only if it succeeded, and asks for a new look.

What it keeps across a crash (``state`` file, written atomically): the utterances since the
last finished task and the intention it is waiting for. Restarted, it replays them through a
fresh session on the newest map, so the conversation resumes where it was; an outcome that
arrives for the waiting intention is told as usual. It also says when its view of the table
goes stale (no map for ``stale_after`` s) and when it is back.
"""

from __future__ import annotations

import json
import logging
import time
import uuid
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, cast

from sortbot.dialogue.reply import Reply
from sortbot.nodes import topics as T
from sortbot.nodes.convert import intention_to_msg, msg_to_map, reply_to_msg
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Node
from sortbot.scene.xml_io import write_text_atomic

log = logging.getLogger("sortbot.nodes")

ASK_AGAIN = 2.0  # s before asking again for a look while no map has come; doubles each time
RESEND = 5.0  # s before a waiting intention is sent again; doubles each time, to RESEND_MAX
RESEND_MAX = 40.0  # (a lossy link can stall a reliable sample for minutes; the same id is
# carried out once: solution parsing drops an intention it has seen)
ASK_AGAIN_MAX = 8.0  # (a graph still starting perceives slowly: each look it asks costs a
# render, a fused cloud and a recognition, which only slows the first map further)


@dataclass(frozen=True)
class Awaited:
    """The confirmed intention whose outcome the node waits for."""

    id: str
    to: int | None  # its destination
    #: the message as last sent, to send again at ``resend_at``; None after a restart (the
    #: intention was sent before the crash, and solution parsing has it or not)
    sent: rm.Intention | None = None
    resend_at: float = 0.0
    resend_after: float = RESEND


class ReasoningNode(Node):
    name = "interactive_reasoning"

    def start(self) -> None:
        from sortbot.language.lexicon import Lexicon
        from sortbot.language.registry import load_language
        from sortbot.reasoning.cases import default_learned_path
        from sortbot.reasoning.learning import CaseBase

        lang = str(self.param("lang", "en"))
        self.lexicon = Lexicon.load()
        self.language = load_language(lang, self.lexicon)
        learned = self.param("learned", None)
        learned_path = (
            None
            if self.param("no_learn", False)
            else Path(learned)
            if learned
            else default_learned_path(lang)
        )
        self.cases = CaseBase.load(self.language, learned_path=learned_path)
        self.state_path = Path(self.param("state")) if self.param("state", None) else None
        self.stale_after = float(self.param("stale_after", 0.0))
        self.session: Any = None
        self.map_msg: rm.SemanticMap | None = None  # the map the session reasons on
        self.newest: rm.SemanticMap | None = None
        self.last_map = 0.0
        self.ask_again = ASK_AGAIN
        self.stale_said = False
        self.heard: list[str] = []  # utterances since the last finished task
        self.awaited: Awaited | None = None
        self.told: set[str] = set()
        self.journal = self._load_journal()
        self.pub_tts = self.publisher(T.TEXT_TO_SPEECH)
        self.pub_reply = self.publisher(T.REPLY)
        self.pub_intention = self.publisher(T.INTENTION)
        self.pub_look = self.publisher(T.LOOK_REQUEST)
        self.subscribe(T.SEMANTIC_MAP, self._map)
        self.subscribe(T.SPEECH_TO_TEXT, self._utterance)
        self.subscribe(T.OUTCOME, self._outcome)

    # -- persistence -------------------------------------------------------------------------
    def _load_journal(self) -> dict[str, Any]:
        if self.state_path is None or not self.state_path.is_file():
            return {}
        try:
            doc = json.loads(self.state_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            log.warning("reasoning: ignoring unreadable state %s: %s", self.state_path, err)
            return {}
        return doc if isinstance(doc, dict) else {}

    def _save(self) -> None:
        if self.state_path is None:
            return
        doc = {
            "heard": self.heard,
            "waiting": self.awaited.id if self.awaited else None,
            "to": self.awaited.to if self.awaited else None,
            "told": sorted(self.told)[-50:],
        }
        write_text_atomic(self.state_path, json.dumps(doc, ensure_ascii=False) + "\n")

    # -- saying ------------------------------------------------------------------------------
    def say(
        self, reply: Reply, intention: rm.Intention | None = None, heard: str = "", event: str = ""
    ) -> None:
        self.pub_reply.publish(
            reply_to_msg(reply, std.Header.now("robot"), intention, heard, event)
        )
        self.pub_tts.publish(std.String(reply.text))

    def tell(self, text: str, event: str, act: str = "inform", heard: str = "") -> None:
        self.say(Reply(text, act), None, heard, event)  # type: ignore[arg-type]

    # -- the map -----------------------------------------------------------------------------
    def _map(self, msg: rm.SemanticMap) -> None:
        self.newest = msg
        self.last_map = time.monotonic()
        if self.stale_said:
            self.stale_said = False
            if self.session is not None:
                self.tell(self.session.book.say("node_map_back"), "map_back")
        if self.session is None:
            self._begin(msg)
        elif self.awaited is None and self.map_msg is not None and self._after_outcome:
            self._after_outcome = False
            self.map_msg = msg
            self.session.update_scene(msg_to_map(msg))

    _after_outcome = False

    def _begin(self, msg: rm.SemanticMap) -> None:
        from sortbot.dialogue.session import Session

        self.map_msg = msg
        self.session = Session(
            msg_to_map(msg),
            self.language,
            self.cases,
            lexicon=self.lexicon,
            retain_after_execution=True,
        )
        book = self.session.book
        heard = [str(h) for h in self.journal.get("heard", [])]
        self.told = {str(t) for t in self.journal.get("told", [])}
        waiting = self.journal.get("waiting")
        if not self.journal:
            self.say(self.session.greet(), event="greeting")
            return
        last = None
        for line in heard:  # replayed quietly: it was said and answered before the crash
            last = self.session.step(line)
        self.heard = heard
        to = self.journal.get("to")
        if isinstance(waiting, str):
            self.awaited = Awaited(waiting, to if isinstance(to, int) else None)
        text = last.text if last is not None else self.session.greet().text
        act = last.act if last is not None else "greet"
        self.tell(book.say("node_resumed", last=text), "resumed", act, heard[-1] if heard else "")
        self._save()

    def tick(self) -> None:
        awaited = self.awaited
        if awaited and awaited.sent is not None and time.monotonic() >= awaited.resend_at:
            log.debug("reasoning: no outcome for %s yet: sent again", awaited.id)
            self._send(awaited.sent, 2.0 * awaited.resend_after)
        if self.session is None:  # nothing seen yet: ask the camera again now and then
            if time.monotonic() - self.last_map > self.ask_again:
                if self.last_map > 0.0:
                    self.ask_again = min(ASK_AGAIN_MAX, self.ask_again * 2.0)
                self.last_map = time.monotonic()
                self.pub_look.publish(std.Header.now(self.name))
            return
        if self.stale_after <= 0.0 or self.stale_said or self.awaited is not None:
            return  # while the arm acts the camera waits; the look after it is asked for
        age = time.monotonic() - self.last_map
        if age > self.stale_after:
            self.stale_said = True
            self.tell(self.session.book.say("node_stale_map", seconds=round(age)), "stale_map")
            self.pub_look.publish(std.Header.now(self.name))

    # -- turns -------------------------------------------------------------------------------
    def _utterance(self, msg: std.String) -> None:
        if self.session is None:
            return  # nothing seen yet: the greeting comes with the first map
        if self.stale_said:
            age = round(time.monotonic() - self.last_map)
            self.tell(
                self.session.book.say("node_stale_map", seconds=age), "stale_map", "fail", msg.data
            )
            return
        reply = self.session.step(msg.data)
        self.heard.append(msg.data)
        intention = None
        if reply.act == "execute" and reply.intention is not None and self.map_msg is not None:
            self.awaited = Awaited(uuid.uuid4().hex, reply.intention.to)
            intention = intention_to_msg(
                reply.intention, self.awaited.id, self.map_msg.look, std.Header.now("robot")
            )
        self._save()
        self.say(reply, intention, msg.data)
        if intention is not None:
            self._send(intention, RESEND)

    def _send(self, intention: rm.Intention, after: float) -> None:
        """Publish the awaited intention; it is sent again after ``after`` s (at most
        ``RESEND_MAX``) while no outcome has come."""
        self.pub_intention.publish(intention)
        if self.awaited is not None and self.awaited.id == intention.id:
            after = min(after, RESEND_MAX)
            at = time.monotonic() + after
            self.awaited = replace(self.awaited, sent=intention, resend_at=at, resend_after=after)

    def _outcome(self, msg: rm.Outcome) -> None:
        if (
            self.session is None
            or msg.intention_id in self.told
            or self.awaited is None
            or msg.intention_id != self.awaited.id
        ):
            return
        self.told.add(msg.intention_id)
        book = self.session.book
        if msg.status == "duplicate":
            text = book.say("node_duplicate")
        elif msg.status == "interrupted":
            text = book.say(
                "node_interrupted", objects=self._names([o.object_id for o in msg.objects])
            )
        else:
            text = self._told(msg)
        ok = msg.status == "done"
        self.session.report_outcome(ok)
        self.awaited = None
        self.heard = []
        self._save()
        self.tell(text, "outcome")
        self._after_outcome = True
        self.pub_look.publish(std.Header.now(self.name))

    def _told(self, msg: rm.Outcome) -> str:
        """What happened, in the dialogue's words (the outcome's ids are the intention's map's)."""
        from sortbot.control.outcome import ObjectOutcome, Outcome
        from sortbot.reasoning.intention import Intention
        from sortbot.robot.telling import tell

        objects = tuple(
            ObjectOutcome(
                o.object_id, o.placed, o.container or None, cast(Any, o.kind or None), o.message
            )
            for o in msg.objects
        )
        to = self.awaited.to if self.awaited else None
        intention = Intention("sort", tuple(o.object_id for o in msg.objects), to or 0, ())
        outcome = Outcome(intention, objects, tuple(msg.disturbed))
        ids = {o.object_id for o in msg.objects} | set(msg.disturbed) | {intention.to}
        return tell(outcome, self.session.belief, self.session.render, {i: i for i in ids})

    def _names(self, ids: list[int]) -> str:
        things = [t for t in (self.session.belief.get(i) for i in ids) if t is not None]
        return self.session.render.things(things) if things else ", ".join(map(str, ids))
