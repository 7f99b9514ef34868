"""The bus on DDS (Eclipse Cyclone DDS), wire-compatible with ROS 2.

Topic names are ``rt/<name>``, type names ``pkg::msg::dds_::Name_``, payloads plain CDR
(XCDR1, final extensibility) as the ROS 2 RMWs write them. cyclonedds' own Python serializer
turns ``uint8[]`` into lists of ints (a 1 MB image takes ~44 ms); here each topic's type is a
*carrier*: an IDL struct with the message's real layout (so discovery announces the right
type) whose serialize/deserialize hand over the bytes of our codec (:mod:`.msgs.cdr`), which
copies byte and number arrays as blocks.

Discovery stays where it is told: on loopback by default, or on one interface with unicast to
the peers the launch configuration names; multicast is off (``discovery_config``).
"""

from __future__ import annotations

import importlib
import logging
import os
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any
from xml.sax.saxutils import quoteattr

from sortbot.nodes.bus import Handler, Inbox, Publisher
from sortbot.nodes.deps import require_dds
from sortbot.nodes.errors import NodesError
from sortbot.nodes.msgs import decode, encode
from sortbot.nodes.msgs.fields import Field, dds_typename, fields
from sortbot.nodes.topics import EVENTS_DEPTH, Topic

log = logging.getLogger("sortbot.nodes")

#: Largest payload a reader accepts (an RGB-D frame is ~2.2 MB); larger ones are dropped.
MAX_SAMPLE = 16 * 1024 * 1024


#: ROS 2's variable for the DDS domain: the robot's nodes and a ROS 2 machine meet on the same one,
#: and two robots (or two test runs) on one network stay apart on different ones.
DOMAIN_ENV = "ROS_DOMAIN_ID"
MAX_DOMAIN = 232  # the highest id the RTPS default port mapping (7400 + 250 * id) keeps valid


def default_domain() -> int:
    """The domain id from ``ROS_DOMAIN_ID`` (0 when unset), as ROS 2 reads it."""
    raw = os.environ.get(DOMAIN_ENV, "").strip()
    if not raw:
        return 0
    if not raw.isdigit() or int(raw) > MAX_DOMAIN:
        raise NodesError(
            "config", f"{DOMAIN_ENV}={raw!r} is not a DDS domain id (0 to {MAX_DOMAIN})"
        )
    return int(raw)


@dataclass(frozen=True)
class Discovery:
    """Where the participants look for each other: an interface and unicast peers."""

    interface: str = "lo"
    peers: tuple[str, ...] = ("127.0.0.1",)
    domain_id: int = field(default_factory=default_domain)
    max_participants: int = 32  # per host: unicast discovery probes this many port pairs
    #: Fault injection: the share of outgoing packets dropped (Cyclone's own XmitLossiness),
    #: for the lossy-link test where the kernel has no netem. 0 in any real use.
    loss: float = 0.0


#: s a participant stays known without hearing from it (Cyclone's default is 10 s). With the
#: default, the lossy-link test (30% of one host's packets dropped) failed about one run in
#: three: a reliable sample that host wrote (an intention, a greeting) never arrived in two
#: minutes; with 60 s, none of six runs did. A node's own liveliness is its heartbeat on
#: ``alive``, watched by the supervisor, not this lease.
LEASE_S = 60
#: s between a participant's own announcements (Cyclone's default is 30 s). A participant
#: whose announcements to a peer are lost stays unknown to it until one gets through; with
#: 30% loss and 30 s, a pair of the lossy-link test's nodes stayed apart for 60-90 s about
#: once in a hundred, and the test has dozens of pairs: the robot's greeting never reached
#: the user's side in two minutes (one CI run). With 5 s the wait is seconds.
SPDP_INTERVAL_S = 5


def discovery_config(d: Discovery) -> str:
    """The Cyclone DDS XML configuration for ``d`` (multicast off, peers named).

    >>> "NetworkInterface name=\\"lo\\"" in discovery_config(Discovery())
    True
    """
    peers = "".join(f"<Peer address={quoteattr(p)}/>" for p in d.peers)
    lossy = (
        f"<Test><XmitLossiness>{round(d.loss * 1000)}</XmitLossiness></Test>" if d.loss > 0 else ""
    )
    return (
        "<CycloneDDS><Domain id='any'>"
        f"<General><Interfaces><NetworkInterface name={quoteattr(d.interface)}/></Interfaces>"
        "<AllowMulticast>false</AllowMulticast><MaxMessageSize>65500B</MaxMessageSize></General>"
        f"<Discovery><ParticipantIndex>auto</ParticipantIndex>"
        f"<MaxAutoParticipantIndex>{d.max_participants}</MaxAutoParticipantIndex>"
        f"<Peers>{peers}</Peers><SPDPInterval>{SPDP_INTERVAL_S} s</SPDPInterval>"
        f"<LeaseDuration>{LEASE_S} s</LeaseDuration></Discovery>"
        f"<Internal>{lossy}<SocketReceiveBufferSize min='default' max='16MB'/></Internal>"
        "</Domain></CycloneDDS>"
    )


