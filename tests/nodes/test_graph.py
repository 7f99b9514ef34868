"""The paper's dialogue end to end through the node graph: in one process and as processes,
with the reasoning node killed mid-dialogue; objects in the basket checked in the world."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path
from typing import Any

import pytest

from sortbot.nodes.config import default_config
from tests.nodes.conftest import needs_dds

pytest.importorskip("pybullet", reason="the world node needs the sim extra")

PAPER = [
    "What is that on the production line?",
    "I want small green apples",
    "Grab three",
    "How many small green apples in the scene?",
    "Take two small green apples",
    "Put them into the right basket",
    "Yes",
]


def _configured(tmp_path: Path) -> Any:
    script = tmp_path / "paper.txt"
    script.write_text("\n".join(PAPER) + "\n")
    config = default_config()
    config = config.with_params("world", json=str(tmp_path / "world.json"))
    config = config.with_params(
        "speech_recognition", script=str(script), transcript=str(tmp_path / "turns.json")
    )
    config = config.with_params(
        "interactive_reasoning", no_learn=True, state=str(tmp_path / "reasoning.json")
    )
    return config.with_params("manipulator_control", executed=str(tmp_path / "executed.json"))


def _in_basket(tmp_path: Path) -> dict[int, int | None]:
    doc = json.loads((tmp_path / "world.json").read_text())
    return {o["id"]: o["in"] for o in doc["objects"]}


@pytest.mark.slow
def test_paper_dialogue_in_one_process(tmp_path: Path) -> None:
    from sortbot.nodes.embedded import Graph
    from sortbot.nodes.record import McapSink

    recording = tmp_path / "run.mcap"
    with Graph(_configured(tmp_path), McapSink(recording)) as graph:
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


@needs_dds
@pytest.mark.slow
def test_launch_survives_reasoning_killed_mid_dialogue(tmp_path: Path) -> None:
    from sortbot.nodes import topics as T
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes.launch import Supervisor, supervise
    from sortbot.nodes.node import Direct

    said: list[str] = []
    sup = Supervisor(_configured(tmp_path), say=said.append)
    killed = threading.Event()
    watcher = DdsBus()

    def on_reply(msg: Any) -> None:
        if msg.heard == PAPER[2] and not killed.is_set():  # mid-dialogue: the quantity asked
            killed.set()
            time.sleep(0.3)
            os.kill(sup.pid("interactive_reasoning"), signal.SIGKILL)

    watcher.subscribe(T.REPLY, Direct(), on_reply)
    try:
        code = supervise(sup, timeout=400)
    finally:
        watcher.close()
    assert killed.is_set()
    assert code == 0, said
    assert any("interactive_reasoning died (signal 9)" in s for s in said)
    assert any("interactive_reasoning restarted" in s for s in said)
    where = _in_basket(tmp_path)
    assert where[4] == where[5] == 7
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert sorted(executed.values()) == ["done", "done"]  # one sequence per apple, once each


@needs_dds
@pytest.mark.slow
def test_control_killed_mid_motion_stops_and_is_not_redone(tmp_path: Path) -> None:
    from sortbot.nodes import topics as T
    from sortbot.nodes.dds import DdsBus
    from sortbot.nodes.launch import Supervisor, supervise
    from sortbot.nodes.node import Direct

    config = _configured(tmp_path).with_params("world", realtime=1.0)  # the arm at its own pace
    said: list[str] = []
    sup = Supervisor(config, say=said.append)
    killed = threading.Event()
    watcher = DdsBus()

    def on_arm(msg: Any) -> None:
        if msg.state == "running" and msg.step >= 2 and not killed.is_set():  # mid-motion
            killed.set()
            os.kill(sup.pid("manipulator_control"), signal.SIGKILL)

    watcher.subscribe(T.ARM_STATUS, Direct(), on_arm)
    try:
        code = supervise(sup, timeout=400)
    finally:
        watcher.close()
    assert killed.is_set()
    assert code == 0, said
    assert any("manipulator_control died (signal 9)" in s for s in said)
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert list(executed.values()) == ["interrupted"]  # reported, never run again
    turns = json.loads((tmp_path / "turns.json").read_text())
    assert "interrupted while moving" in turns[-1]["text"]
    where = _in_basket(tmp_path)
    assert where[4] != 7 or where[5] != 7  # the task was not silently finished
