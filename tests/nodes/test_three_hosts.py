"""The paper's three computers as three network namespaces joined by a bridge: the dialogue
completes end to end with the objects in the basket; one host's link cut for 5 s is noticed
and recovered from; and through a lossy link. Needs root and iproute2; cleans up even on
failure."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from sortbot import data_dir
from sortbot.nodes.config import LaunchConfig, load_config
from sortbot.nodes.registry import NODES
from tests.nodes.conftest import PAPER, needs_dds, scripted

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "three_hosts.sh"
CUT = 5.0  # s a host's link is down (the figure)

pytestmark = [
    needs_dds,
    pytest.mark.slow,
    pytest.mark.skipif(
        os.geteuid() != 0 or shutil.which("ip") is None, reason="needs root and iproute2 (ip netns)"
    ),
]


def _hosts_script(*args: str, check: bool = True) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(["bash", str(SCRIPT), *args], check=check, timeout=60)


@pytest.fixture
def hosts() -> Any:
    probe = subprocess.run(
        ["ip", "netns", "add", "sb-permission-probe"], capture_output=True, text=True, timeout=30
    )
    if probe.returncode != 0:  # a container without CAP_SYS_ADMIN: no namespaces to make
        pytest.skip(f"network namespaces are not permitted here ({probe.stderr.strip()})")
    subprocess.run(["ip", "netns", "del", "sb-permission-probe"], check=False, timeout=30)
    _hosts_script("up")
    try:
        yield
    finally:
        _hosts_script("down", check=False)


def _three_hosts(tmp_path: Path) -> LaunchConfig:
    config = load_config(data_dir() / "launch" / "three-hosts.toml", frozenset(NODES))
    return scripted(config, tmp_path)


def _where(tmp_path: Path) -> dict[int, int | None]:
    return {o["id"]: o["in"] for o in json.loads((tmp_path / "world.json").read_text())["objects"]}


def _journal(tmp_path: Path) -> dict[str, Any]:
    try:
        doc = json.loads((tmp_path / "reasoning.json").read_text())
    except (OSError, ValueError):  # not written yet, or being replaced
        return {}
    return doc if isinstance(doc, dict) else {}


def test_three_hosts_dialogue_end_to_end(hosts: None, tmp_path: Path) -> None:
    from sortbot.nodes.launch import Supervisor, supervise

    said: list[str] = []
    code = supervise(Supervisor(_three_hosts(tmp_path), say=said.append), timeout=500)
    assert code == 0, said
    where = _where(tmp_path)
    assert where[4] == where[5] == 7
    turns = json.loads((tmp_path / "turns.json").read_text())
    assert turns[-1]["text"].startswith("done:")


def _cut_when(
    tmp_path: Path, when: Callable[[dict[str, Any]], bool], host: str, log: list[str]
) -> threading.Thread:
    """Cut ``host``'s link for CUT s once the reasoning node's journal satisfies ``when`` (the
    test process is outside the namespaces, so it reads what the node wrote, not the bus)."""

    def watch() -> None:
        deadline = time.monotonic() + 400
        while time.monotonic() < deadline:
            if when(_journal(tmp_path)):
                log.append(f"cut {host}")
                _hosts_script("cut", host, str(CUT), check=False)
                log.append(f"restored {host}")
                return
            time.sleep(0.1)

    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    return thread


def test_three_hosts_links_cut_for_5_s(hosts: None, tmp_path: Path) -> None:
    """The camera's host cut off mid-dialogue: the robot says its view is stale, the user's
    line said meanwhile is said again once the maps return, the dialogue goes on. Then the
    dialogue's host cut off while the arm moves: the arm (on its own host with its control
    and planner) finishes, the outcome reaches the reasoning node when the link is back, is
    told once, and nothing is executed twice."""
    from sortbot.nodes.launch import Supervisor, supervise

    # A person takes a moment between an answer and the next line: the dialogue is still
    # under way (needing a fresh view) while the camera's host is away.
    config = _three_hosts(tmp_path).with_params("speech_recognition", pace=1.5)
    config = config.with_params("interactive_reasoning", stale_after=3.0)
    log: list[str] = []
    camera_cut = _cut_when(tmp_path, lambda j: PAPER[1] in j.get("heard", []), "sb-perception", log)
    arm_cut = _cut_when(
        tmp_path,
        lambda j: j.get("waiting") is not None and "restored sb-perception" in log,
        "sb-dialogue",
        log,
    )
    said: list[str] = []
    code = supervise(Supervisor(config, say=said.append), timeout=600)
    camera_cut.join(timeout=30)
    arm_cut.join(timeout=30)
    assert log == ["cut sb-perception", "restored sb-perception", "cut sb-dialogue",
                   "restored sb-dialogue"], log  # fmt: skip
    assert code == 0, said
    turns = json.loads((tmp_path / "turns.json").read_text())
    texts = [t["text"] for t in turns]
    asked = next(i for i, t in enumerate(texts) if "How many" in t)  # the answer to PAPER[1]
    # noticed after the cut began (the cut followed that answer), recovered after it
    stale = next(i for i in range(asked, len(texts)) if "cannot see the table" in texts[i])
    assert any("can see the table again" in t for t in texts[stale:]), texts
    assert texts[-1].startswith("done:"), texts
    assert sum(t.startswith("done:") for t in texts) == 1, texts  # the outcome told once
    where = _where(tmp_path)
    assert where[4] == where[5] == 7
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert sorted(executed.values()) == ["done", "done"], executed  # each apple moved once


def test_three_hosts_dialogue_through_a_lossy_link(hosts: None, tmp_path: Path) -> None:
    """30% loss (and 100 ms delay, where the kernel has netem) on the dialogue host's link:
    the task still completes. Without netem (this machine's kernel has no netem, no gact
    action, no prio qdisc, no iptables) the loss is Cyclone's own: 30% of the dialogue
    host's outgoing packets dropped before they are sent; the delay cannot be made here."""
    from sortbot.nodes.launch import Supervisor, supervise

    config = _three_hosts(tmp_path).with_params("interactive_reasoning", stale_after=0.0)
    if _hosts_script("has-netem", check=False).returncode == 0:
        _hosts_script("netem", "sb-dialogue", "30", "100ms")
    else:
        config = _lossy(config, "dialogue", 0.3)
    said: list[str] = []
    assert supervise(Supervisor(config, say=said.append), timeout=600) == 0, said
    where = _where(tmp_path)
    assert where[4] == where[5] == 7
    executed = json.loads((tmp_path / "executed.json").read_text())["sequences"]
    assert sorted(executed.values()) == ["done", "done"], executed  # retransmitted, not redone


def _lossy(config: LaunchConfig, host: str, loss: float) -> LaunchConfig:
    """``config`` with every node of ``host`` dropping ``loss`` of its outgoing packets."""
    from dataclasses import replace

    nodes = tuple(
        replace(n, host=replace(n.host, loss=loss)) if n.host.name == host else n
        for n in config.nodes
    )
    assert any(n.host.loss for n in nodes), f"no node on host {host}"
    return LaunchConfig(nodes, config.discovery)