def _serialize_raw(
    self: Any, buffer: Any = None, endianness: Any = None, use_version_2: Any = None
) -> bytes:
    raw: bytes = self._raw
    return raw


def _deserialize_raw(
    cls: Any, data: bytes, has_header: bool = True, use_version_2: Any = None
) -> Any:
    return _wrap(cls, bytes(data))


def _wrap(cls: Any, raw: bytes) -> Any:
    sample = object.__new__(cls)
    sample._raw = raw
    return sample


def _idl_type(f: Field) -> Any:
    types: Any = importlib.import_module("cyclonedds.idl.types")

    prims = {
        "bool": bool,
        "byte": types.byte,
        "char": types.uint8,
        "int8": types.int8,
        "uint8": types.uint8,
        "int16": types.int16,
        "uint16": types.uint16,
        "int32": types.int32,
        "uint32": types.uint32,
        "int64": types.int64,
        "uint64": types.uint64,
        "float32": types.float32,
        "float64": types.float64,
        "string": str,
    }
    if f.blob:
        return types.sequence[types.uint8]
    base = prims[f.prim.kind] if f.prim is not None else carrier(f.nested or type(None))
    if f.count is None:
        return base
    return types.sequence[base] if f.count == 0 else types.array[base, f.count]


_CARRIERS: dict[type, Any] = {}


def carrier(cls: type) -> Any:
    """The IDL struct announced for message class ``cls`` (final, ROS 2 type name)."""
    known = _CARRIERS.get(cls)
    if known is None:
        known = _CARRIERS[cls] = _carrier(cls)
    return known


def _carrier(cls: type) -> Any:
    from cyclonedds.idl import make_idl_struct
    from cyclonedds.idl.annotations import final

    name = cls.__name__ + "_"
    layout = {f.name: _idl_type(f) for f in fields(cls)}
    idl = final(make_idl_struct(name, dds_typename(cls), layout))
    # The sample *is* its CDR bytes: cyclonedds hands them over untouched.
    setattr(idl, "serialize", _serialize_raw)  # noqa: B010 - replacing the IDL machinery
    setattr(idl, "deserialize", classmethod(_deserialize_raw))  # noqa: B010
    return idl


def _qos(topic: Topic[Any]) -> Any:
    from cyclonedds.core import Policy, Qos
    from cyclonedds.util import duration

    xcdr1 = Policy.DataRepresentation(use_cdrv0_representation=True)
    if topic.qos == "sensor":
        return Qos(
            Policy.Reliability.BestEffort,
            Policy.Durability.Volatile,
            Policy.History.KeepLast(1),
            xcdr1,
        )
    if topic.qos == "beats":
        return Qos(
            Policy.Reliability.BestEffort,
            Policy.Durability.Volatile,
            Policy.History.KeepLast(EVENTS_DEPTH),
            xcdr1,
        )
    reliable = Policy.Reliability.Reliable(duration(seconds=1))
    if topic.qos == "latched":
        return Qos(reliable, Policy.Durability.TransientLocal, Policy.History.KeepLast(1), xcdr1)
    durability = (
        Policy.Durability.TransientLocal if topic.qos == "history" else Policy.Durability.Volatile
    )
    return Qos(reliable, durability, Policy.History.KeepLast(EVENTS_DEPTH), xcdr1)


class _DdsPublisher:
    def __init__(self, writer: Any, topic: Topic[Any], carrier_cls: Any) -> None:
        self._writer, self._topic, self._carrier = writer, topic, carrier_cls
        self._lock = threading.Lock()

    def publish(self, msg: Any) -> None:
        if not isinstance(msg, self._topic.type):
            raise TypeError(f"{self._topic.name} carries {self._topic.type.__name__}")
        sample = _wrap(self._carrier, encode(msg))
        with self._lock:
            self._writer.write(sample)

    def readers(self) -> int:
        return len(self._writer.get_matched_subscriptions())


_DOMAINS: dict[int, tuple[str, Any]] = {}


