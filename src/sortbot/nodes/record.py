"""Recording every topic into one MCAP file, as ``ros2 bag`` writes it: ROS 2 topic names,
``ros2msg`` schemas (the message definitions with their dependencies), CDR payloads. Foxglove,
``ros2 bag`` (with the MCAP storage plugin), ``mcap`` and ``rosbags`` read it.

The recorder is one more participant on the bus (:class:`Recorder` on DDS) or a tap on the
in-process bus (:class:`McapSink` alone); the file appears atomically when it is closed.
"""

from __future__ import annotations

import os
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from sortbot.errors import require
from sortbot.lifecycle import Lifecycle
from sortbot.nodes import topics as T
from sortbot.nodes.bus import Bus
from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs import TYPES, decode, encode, full_definition, typename
from sortbot.nodes.node import Direct
from sortbot.nodes.topics import Topic


def _require_mcap() -> Any:
    return require("mcap.writer", "dds", "recording")


class McapSink:
    """Writes (topic, message) pairs into ``path`` (a temporary file until :meth:`close`)."""

    def __init__(self, path: Path) -> None:
        writer_mod = _require_mcap()
        if path.suffix != ".mcap":
            raise NodesError("record", f"{path}: a recording is an .mcap file")
        if not path.parent.resolve().is_dir():
            raise NodesError("record", f"{path}: its folder does not exist")
        self.path = path
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        self._tmp = Path(tmp)
        self._stream: IO[bytes] = os.fdopen(fd, "wb")
        self._writer = writer_mod.Writer(self._stream)
        self._writer.start(profile="ros2", library="sortbot")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._seq = 0
        self._lock = threading.Lock()
        self.count = 0

    def write(self, topic: Topic[Any], msg: Any) -> None:
        if topic is T.ALIVE:
            return  # the heartbeats say nothing a reader of the recording needs
        data = encode(msg)
        now = time.time_ns()
        with self._lock:
            if self._writer is None:
                return
            name = typename(topic.type)
            if name not in self._schemas:
                self._schemas[name] = self._writer.register_schema(
                    name=name, encoding="ros2msg", data=full_definition(topic.type).encode()
                )
            if topic.name not in self._channels:
                self._channels[topic.name] = self._writer.register_channel(
                    topic=topic.ros_name, message_encoding="cdr", schema_id=self._schemas[name]
                )
            self._seq += 1
            self._writer.add_message(
                channel_id=self._channels[topic.name],
                log_time=now,
                data=data,
                publish_time=now,
                sequence=self._seq,
            )
            self.count += 1

    def close(self) -> None:
        with self._lock:
            if self._writer is None:
                return
            self._writer.finish()
            self._writer = None
            self._stream.close()
        os.chmod(self._tmp, 0o644)  # mkstemp made it private
        os.replace(self._tmp, self.path)

    def abort(self) -> None:
        with self._lock:
            self._writer = None
            self._stream.close()
        self._tmp.unlink(missing_ok=True)


class Recorder(Lifecycle):
    """A participant that subscribes every topic of the graph and writes it to ``path``."""

    def __init__(self, path: Path, bus: Bus | None = None, discovery: Any = None) -> None:
        self.path = path
        self._bus = bus
        self._discovery = discovery
        self._own = bus is None
        self.sink: McapSink | None = None

    def setup(self) -> None:
        sink = self.sink = McapSink(self.path)
        if self._bus is None:
            from sortbot.nodes.dds import DdsBus

            self._bus = DdsBus(self._discovery)
        for topic in T.ALL:
            self._bus.subscribe(topic, Direct(), _writer_for(sink, topic))

    def shutdown(self) -> None:
        if self.sink is not None:
            self.sink.close()
            self.sink = None
        if self._own and self._bus is not None:
            self._bus.close()
            self._bus = None


def _writer_for(sink: McapSink, topic: Topic[Any]) -> Callable[[Any], None]:
    return lambda msg: sink.write(topic, msg)


@dataclass(frozen=True)
class Recorded:
    """One message of a recording."""

    topic: Topic[Any]
    msg: Any
    log_time: int  # ns


def read_recording(path: Path) -> Iterator[Recorded]:
    """The messages of an MCAP recording in time order; NodesError if it is not one of ours."""
    make_reader = require("mcap.reader", "dds", "replay").make_reader
    by_ros = {t.ros_name: t for t in T.ALL}
    try:
        with path.open("rb") as f:
            for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
                topic = by_ros.get(channel.topic)
                if topic is None or schema is None or TYPES.get(schema.name) is not topic.type:
                    continue  # someone else's topic in the same bag
                yield Recorded(topic, decode(topic.type, message.data), message.log_time)
    except FileNotFoundError:
        raise NodesError("record", f"{path}: no such recording") from None
    except NodesError:
        raise
    except Exception as err:  # mcap raises its own errors (and struct/EOF) for a damaged file
        raise NodesError("record", f"{path}: not a readable MCAP recording ({err})") from None
