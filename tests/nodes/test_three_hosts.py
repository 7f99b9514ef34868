"""The paper's three computers as three network namespaces joined by a bridge: the dialogue
completes end to end with the objects in the basket, and through a lossy link. Needs root and iproute2; cleans up even on failure."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

from sortbot import data_dir
from sortbot.nodes.config import load_config
from sortbot.nodes.registry import NODES
from tests.nodes.conftest import needs_dds
from tests.nodes.test_graph import PAPER

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "three_hosts.sh"

pytestmark = [
    needs_dds,
    pytest.mark.slow,
    pytest.mark.skipif(
        os.geteuid() != 0 or shutil.which("ip") is None, reason="needs root and iproute2 (ip netns)"
    ),
]


@pytest.fixture
def hosts() -> Any:
    subprocess.run(["bash", str(SCRIPT), "up"], check=True, timeout=30)
    try:
        yield
    finally:
        subprocess.run(["bash", str(SCRIPT), "down"], check=False, timeout=30)


def test_three_hosts_dialogue_end_to_end(hosts: None, tmp_path: Path) -> None:
    from sortbot.nodes.launch import Supervisor, supervise

    script = tmp_path / "paper.txt"
    script.write_text("\n".join(PAPER) + "\n")
    config = load_config(data_dir() / "launch" / "three-hosts.toml", frozenset(NODES))
    config = config.with_params("world", json=str(tmp_path / "world.json"))
    config = config.with_params(
        "speech_recognition", script=str(script), transcript=str(tmp_path / "turns.json")
    )
    config = config.with_params(
        "interactive_reasoning", no_learn=True, state=str(tmp_path / "reasoning.json")
    )
    config = config.with_params("manipulator_control", executed=str(tmp_path / "executed.json"))
    said: list[str] = []
    sup = Supervisor(config, say=said.append)

    code = supervise(sup, timeout=500)
    assert code == 0, said
    where = {o["id"]: o["in"] for o in json.loads((tmp_path / "world.json").read_text())["objects"]}
    assert where[4] == where[5] == 7
    turns = json.loads((tmp_path / "turns.json").read_text())
    assert turns[-1]["text"].startswith("done:")


def test_three_hosts_dialogue_through_a_lossy_link(hosts: None, tmp_path: Path) -> None:
    """30% loss and 100 ms delay on the dialogue host's link: the task still completes."""
    from sortbot.nodes.launch import Supervisor, supervise

    if subprocess.run(["bash", str(SCRIPT), "has-netem"], check=False, timeout=30).returncode:
        pytest.skip("this kernel has no netem qdisc (tc qdisc ... netem is refused)")

    subprocess.run(
        ["bash", str(SCRIPT), "netem", "sb-dialogue", "30", "100ms"], check=True, timeout=30
    )
    script = tmp_path / "paper.txt"
    script.write_text("\n".join(PAPER) + "\n")
    config = load_config(data_dir() / "launch" / "three-hosts.toml", frozenset(NODES))
    config = config.with_params("world", json=str(tmp_path / "world.json"))
    config = config.with_params("speech_recognition", script=str(script))
    config = config.with_params("interactive_reasoning", no_learn=True, stale_after=0.0)
    said: list[str] = []
    assert supervise(Supervisor(config, say=said.append), timeout=600) == 0, said
    where = {o["id"]: o["in"] for o in json.loads((tmp_path / "world.json").read_text())["objects"]}
    assert where[4] == where[5] == 7