def _domain(make: Any, domain_id: int, config: str) -> Any:
    """One Domain per id and process (Cyclone refuses a second); configured once."""
    if domain_id in _DOMAINS:
        known, domain = _DOMAINS[domain_id]
        if known != config:
            raise NodesError("transport", f"DDS domain {domain_id} is already configured otherwise")
        return domain
    domain = make(domain_id, config)
    _DOMAINS[domain_id] = (config, domain)
    return domain


class DdsBus:
    """A participant on the DDS domain; topics, writers and readers made on first use."""

    def __init__(self, discovery: Discovery | None = None) -> None:
        require_dds()
        from cyclonedds.domain import Domain, DomainParticipant

        self.discovery = discovery or Discovery()
        config = discovery_config(self.discovery)
        os.environ["CYCLONEDDS_URI"] = config  # child libraries see the same confinement
        try:
            self._domain = _domain(Domain, self.discovery.domain_id, config)
            self._participant: Any = DomainParticipant(self.discovery.domain_id)
        except Exception as err:  # cyclonedds raises its DDSException for a bad interface
            raise NodesError("transport", f"cannot join DDS domain: {err}") from None
        from cyclonedds.core import WaitSet

        self._topics: dict[str, Any] = {}
        self._keep: list[Any] = []
        self._readers: list[tuple[Any, Topic[Any], Inbox, Handler]] = []
        self._waitset = WaitSet(self._participant)
        self._receiver: threading.Thread | None = None
        self._closed = threading.Event()
        self._lock = threading.Lock()
        self.dropped = 0  # samples refused by the codec or for their size

    def _topic(self, topic: Topic[Any]) -> Any:
        from cyclonedds.topic import Topic as DdsTopic

        with self._lock:
            if topic.name not in self._topics:
                self._topics[topic.name] = DdsTopic(
                    self._participant, topic.dds_name, carrier(topic.type), qos=_qos(topic)
                )
            return self._topics[topic.name]

    def publisher(self, topic: Topic[Any]) -> Publisher:
        from cyclonedds.pub import DataWriter

        writer = DataWriter(self._participant, self._topic(topic), qos=_qos(topic))
        self._keep.append(writer)
        return _DdsPublisher(writer, topic, carrier(topic.type))

    def subscribe(self, topic: Topic[Any], inbox: Inbox, handler: Handler) -> None:
        from cyclonedds.core import InstanceState, ReadCondition, SampleState, ViewState
        from cyclonedds.sub import DataReader

        reader = DataReader(self._participant, self._topic(topic), qos=_qos(topic))
        mask = SampleState.Any | ViewState.Any | InstanceState.Any
        condition = ReadCondition(reader, mask)
        with self._lock:
            self._readers.append((reader, topic, inbox, handler))
            self._keep += [reader, condition]
            self._waitset.attach(condition)
            if self._receiver is None:
                self._receiver = threading.Thread(
                    target=self._receive, name="dds-receive", daemon=True
                )
                self._receiver.start()

    def _receive(self) -> None:
        """Take what arrived on every reader (no Python listeners: a callback that needs the
        GIL inside Cyclone's delivery path deadlocks against a writer holding it)."""
        from cyclonedds.util import duration

        while not self._closed.is_set():
            self._waitset.wait(duration(milliseconds=100))
            with self._lock:
                readers = list(self._readers)
            for reader, topic, inbox, handler in readers:
                for sample in reader.take(N=64):
                    raw = getattr(sample, "_raw", None)
                    if raw is None:
                        continue  # a dispose or an unregister: no data
                    msg = self.accept(topic, raw)
                    if msg is not None:
                        inbox.put(topic, handler, msg)

    def accept(self, topic: Topic[Any], raw: bytes) -> Any:
        """The message in ``raw``, or None (logged, counted) if it is oversized or malformed."""
        if len(raw) > MAX_SAMPLE:
            self.dropped += 1
            log.warning(
                "dropped a %d-byte message on %s: over %d bytes",
                len(raw),
                topic.dds_name,
                MAX_SAMPLE,
            )
            return None
        try:
            return decode(topic.type, raw)
        except NodesError as err:
            self.dropped += 1
            log.warning("dropped a malformed message on %s: %s", topic.dds_name, err)
            return None

    def close(self) -> None:
        self._closed.set()
        if self._receiver is not None and self._receiver is not threading.current_thread():
            self._receiver.join(timeout=2.0)
        with self._lock:
            self._readers.clear()
        self._keep.clear()
        self._topics.clear()
        self._participant = None


def peers_of(hosts: Sequence[str]) -> tuple[str, ...]:
    """Unicast peers: the hosts' addresses, each once, in order."""
    return tuple(dict.fromkeys(hosts))
