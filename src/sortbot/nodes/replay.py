"""``sortbot replay``: a recording's camera frames and utterances fed again through the same
perception and reasoning nodes (on an in-process bus), and every difference from what was
recorded reported: a map perceived differently from the same frame, a reply that changed.

The nodes run as they did: each frame waits for its map, each utterance for its reply; the
recorded outcomes are handed back where they came, with the intention ids of this run.
"""

from __future__ import annotations

import queue
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from sortbot.nodes import topics as T
from sortbot.nodes.bus import LocalBus
from sortbot.nodes.convert import reply_json
from sortbot.nodes.msgs import robot as rm
from sortbot.nodes.msgs import std
from sortbot.nodes.node import Direct, Node
from sortbot.nodes.record import Recorded

POSITION_TOLERANCE = 0.005  # m a perceived object may move between runs of the same frame
WAIT = 120.0  # s for one map or one reply


@dataclass
class ReplayReport:
    frames: int = 0
    turns: int = 0
    differences: list[str] = field(default_factory=list)

    @property
    def same(self) -> bool:
        return not self.differences


def _objects(m: rm.SemanticMap) -> list[tuple[str, str, str, tuple[float, float, float], float]]:
    return sorted(
        (o.name, o.color, o.shape, (o.position.x, o.position.y, o.position.z), o.size)
        for o in m.objects
    )


def map_differences(recorded: rm.SemanticMap, now: rm.SemanticMap) -> list[str]:
    """What differs between two maps of one frame (ids aside: they are the perceiver's)."""
    a, b = _objects(recorded), _objects(now)
    if len(a) != len(b):
        return [f"{len(a)} objects recorded, {len(b)} now"]
    out = []
    for (n0, c0, s0, p0, z0), (n1, c1, s1, p1, z1) in zip(a, b, strict=True):
        if (n0, c0, s0) != (n1, c1, s1):
            out.append(f"{c0} {n0} ({s0}) recorded, {c1} {n1} ({s1}) now")
        elif (
            max(abs(u - v) for u, v in zip(p0, p1, strict=True)) > POSITION_TOLERANCE
            or abs(z0 - z1) > POSITION_TOLERANCE
        ):
            out.append(
                f"{c0} {n0} at {_xyz(p0)} size {z0:.3f} recorded, at {_xyz(p1)} size {z1:.3f} now"
            )
    return out


def _xyz(p: Sequence[float]) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in p) + ")"


def _reply_key(r: rm.Reply) -> dict[str, Any]:
    doc = reply_json(r)
    if doc["intention"] is not None:
        doc["intention"] = {k: doc["intention"][k] for k in ("objects", "to")}
    return {"event": r.event, **doc}


class _Harness:
    def __init__(self, names: Iterable[type[Node]], params: dict[str, Any]) -> None:
        self.bus = LocalBus()
        self.out: queue.Queue[tuple[str, Any]] = queue.Queue()
        for topic in (T.SEMANTIC_MAP, T.REPLY, T.INTENTION):
            self.bus.subscribe(topic, Direct(), self._collector(topic.name))
        self.nodes = [cls(self.bus, params) for cls in names]
        self.pub = {t.name: self.bus.publisher(t) for t in T.ALL}
        self.seen: list[tuple[str, Any]] = []

    def _collector(self, name: str) -> Callable[[Any], None]:
        return lambda msg: self.out.put((name, msg))

    def __enter__(self) -> _Harness:
        for n in self.nodes:
            n.setup()
        return self

    def __exit__(self, *exc: object) -> None:
        for n in reversed(self.nodes):
            n.shutdown()

    def wait(self, topic: str, accept: Any = lambda m: True) -> Any:
        deadline = time.monotonic() + WAIT
        while (left := deadline - time.monotonic()) > 0:
            try:
                name, msg = self.out.get(timeout=left)
            except queue.Empty:
                break
            if name == topic and accept(msg):
                return msg
            self.seen.append((name, msg))
        return None


