"""The console's hub: one robot, many pages. Every page sees the same conversation and state;
one person at a time holds the floor while a discussion is open, so a second browser's turns
are refused with the reason shown, never interleaved into the first person's dialogue.

Runs on the server's asyncio loop; the robot runs in one worker thread and its messages come
back through :meth:`Console.emit_threadsafe`.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import secrets
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

from sortbot.dialogue.phrases import Phrasebook
from sortbot.dialogue.reply import Reply
from sortbot.web.protocol import (
    Hear,
    Message,
    Refusal,
    RefusalKind,
    Say,
    parse_client,
    refused,
    status_message,
    turn_message,
)
from sortbot.web.security import RateLimiter

#: Replies after which the robot waits for the same person (the discussion is still open).
OPEN_ACTS = frozenset({"ask", "mismatch", "confirm"})
#: Seconds of silence after which an open discussion no longer holds the floor.
FLOOR_TIMEOUT = 120.0
#: Messages a slow page may fall behind before it is dropped (the others go on).
QUEUE_LIMIT = 512
#: Conversation entries a page joining late is shown.
HISTORY = 400
#: The latest message of these types is what a page joining late starts from.
STATE_TYPES = ("world", "camera", "cloud", "objects", "arm")
#: Sent to the pages open now, not kept for later ones (a reply's sound is for the moment).
TRANSIENT_TYPES = ("speech", "waiting")
ARM_PERIOD = 1.0 / 30.0
#: Messages the robot's thread waits to see sent, and how long at most (a stuck page).
DELIVERED_TYPES = frozenset({"reply", "outcome"})
DELIVERY_WAIT = 0.5


class Robot(Protocol):
    """What the console drives (``bridge.SimulatedRobot``)."""

    def start(self, emit: Callable[[Message], None]) -> None: ...

    def say(self, text: str) -> Reply: ...

    def hear(self, pcm16: bytes) -> str | None: ...

    @property
    def listens(self) -> bool: ...

    @property
    def speaks(self) -> bool: ...

    def stop(self) -> None: ...


@dataclass(eq=False)
class Viewer:
    """One connected page."""

    id: str = field(default_factory=lambda: secrets.token_hex(4))
    queue: asyncio.Queue[Message | None] = field(default_factory=lambda: asyncio.Queue(QUEUE_LIMIT))
    limiter: RateLimiter = field(default_factory=RateLimiter)
    dropped: bool = False  # fell too far behind: its connection is closed


class Console:
    """Viewers, the floor and the shared history around one robot."""

    def __init__(
        self,
        robot: Robot,
        phrases: Phrasebook,
        lang: str,
        floor_timeout: float = FLOOR_TIMEOUT,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.robot = robot
        self.phrases = phrases
        self.lang = lang
        self.floor_timeout = floor_timeout
        self.clock = clock
        self.viewers: dict[str, Viewer] = {}
        self.state: dict[str, Message] = {}
        self.history: deque[Message] = deque(maxlen=HISTORY)
        self.floor: str | None = None  # the viewer the robot is discussing with
        self.floor_since = 0.0
        self.busy = True  # until the robot has started
        self.started = threading.Event()
        self.seq = 0
        self._executor = concurrent.futures.ThreadPoolExecutor(
            1, thread_name_prefix="sortbot-robot"
        )
        self._loop: asyncio.AbstractEventLoop | None = None
        self._arm_pending: Message | None = None
        self._arm_sent = 0.0
        self._tasks: set[asyncio.Task[None]] = set()

    # -- the robot ---------------------------------------------------------------------------
    async def start(self) -> None:
        """Start the robot (seconds: the world, perception's first look); pages may already
        join and watch it come up, their turns are refused until then."""
        self._loop = asyncio.get_running_loop()
        try:
            await self._loop.run_in_executor(self._executor, self.robot.start, self.emit_threadsafe)
        except BaseException:
            self.busy = True  # nobody talks to a robot that did not start
            raise
        self.busy = False
        self.started.set()
        self._broadcast(self._status())

    async def stop(self) -> None:
        await self.idle()
        if self._loop is not None:
            await self._loop.run_in_executor(self._executor, self.robot.stop)
        self._executor.shutdown(wait=True)
        for v in list(self.viewers.values()):
            self._put(v, None)

    def emit_threadsafe(self, message: Message) -> None:
        """A message from the robot's thread. What a person waits for (a reply, an outcome) is
        sent before the robot goes on: the arm's planning would otherwise hold the interpreter
        while the reply sits in a queue (measured: 100 ms late instead of 15)."""
        loop = self._loop
        if loop is None or loop.is_closed():
            return
        if message["type"] not in DELIVERED_TYPES:
            loop.call_soon_threadsafe(self.publish, message)
            return
        done = asyncio.run_coroutine_threadsafe(self._deliver(message), loop)
        with contextlib.suppress(TimeoutError, concurrent.futures.CancelledError):
            done.result(timeout=DELIVERY_WAIT)

    async def _deliver(self, message: Message) -> None:
        self.publish(message)
        queues = [v.queue for v in self.viewers.values()]
        await asyncio.gather(*(q.join() for q in queues))

    def publish(self, message: Message) -> None:
        """Send one message to every page and keep what a late page needs."""
        kind = message["type"]
        if kind in STATE_TYPES:
            self.state[kind] = message
        elif kind not in TRANSIENT_TYPES:
            self.history.append(message)
        if kind == "arm":  # the arm moves at physics rate: pages get 30 poses a second
            self._arm_pending = message
            wait = self._arm_sent + ARM_PERIOD - self.clock()
            if wait > 0 and self._loop is not None:
                self._loop.call_later(wait, self._flush_arm)
                return
            self._flush_arm()
            return
        self._broadcast(message)

    def _flush_arm(self) -> None:
        if self._arm_pending is None:
            return
        message, self._arm_pending = self._arm_pending, None
        self._arm_sent = self.clock()
        self._broadcast(message)

    def _broadcast(self, message: Message) -> None:
        for v in list(self.viewers.values()):
            self._put(v, message)

    def _put(self, viewer: Viewer, message: Message | None) -> None:
        try:
            viewer.queue.put_nowait(message)
        except asyncio.QueueFull:  # a page that cannot keep up is let go, not waited for
            viewer.dropped = True
            self.leave(viewer)

    # -- viewers -----------------------------------------------------------------------------
    def join(self) -> Viewer:
        viewer = Viewer()
        self.viewers[viewer.id] = viewer
        voice = {"listen": self._offers("listens"), "speak": self._offers("speaks")}
        self._put(viewer, {"type": "hello", "you": viewer.id, "lang": self.lang, "voice": voice})
        for kind in STATE_TYPES:
            if kind in self.state:
                self._put(viewer, self.state[kind])
        for message in self.history:
            self._put(viewer, message)
        self._broadcast(self._status())
        return viewer

    def leave(self, viewer: Viewer) -> None:
        if self.viewers.pop(viewer.id, None) is None:
            return
        if self.floor == viewer.id and not self.busy:
            self.floor = None
        self._broadcast(self._status())

    def _offers(self, what: str) -> bool:
        return self.started.is_set() and bool(getattr(self.robot, what, False))

    def _status(self) -> Message:
        return status_message(
            self.started.is_set(),
            self.busy,
            self._floor_holder(),
            len(self.viewers),
            {"listen": self._offers("listens"), "speak": self._offers("speaks")},
        )

    def _floor_holder(self) -> str | None:
        if self.floor is not None and not self.busy:
            idle = self.clock() - self.floor_since
            if idle > self.floor_timeout or self.floor not in self.viewers:
                self.floor = None
        return self.floor

    # -- turns -------------------------------------------------------------------------------
    async def receive(self, viewer: Viewer, raw: str | bytes) -> None:
        """One message from a page: a turn for the robot, or a refusal shown to that page."""
        if not viewer.limiter.allow():
            self._refuse(viewer, "rate")
            return
        try:
            said = parse_client(raw)
        except Refusal as refusal:
            self._refuse(viewer, refusal.kind)
            return
        if isinstance(said, Hear) and not self._offers("listens"):
            self._refuse(viewer, "no_voice")
            return
        if not self.started.is_set():
            self._refuse(viewer, "starting")
            return
        if self.busy:
            self._refuse(viewer, "busy")
            return
        holder = self._floor_holder()
        if holder is not None and holder != viewer.id:
            self._refuse(viewer, "floor")
            return
        # Taken now, before any await: a second message in the same instant finds it busy.
        before = self.floor
        self.busy, self.floor, self.floor_since = True, viewer.id, self.clock()
        task = asyncio.create_task(self._turn(viewer, said, before))
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def _turn(self, viewer: Viewer, said: Say | Hear, floor_before: str | None) -> None:
        loop = asyncio.get_running_loop()  # the turn runs on the console's loop
        self._broadcast(self._status())
        act = "fail"
        try:
            if isinstance(said, Hear):
                text = await loop.run_in_executor(self._executor, self.robot.hear, said.pcm16)
                if text is None:  # nothing was said to the robot: the floor is as it was
                    self._refuse(viewer, "not_heard")
                    self.floor = floor_before
                    return
            else:
                text = said.text
            self.seq += 1
            self.publish(turn_message(self.seq, viewer.id, text, isinstance(said, Hear)))
            reply = await loop.run_in_executor(self._executor, self.robot.say, text)
            act = reply.act
        except (
            Exception
        ) as err:  # the edge: a failed turn is told to every page, the server goes on
            self.publish({"type": "error", "text": self.phrases.say("robot_error", error=err)})
        finally:
            self.busy = False
            self._broadcast(self._status())
        self.floor_since = self.clock()
        if act not in OPEN_ACTS:
            self.floor = None
        self._broadcast(self._status())

    async def idle(self) -> None:
        """Wait until no turn is running (tests, shutdown)."""
        while self._tasks:
            await asyncio.gather(*list(self._tasks))

    def _refuse(self, viewer: Viewer, kind: RefusalKind) -> None:
        self._put(viewer, refused(kind, self.phrases.say(f"refused_{kind}")))
