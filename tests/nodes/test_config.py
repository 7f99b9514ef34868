"""The launch description: defaults, hosts, parameters, and one clear line for each mistake."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sortbot.nodes.config import DEFAULT_NODES, default_config, load_config, parse_config
from sortbot.nodes.dds import Discovery
from sortbot.nodes.errors import NodesError
from sortbot.nodes.launch import node_command

KNOWN = frozenset(DEFAULT_NODES)


def test_default_runs_every_node_on_loopback() -> None:
    config = default_config()
    assert [n.name for n in config.nodes] == list(DEFAULT_NODES)
    assert config.discovery.interface == "lo"
    assert config.discovery.peers == ("127.0.0.1",)


def test_hosts_params_and_only() -> None:
    doc = {
        "discovery": {"peers": ["10.77.0.1", "10.77.0.2"]},
        "hosts": {"a": {"netns": "sb-a", "address": "10.77.0.1", "interface": "veth-a"}},
        "node": [{"name": "object_recognition", "host": "a", "params": {"models": "m"}}],
        "only": ["object_recognition", "cloud_collection"],
    }
    config = parse_config(doc, "test.toml", KNOWN)
    assert [n.name for n in config.nodes] == ["cloud_collection", "object_recognition"]
    rec = config.nodes[1]
    assert rec.host.netns == "sb-a" and rec.params == {"models": "m"}
    cmd = node_command(rec, config, python="py")
    assert cmd[:5] == ["ip", "netns", "exec", "sb-a", "py"]
    assert cmd[cmd.index("--interface") + 1] == "veth-a"
    assert cmd.count("--peer") == 2 and 'models="m"' in cmd


@pytest.mark.parametrize(
    ("doc", "message"),
    [
        ({"node": [{"name": "vision"}]}, "unknown node 'vision'"),
        ({"node": [{"name": "world", "host": "far"}]}, "unknown host 'far'"),
        ({"node": [{"host": "local"}]}, "every [[node]] needs a name"),
        ({"node": {"name": "world"}}, "array of tables"),
        ({"discovery": {"peers": "10.0.0.1"}}, "discovery.peers must be a list"),
        ({"only": ["world", "eyes"]}, "unknown node 'eyes' in 'only'"),
    ],
)
def test_mistakes_are_named(doc: dict[str, object], message: str) -> None:
    with pytest.raises(NodesError, match=re.escape(message)) as err:
        parse_config(doc, "x.toml", KNOWN)
    assert err.value.kind == "config"


def test_bad_files(tmp_path: Path) -> None:
    with pytest.raises(NodesError, match="no such launch configuration"):
        load_config(tmp_path / "none.toml", KNOWN)
    bad = tmp_path / "bad.toml"
    bad.write_text("[[node]\nname = 1\n")
    with pytest.raises(NodesError, match="not valid TOML"):
        load_config(bad, KNOWN)


def test_a_lossy_host_for_fault_tests() -> None:
    from sortbot.nodes.dds import Discovery, discovery_config

    doc = {
        "hosts": {"a": {"netns": "sb-a", "interface": "veth-a", "loss": 0.3}},
        "node": [{"name": "world", "host": "a"}],
    }
    config = parse_config(doc, "t.toml", KNOWN)
    world = next(n for n in config.nodes if n.name == "world")
    assert config.discovery_for(world.host).loss == 0.3
    assert node_command(world, config)[-2:] == ["--loss", "0.3"]
    assert "<XmitLossiness>300</XmitLossiness>" in discovery_config(Discovery(loss=0.3))
    assert "XmitLossiness" not in discovery_config(Discovery())
    other = next(n for n in config.nodes if n.name == "cloud_collection")
    assert "--loss" not in node_command(other, config)
    for bad in (1.0, -0.1, "x"):
        doc["hosts"]["a"]["loss"] = bad  # type: ignore[index]
        with pytest.raises(NodesError, match=r"hosts\.a\.loss must be a share in \[0, 1\)"):
            parse_config(doc, "t.toml", KNOWN)


def test_domain_comes_from_ros_domain_id(monkeypatch: pytest.MonkeyPatch) -> None:
    """As in ROS 2: ROS_DOMAIN_ID picks the domain, unset is 0, anything else is bad input."""
    monkeypatch.setenv("ROS_DOMAIN_ID", "17")
    assert Discovery().domain_id == 17
    monkeypatch.delenv("ROS_DOMAIN_ID")
    assert Discovery().domain_id == 0
    for bad in ("seven", "-1", "233"):
        monkeypatch.setenv("ROS_DOMAIN_ID", bad)
        with pytest.raises(NodesError, match="ROS_DOMAIN_ID"):
            Discovery()
