"""The paper's dialogue end to end through the node graph: in one process and as processes,
with the reasoning node killed mid-dialogue; objects in the basket checked in the world."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from sortbot.nodes.config import LaunchConfig, default_config
from sortbot.nodes.launch import Start
from tests.nodes.conftest import PAPER, needs_dds, scripted

pytest.importorskip("pybullet", reason="the world node needs the sim extra")


@pytest.fixture
def configured(tmp_path: Path) -> LaunchConfig:
    return scripted(default_config(), tmp_path)


def _in_basket(tmp_path: Path) -> dict[int, int | None]:
    doc = json.loads((tmp_path / "world.json").read_text())
    return {o["id"]: o["in"] for o in doc["objects"]}


@pytest.mark.slow
def test_paper_dialogue_in_one_process(configured: LaunchConfig, tmp_path: Path) -> None:
    from sortbot.nodes.embedded import Graph
    from sortbot.nodes.record import McapSink

    recording = tmp_path / "run.mcap"
    with Graph(configured, McapSink(recording)) as graph:
        assert graph.wait(timeout=400) is None
    where = _in_basket(tmp_path)
    assert where[4] == where[5] == 7
    assert [o for o, c in where.items() if c is not None] == [4, 5]
    turns = json.loads((tmp_path / "turns.json").read_text())
    assert (
        turns[-2]["act"] == "execute" and len(turns[-2]["intention"]["objects"]) == 2
    )  # perceived ids
    assert turns[-1]["text"].startswith("done:")
    _replay_finds_no_difference_but_a_changed_reply(recording, tmp_path)


def _replay_finds_no_difference_but_a_changed_reply(recording: Path, tmp_path: Path) -> None:
    from dataclasses import replace

    from sortbot.nodes import topics as T
    from sortbot.nodes.record import McapSink, read_recording
    from sortbot.nodes.replay import replay

    items = list(read_recording(recording))
    report = replay(items)
    assert report.same, report.differences
    assert report.frames >= 1 and report.turns == 9
    changed = tmp_path / "changed.mcap"
    sink = McapSink(changed)
    for item in items:
        msg = item.msg
        if item.topic is T.REPLY and msg.heard == PAPER[2]:
            msg = replace(msg, text="How many?")
        sink.write(item.topic, msg)
    sink.close()
    report = replay(list(read_recording(changed)))
    assert len(report.differences) == 1 and "'How many?' recorded" in report.differences[0]


@dataclass
class Supervised:
    """What a supervised run of the graph said, and whether its fault was injected."""

    code: int
    said: list[str]
    killed: bool


def supervise_killing(
    config: LaunchConfig,
    topic: Any,
    when: Callable[[Any], bool],
    victim: str,
    pause: float = 0.0,
    start: Start = "spawn",
) -> Supervised:
    """Run the graph as processes (spawned, or forked by the fork server); the first
    ``topic`` message for which ``when`` holds gets ``victim`` killed (SIGKILL, ``pause`` s
    later), as a crash would."""
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes.launch import Supervisor, supervise
    from sortbot.nodes.node import Direct

    said: list[str] = []
    sup = Supervisor(config, say=said.append, start_method=start)
    killed = threading.Event()
    watcher = DdsBus()

    def on_message(msg: Any) -> None:
        if when(msg) and not killed.is_set():
            killed.set()
            time.sleep(pause)
            os.kill(sup.pid(victim), signal.SIGKILL)

    watcher.subscribe(topic, Direct(), on_message)
    try:
        code = supervise(sup, timeout=400)
    finally:
        watcher.close()
    return Supervised(code, said, killed.is_set())


@needs_dds
@pytest.mark.slow
def test_launch_survives_reasoning_killed_mid_dialogue(
    configured: LaunchConfig, tmp_path: Path
) -> None:
    from sortbot.nodes import topics as T

    run = supervise_killing(  # mid-dialogue: once the quantity was asked; nodes forked
        configured,
        T.REPLY,
        lambda m: m.heard == PAPER[2],
        "interactive_reasoning",
        pause=0.3,
        start="fork",
    )
    assert run.killed
    assert run.code == 0, run.said
    assert any("interactive_reasoning died (signal 9)" in s for s in run.said)
    assert any("interactive_reasoning restarted" in s for s in run.said)
    where = _in_basket(tmp_path)
    assert where[4] == where[5] == 7
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert sorted(executed.values()) == ["done", "done"]  # one sequence per apple, once each


@needs_dds
@pytest.mark.slow
def test_control_killed_mid_motion_stops_and_is_not_redone(
    configured: LaunchConfig, tmp_path: Path
) -> None:
    from sortbot.nodes import topics as T

    config = configured.with_params("world", realtime=1.0)  # the arm at its own pace
    run = supervise_killing(  # mid-motion
        config, T.ARM_STATUS, lambda m: m.state == "running" and m.step >= 2, "manipulator_control"
    )
    assert run.killed
    assert run.code == 0, run.said
    assert any("manipulator_control died (signal 9)" in s for s in run.said)
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert list(executed.values()) == ["interrupted"]  # reported, never run again
    turns = json.loads((tmp_path / "turns.json").read_text())
    assert "interrupted while moving" in turns[-1]["text"]
    where = _in_basket(tmp_path)
    assert where[4] != 7 or where[5] != 7  # the task was not silently finished
