"""The same node graph in one process, on the in-process bus: what ``sortbot run --record
FILE.mcap`` runs, and what replay and the tests drive."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from sortbot.lifecycle import Lifecycle
from sortbot.nodes.bus import LocalBus
from sortbot.nodes.config import LaunchConfig
from sortbot.nodes.launch import FINISHER
from sortbot.nodes.node import Node
from sortbot.nodes.record import McapSink
from sortbot.scene.xml_io import write_text_atomic


class Graph(Lifecycle):
    """Every node of ``config`` on one :class:`LocalBus` (hosts are ignored)."""

    def __init__(self, config: LaunchConfig, sink: McapSink | None = None) -> None:
        self.config = config
        self.bus = LocalBus()
        self.sink = sink
        self.nodes: list[Node] = []

    def setup(self) -> None:
        from sortbot.nodes.registry import NODES

        if self.sink is not None:
            self.bus.taps.append(self.sink.write)
        try:
            for spec in self.config.nodes:
                node = NODES[spec.name](self.bus, spec.params)
                self.nodes.append(node)
                node.setup()
        except BaseException:
            self.shutdown()
            raise

    def node(self, name: str) -> Node:
        return next(n for n in self.nodes if n.name == name)

    def wait(self, timeout: float | None = None) -> str | None:
        """Until the finishing node is done (or a node failed); the failure, if any."""
        end = None if timeout is None else time.monotonic() + timeout
        while end is None or time.monotonic() < end:
            for n in self.nodes:
                if n.done.wait(0.0) and (n.name == FINISHER or n.failed):
                    return n.failed and f"{n.name}: {n.failed}"
            time.sleep(0.1)
        return "timed out"

    def shutdown(self) -> None:
        for node in reversed(self.nodes):
            node.shutdown()
        self.nodes.clear()
        if self.sink is not None:
            self.sink.close()
            self.sink = None


def run_recorded(config: LaunchConfig, record: Path, out_json: Path | None) -> str | None:
    """``sortbot run --record FILE.mcap``: the graph in this process, every topic into the
    recording; ``out_json`` gets contracts §4's executed intentions and final world."""
    from sortbot.nodes import topics as T
    from sortbot.nodes.convert import msg_to_intention

    sink = McapSink(record)
    world_json = None
    if out_json is not None:
        world_json = out_json.with_name(f".{out_json.name}.world")
        config = config.with_params("world", json=str(world_json))
    executed: list[dict[str, Any]] = []
    graph = Graph(config, sink)

    def keep(topic: Any, msg: Any) -> None:
        if topic is T.OUTCOME:
            executed.append(
                {
                    "id": msg.intention_id,
                    "status": msg.status,
                    "placed": [o.object_id for o in msg.objects if o.placed],
                }
            )
        elif topic is T.INTENTION:
            executed.append({"id": msg.id, **msg_to_intention(msg).to_json()})

    graph.bus.taps.append(keep)
    try:
        with graph:
            failure = graph.wait()
    except BaseException:
        sink.abort()
        raise
    if out_json is not None and world_json is not None and world_json.is_file():
        objects = json.loads(world_json.read_text(encoding="utf-8"))["objects"]
        world_json.unlink()
        doc = {"intentions": executed, "objects": objects}
        write_text_atomic(out_json, json.dumps(doc, ensure_ascii=False, indent=1) + "\n")
    return failure