def replay_perception(items: Sequence[Recorded], report: ReplayReport) -> None:
    from sortbot.nodes.graph.perception import CloudCollectionNode, ObjectRecognitionNode

    recorded_maps = {m.msg.header.stamp: m.msg for m in items if m.topic is T.SEMANTIC_MAP}
    with _Harness((CloudCollectionNode, ObjectRecognitionNode), {}) as h:
        pending: dict[str, dict[std.Time, std.Image]] = {T.COLOR.name: {}, T.DEPTH.name: {}}
        for item in items:
            if item.topic in (T.CAMERA_INFO, T.MOUNT, T.JOINT_STATES):
                h.pub[item.topic.name].publish(item.msg)
                continue
            if item.topic not in (T.COLOR, T.DEPTH):
                continue
            stamp = item.msg.header.stamp
            pending[item.topic.name][stamp] = item.msg
            if stamp not in pending[T.COLOR.name] or stamp not in pending[T.DEPTH.name]:
                continue
            color, depth = pending[T.COLOR.name].pop(stamp), pending[T.DEPTH.name].pop(stamp)
            if stamp not in recorded_maps:
                continue  # a frame the recording has no map of (dropped while perceiving)
            h.pub[T.COLOR.name].publish(color)
            h.pub[T.DEPTH.name].publish(depth)
            now = h.wait(T.SEMANTIC_MAP.name, lambda m, s=stamp: m.header.stamp == s)
            report.frames += 1
            when = f"frame at {stamp.seconds:.3f}"
            if now is None:
                report.differences.append(f"{when}: no map now")
                continue
            report.differences += [
                f"{when}: {d}" for d in map_differences(recorded_maps[stamp], now)
            ]


def replay_dialogue(
    items: Sequence[Recorded], report: ReplayReport, params: dict[str, Any]
) -> None:
    from sortbot.nodes.graph.reasoning import ReasoningNode

    recorded = [i.msg for i in items if i.topic is T.REPLY]
    first_map = next((i.msg for i in items if i.topic is T.SEMANTIC_MAP), None)
    if first_map is None:
        return
    now: list[rm.Reply] = []
    ids: dict[str, str] = {}  # recorded intention id -> this run's
    recorded_ids = [r.intention[0].id for r in recorded if r.intention]
    with _Harness(
        (ReasoningNode,), {**params, "no_learn": True, "state": None, "stale_after": 0}
    ) as h:

        def collect(until: int) -> None:
            while len(now) < until:
                msg = h.wait(T.REPLY.name)
                if msg is None:
                    return
                now.append(msg)
                if msg.intention and len(ids) < len(recorded_ids):
                    ids[recorded_ids[len(ids)]] = msg.intention[0].id

        h.pub[T.SEMANTIC_MAP.name].publish(first_map)
        collect(1)
        for item in items:
            if item.topic is T.SPEECH_TO_TEXT:
                h.pub[T.SPEECH_TO_TEXT.name].publish(item.msg)
                collect(len(now) + 1)
            elif item.topic is T.OUTCOME and item.msg.intention_id in ids:
                from dataclasses import replace

                h.pub[T.OUTCOME.name].publish(
                    replace(item.msg, intention_id=ids[item.msg.intention_id])
                )
                collect(len(now) + 1)
            elif item.topic is T.SEMANTIC_MAP and item.msg is not first_map:
                h.pub[T.SEMANTIC_MAP.name].publish(item.msg)
    wanted = [r for r in recorded if r.event in ("", "greeting", "outcome")]
    got = [r for r in now if r.event in ("", "greeting", "outcome")]
    report.turns = len(wanted)
    for k, (a, b) in enumerate(zip(wanted, got, strict=False)):
        ka, kb = _reply_key(a), _reply_key(b)
        if ka != kb:
            changed = [f for f in ka if ka[f] != kb[f]]
            report.differences.append(
                f"turn {k + 1} ({a.heard or a.event!r}): {', '.join(changed)} differ: {ka['text']!r} recorded, {kb['text']!r} now"
            )
    if len(got) != len(wanted):
        report.differences.append(f"{len(wanted)} robot turns recorded, {len(got)} now")


def replay(items: Sequence[Recorded], params: dict[str, Any] | None = None) -> ReplayReport:
    report = ReplayReport()
    replay_perception(items, report)
    replay_dialogue(items, report, dict(params or {}))
    return report
