"""The node base: one thread drains the node's inbox in order, a tick runs the node's timers,
and a heartbeat on ``sortbot/alive`` says the node lives (its liveliness, watched by others).

Follows :mod:`sortbot.lifecycle`: ``__init__`` stores configuration, ``setup()`` makes the
publishers and subscriptions and starts the thread, ``shutdown()`` stops it (idempotent).
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Mapping
from typing import Any, ClassVar

from sortbot.lifecycle import Lifecycle
from sortbot.nodes import topics as T
from sortbot.nodes.bus import Bus, Handler, Inbox, Publisher
from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs import std
from sortbot.nodes.topics import Topic

log = logging.getLogger("sortbot.nodes")

HEARTBEAT = 0.2  # s between heartbeats
TICK = 0.05  # s the node's thread waits for a message before it runs its timers


class Direct(Inbox):
    """An inbox that runs the handler at once, on the bus's thread: for watchdogs that must
    see heartbeats while the node's own thread is busy (moving the arm, perceiving)."""

    def put(self, topic: Topic[Any], handler: Handler, msg: Any) -> None:
        handler(msg)


class Liveliness:
    """When each node was last heard; ``lost(name)`` once a lease has passed without it while
    others were heard.

    The verdict needs evidence: the watcher must itself have been hearing heartbeats (any
    node's, its own among them). A watcher whose process (or host) was starved for longer than
    a lease wakes to a backlog of beats; judged on the first of them, every other node would
    look lost (under load on 2 cores the arm was stopped mid-motion that way). So after a gap
    in *all* beats of more than half a lease (and two beat periods), every node gets a fresh lease from the moment
    the watcher hears again, and no node is judged lost while nothing at all is heard.
    """

    def __init__(self, lease: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.lease = lease
        self._clock = clock
        self._seen: dict[str, float] = {}
        self._last_any: float | None = None
        self._lock = threading.Lock()

    @property
    def _starved(self) -> float:
        """s without any beat after which the watcher, not the others, was away."""
        return max(self.lease / 2, 2 * HEARTBEAT)

    def heard(self, msg: std.Header) -> None:
        now = self._clock()
        with self._lock:
            if self._last_any is not None and now - self._last_any > self._starved:
                self._seen = dict.fromkeys(self._seen, now)  # the watcher was away, not they
            self._seen[msg.frame_id] = now
            self._last_any = now

    def alive(self, name: str) -> bool:
        with self._lock:
            seen = self._seen.get(name)
        return seen is not None and self._clock() - seen <= self.lease

    def lost(self, name: str) -> bool:
        """Heard once, then silent for longer than the lease while other beats arrived."""
        now = self._clock()
        with self._lock:
            seen, last_any = self._seen.get(name), self._last_any
        if seen is None or last_any is None or now - last_any > self._starved:
            return False
        return now - seen > self.lease


class Node(Lifecycle):
    """One box of Fig. 2. Subclasses set ``name`` and implement :meth:`start` (publishers and
    subscriptions); :meth:`tick` runs every ``TICK`` s on the node's thread."""

    name: ClassVar[str]

    def __init__(self, bus: Bus, params: Mapping[str, Any] | None = None) -> None:
        self.bus = bus
        self.params: dict[str, Any] = dict(params or {})
        self.inbox = Inbox()
        self.done = threading.Event()  # the node has finished its work (e.g. the script ended)
        self.failed: str | None = None  # why it stopped on its own, if it did
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._alive: Publisher | None = None

    # -- for subclasses --------------------------------------------------------------------
    def start(self) -> None:
        """Make publishers and subscriptions (called by setup)."""

    def tick(self) -> None:
        """Timers: called on the node's thread between messages."""

    def stop(self) -> None:
        """Release what :meth:`start` acquired (called by shutdown, after the thread ended)."""

    def subscribe(self, topic: Topic[Any], handler: Callable[[Any], None]) -> None:
        self.bus.subscribe(topic, self.inbox, handler)

    def watch(self, topic: Topic[Any], handler: Callable[[Any], None]) -> None:
        """Subscribe with ``handler`` run on the bus's thread (it must be quick)."""
        self.bus.subscribe(topic, Direct(), handler)

    def publisher(self, topic: Topic[Any]) -> Publisher:
        return self.bus.publisher(topic)

    def param(self, key: str, default: Any = None) -> Any:
        return self.params.get(key, default)

    def finish(self, failure: str | None = None) -> None:
        """The node is done (``failure``: with this error)."""
        self.failed = failure
        self.done.set()

    # -- lifecycle -------------------------------------------------------------------------
    def setup(self) -> None:
        if self._thread is not None:
            return
        self._alive = self.bus.publisher(T.ALIVE)
        self.start()
        self._stop.clear()
        self._thread = threading.Thread(target=self._spin, name=f"node-{self.name}", daemon=True)
        self._thread.start()
        beat = threading.Thread(target=self._heartbeat, name=f"alive-{self.name}", daemon=True)
        beat.start()

    def shutdown(self) -> None:
        thread, self._thread = self._thread, None
        if thread is None:
            return
        self._stop.set()
        self.inbox.close()
        if thread is not threading.current_thread():
            thread.join(timeout=10.0)
        self.stop()

    def _heartbeat(self) -> None:
        # Its own thread, as DDS' automatic liveliness: a node busy perceiving or moving the
        # arm is alive; a killed or hung process is not.
        while not self._stop.wait(HEARTBEAT):
            if self._alive is not None:
                self._alive.publish(std.Header.now(self.name))

    def _spin(self) -> None:
        while not self._stop.is_set():
            item = self.inbox.get(TICK)
            try:
                if item is not None:
                    handler, msg = item
                    handler(msg)
                self.tick()
            except NodesError as err:  # a bad message: dropped, said, the node goes on
                log.warning("%s: dropped a message: %s", self.name, err)
            except Exception as err:  # the node cannot go on: say why and stop
                log.exception("%s: stopped by an error", self.name)
                self.finish(f"{type(err).__name__}: {err}")
                return
