"""The bus the nodes talk over: one small protocol, two implementations. :class:`LocalBus`
passes the frozen messages between threads of one process (``sortbot run``); the DDS bus
(:mod:`sortbot.nodes.dds`) puts their CDR bytes on the wire between processes and hosts.

Delivery is the same on both: each subscription hands messages to its node's
:class:`Inbox`, which the node's one thread drains in order. ``sensor`` topics keep only the
newest message per topic; ``latched`` topics give a late subscriber the last one published (``history`` the last 32).
"""

from __future__ import annotations

import logging
import queue
import threading
from collections.abc import Callable
from typing import Any, Protocol

from sortbot.nodes.topics import EVENTS_DEPTH, Topic

log = logging.getLogger("sortbot.nodes")

Handler = Callable[[Any], None]


class Inbox:
    """A node's queue of (handler, message); sensor topics replace their queued message."""

    def __init__(self) -> None:
        self._queue: queue.Queue[tuple[Handler, Any] | None] = queue.Queue()
        self._newest: dict[int, Any] = {}
        self._lock = threading.Lock()

    def put(self, topic: Topic[Any], handler: Handler, msg: Any) -> None:
        if topic.qos != "sensor":
            self._queue.put((handler, msg))
            return
        key = id(handler)
        with self._lock:
            pending = key in self._newest
            self._newest[key] = msg
        if not pending:
            self._queue.put((lambda _: self._deliver_newest(key, handler), None))

    def _deliver_newest(self, key: int, handler: Handler) -> None:
        with self._lock:
            msg = self._newest.pop(key)
        handler(msg)

    def get(self, timeout: float) -> tuple[Handler, Any] | None:
        """The next (handler, message), or None after ``timeout`` s or when closed."""
        try:
            return self._queue.get(timeout=timeout)
        except queue.Empty:
            return None

    def close(self) -> None:
        self._queue.put(None)


class Publisher(Protocol):
    def publish(self, msg: Any) -> None: ...

    def readers(self) -> int:
        """How many subscriptions a message published now would reach (on DDS: the readers
        discovery has matched so far; a volatile topic's message before that reaches no one)."""
        ...


class Bus(Protocol):
    """What a node needs of the middleware."""

    def publisher(self, topic: Topic[Any]) -> Publisher: ...

    def subscribe(self, topic: Topic[Any], inbox: Inbox, handler: Handler) -> None: ...

    def close(self) -> None: ...


class _LocalPublisher:
    def __init__(self, bus: LocalBus, topic: Topic[Any]) -> None:
        self._bus, self._topic = bus, topic

    def publish(self, msg: Any) -> None:
        if not isinstance(msg, self._topic.type):
            raise TypeError(f"{self._topic.name} carries {self._topic.type.__name__}")
        self._bus.deliver(self._topic, msg)

    def readers(self) -> int:
        return self._bus.readers(self._topic)


class LocalBus:
    """The in-process bus: messages are handed over as they are (they are frozen)."""

    def __init__(self) -> None:
        self._subs: dict[str, list[tuple[Inbox, Handler]]] = {}
        self._latched: dict[str, list[Any]] = {}
        self._lock = threading.Lock()
        self.taps: list[Callable[[Topic[Any], Any], None]] = []  # e.g. a recorder

    def publisher(self, topic: Topic[Any]) -> Publisher:
        return _LocalPublisher(self, topic)

    def subscribe(self, topic: Topic[Any], inbox: Inbox, handler: Handler) -> None:
        with self._lock:
            self._subs.setdefault(topic.name, []).append((inbox, handler))
            kept = list(self._latched.get(topic.name, ()))
        for msg in kept:
            inbox.put(topic, handler, msg)

    def readers(self, topic: Topic[Any]) -> int:
        with self._lock:
            return len(self._subs.get(topic.name, ()))

    def deliver(self, topic: Topic[Any], msg: Any) -> None:
        with self._lock:
            if topic.qos in ("latched", "history"):
                kept = self._latched.setdefault(topic.name, [])
                kept.append(msg)
                del kept[: -(1 if topic.qos == "latched" else EVENTS_DEPTH)]
            subs = list(self._subs.get(topic.name, ()))
            taps = list(self.taps)
        for tap in taps:
            tap(topic, msg)
        for inbox, handler in subs:
            inbox.put(topic, handler, msg)

    def close(self) -> None:
        with self._lock:
            self._subs.clear()
