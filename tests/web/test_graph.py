"""The console on the node graph (``sortbot serve --launch``): the page is the graph's user's
side. In one process (the graph's nodes on the in-process bus) and as processes over DDS, the
paper's dialogue typed in the console sorts the apples, checked in the world."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("starlette", reason="the web console tests need the 'web' extra")
pytest.importorskip("pybullet", reason="the world node needs the 'sim' extra")

from sortbot.nodes.config import LaunchConfig, default_config
from sortbot.web.protocol import Message
from tests.nodes.conftest import PAPER, needs_dds


def _config(tmp_path: Path) -> LaunchConfig:
    config = default_config().with_params("world", json=str(tmp_path / "world.json"))
    config = config.with_params(
        "interactive_reasoning", no_learn=True, state=str(tmp_path / "reasoning.json")
    )
    return config.with_params("manipulator_control", executed=str(tmp_path / "executed.json"))


class Seen:
    """Every message the bridge emitted, by type."""

    def __init__(self) -> None:
        self.messages: list[Message] = []
        self._lock = threading.Lock()

    def __call__(self, message: Message) -> None:
        with self._lock:
            self.messages.append(message)

    def of(self, kind: str) -> list[Message]:
        with self._lock:
            return [m for m in self.messages if m["type"] == kind]


def _where(tmp_path: Path) -> dict[int, int | None]:
    doc = json.loads((tmp_path / "world.json").read_text())
    return {o["id"]: o["in"] for o in doc["objects"]}


@pytest.mark.slow
def test_the_bridge_drives_the_graph_in_one_process(tmp_path: Path) -> None:
    from sortbot.nodes.embedded import Graph
    from sortbot.web.graph import GraphBridge, without_user_side

    config = without_user_side(_config(tmp_path))
    assert "speech_recognition" not in [n.name for n in config.nodes]  # the page is the user
    seen = Seen()
    with Graph(config) as graph:
        bridge = GraphBridge(config, "en", launch=False, bus=graph.bus)
        bridge.start(seen)
        try:
            replies = [bridge.say(line) for line in PAPER]
        finally:
            bridge.stop()
    assert seen.of("reply")[0]["reply"]["act"] == "greet"
    # per turn the reasoning trace, carried on the graph's reply message as in one process
    shown = {m["reply"]["text"]: m["trace"] for m in seen.of("reply")}
    what, want, three, _, two, basket, _ = (shown[r.text] for r in replies)
    assert what["case"] == "ask-what-1" and what["similarity"] > 0.5  # the retrieved case
    assert ["Obj_color", "green"] in want["filled"] and "Obj_qty" in want["missing"]
    assert three["map_match"] is not None and three["map_match"] < 1  # too few green apples
    assert "Des_name" in two["missing"] and basket["map_match"] == 1 and not basket["missing"]
    assert [r.act for r in replies][-1] == "execute"
    assert replies[-1].intention is not None and len(replies[-1].intention.objects) == 2
    outcome = seen.of("outcome")
    assert len(outcome) == 1 and outcome[0]["ok"], outcome
    assert outcome[0]["text"].startswith("done:") and len(outcome[0]["placed"]) == 2
    rows = seen.of("objects")[-1]["objects"]
    assert sum(r["name"] == "apple" for r in rows) == 5  # the table the page shows
    for kind in ("camera", "cloud", "arm", "world"):
        assert seen.of(kind), kind
    arms = {json.dumps(m, sort_keys=True) for m in seen.of("arm")}
    assert len(arms) > 2  # the arm moved on the page
    where = _where(tmp_path)
    assert where[4] == where[5] == 7


@needs_dds
@pytest.mark.slow
def test_serve_launch_runs_the_graph_as_processes(tmp_path: Path) -> None:
    from websockets.sync.client import connect
    from websockets.typing import Origin

    from sortbot.web.app import WebConsole
    from sortbot.web.graph import GraphBridge

    bridge = GraphBridge(_config(tmp_path), "en", launch=True)
    with WebConsole(bridge, "en", "127.0.0.1", 0) as web:
        assert web.wait_started(300), "the graph did not greet"
        port = web.access.port
        got: list[dict[str, Any]] = []
        with connect(
            f"ws://127.0.0.1:{port}/ws",
            origin=Origin(f"http://127.0.0.1:{port}"),
            max_size=None,
            open_timeout=30,
        ) as ws:
            for line in PAPER:
                _turn(ws, line, got)
    outcome = [m for m in got if m["type"] == "outcome"]
    assert outcome and outcome[-1]["ok"], got[-5:]
    assert outcome[-1]["text"].startswith("done:")
    assert any(m["type"] == "camera" for m in got)
    # the console's page stopped the graph (every process) on leaving the with-block
    where = _where(tmp_path)
    assert where[4] == where[5] == 7


def _turn(ws: Any, line: str, got: list[dict[str, Any]]) -> None:
    """Say ``line`` and read until the console says its turn is over (not busy)."""
    ws.send(json.dumps({"type": "say", "text": line}))
    ours = False
    end = time.monotonic() + 300
    while time.monotonic() < end:
        m = json.loads(ws.recv(timeout=300))
        got.append(m)
        if m["type"] == "turn" and m["text"] == line:
            ours = True
        elif m["type"] == "refused":  # still busy with something before: say it again
            time.sleep(0.5)
            ws.send(json.dumps({"type": "say", "text": line}))
        elif ours and m["type"] == "status" and not m["busy"]:
            return
    raise AssertionError(f"no end to the turn {line!r}")
