"""The launch description: which nodes, on which host, with which parameters (TOML).

```toml
[discovery]              # optional: loopback by default
interface = "lo"
peers = ["127.0.0.1"]

[hosts.perception]       # optional: a host is a network namespace here, or this machine
netns = "sortbot-a"
address = "10.77.0.1"

[[node]]
name = "object_recognition"
host = "perception"      # default: this machine
params = { models = "data/models" }
```

Every node not listed runs on this machine with its default parameters, unless ``only``
lists the nodes to start (then the others are someone else's, e.g. another machine's).
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from sortbot.nodes.dds import Discovery, default_domain
from sortbot.nodes.errors import NodesError

#: The graph of Fig. 2 plus the simulated world, in a start order that lets late joiners
#: find the latched topics they need.
DEFAULT_NODES = (
    "world",
    "cloud_collection",
    "object_recognition",
    "solution_parsing",
    "manipulator_control",
    "speech_synthesis",
    "interactive_reasoning",
    "speech_recognition",
)


@dataclass(frozen=True)
class Host:
    name: str
    netns: str | None = None  # None: this machine's own network
    address: str = "127.0.0.1"
    interface: str = "lo"
    loss: float = 0.0  # fault tests: share of the host's outgoing packets dropped


LOCAL = Host("local")


@dataclass(frozen=True)
class NodeSpec:
    name: str
    host: Host = LOCAL
    params: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class LaunchConfig:
    nodes: tuple[NodeSpec, ...]
    discovery: Discovery = field(default_factory=Discovery)

    def discovery_for(self, host: Host) -> Discovery:
        """Discovery as seen from ``host``: its interface, the configured peers."""
        d = self.discovery
        if host.netns is None:
            return replace(d, loss=host.loss) if host.loss else d
        return Discovery(host.interface, d.peers, d.domain_id, loss=host.loss)

    def with_params(self, name: str, **params: Any) -> LaunchConfig:
        """The same description with ``params`` added to node ``name``'s (None values skipped)."""
        extra = {k: v for k, v in params.items() if v is not None}
        nodes = tuple(
            NodeSpec(n.name, n.host, {**n.params, **extra}) if n.name == name else n
            for n in self.nodes
        )
        return LaunchConfig(nodes, self.discovery)


def default_config() -> LaunchConfig:
    return LaunchConfig(tuple(NodeSpec(n) for n in DEFAULT_NODES))


def _table(doc: Mapping[str, Any], key: str, where: str) -> Mapping[str, Any]:
    value = doc.get(key, {})
    if not isinstance(value, Mapping):
        raise NodesError("config", f"{where}: '{key}' must be a table")
    return value


def parse_config(doc: Mapping[str, Any], where: str, known: frozenset[str]) -> LaunchConfig:
    """A LaunchConfig from parsed TOML; NodesError("config") naming the first problem."""
    d = _table(doc, "discovery", where)
    peers = d.get("peers", ["127.0.0.1"])
    if not isinstance(peers, list) or not all(isinstance(p, str) for p in peers):
        raise NodesError("config", f"{where}: discovery.peers must be a list of addresses")
    discovery = Discovery(
        str(d.get("interface", "lo")), tuple(peers), int(d.get("domain", default_domain()))
    )
    hosts = {"local": LOCAL}
    for name, h in _table(doc, "hosts", where).items():
        if not isinstance(h, Mapping):
            raise NodesError("config", f"{where}: hosts.{name} must be a table")
        loss = h.get("loss", 0.0)
        if not isinstance(loss, int | float) or not 0.0 <= loss < 1.0:
            raise NodesError("config", f"{where}: hosts.{name}.loss must be a share in [0, 1)")
        hosts[name] = Host(
            name,
            h.get("netns"),
            str(h.get("address", "127.0.0.1")),
            str(h.get("interface", "lo")),
            float(loss),
        )
    listed = doc.get("node", [])
    if not isinstance(listed, list):
        raise NodesError("config", f"{where}: 'node' must be an array of tables ([[node]])")
    specs: dict[str, NodeSpec] = {}
    for entry in listed:
        if not isinstance(entry, Mapping) or not isinstance(entry.get("name"), str):
            raise NodesError("config", f"{where}: every [[node]] needs a name")
        name = entry["name"]
        if name not in known:
            raise NodesError(
                "config", f"{where}: unknown node {name!r} (known: {', '.join(sorted(known))})"
            )
        host = entry.get("host", "local")
        if host not in hosts:
            raise NodesError("config", f"{where}: node {name}: unknown host {host!r}")
        params = entry.get("params", {})
        if not isinstance(params, Mapping):
            raise NodesError("config", f"{where}: node {name}: params must be a table")
        specs[name] = NodeSpec(name, hosts[host], dict(params))
    only = doc.get("only")
    names = list(only) if isinstance(only, list) else list(DEFAULT_NODES)
    for name in names:
        if name not in known:
            raise NodesError("config", f"{where}: unknown node {name!r} in 'only'")
    order = [n for n in DEFAULT_NODES if n in names]
    return LaunchConfig(tuple(specs.get(n, NodeSpec(n)) for n in order), discovery)


def load_config(path: Path, known: frozenset[str]) -> LaunchConfig:
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise NodesError("config", f"{path}: no such launch configuration") from None
    except (OSError, UnicodeDecodeError) as err:
        raise NodesError("config", f"{path}: cannot read it ({err})") from None
    except tomllib.TOMLDecodeError as err:
        raise NodesError("config", f"{path}: not valid TOML ({err})") from None
    return parse_config(doc, str(path), known)
