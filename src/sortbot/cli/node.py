"""``sortbot node NAME [--param KEY=VALUE ...] [--interface IF] [--peer ADDR ...]``: one node of
the paper's Fig. 2 (or the simulated world) as a process on ROS 2-compatible DDS (contracts §4).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from sortbot.cli.errors import fail


def add_discovery_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--interface", default="lo", help="network interface DDS uses (default lo)")
    p.add_argument(
        "--peer",
        action="append",
        help="address of a peer to discover (repeatable; default 127.0.0.1)",
    )
    p.add_argument(
        "--domain", type=int, default=None, help="DDS domain id (default $ROS_DOMAIN_ID, else 0)"
    )
    p.add_argument(
        "--loss",
        type=float,
        default=0.0,
        help="fault tests: share of outgoing packets to drop (0 <= LOSS < 1; default 0)",
    )


def add_parser(sub: Any) -> None:
    p = sub.add_parser("node", help="run one node of the robot (Fig. 2) on DDS")
    from sortbot.nodes.registry import NODES

    p.add_argument("name", choices=tuple(NODES), help="which node")
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a node parameter (VALUE is JSON, or a plain string)",
    )
    add_discovery_options(p)


def parse_params(items: list[str]) -> dict[str, Any]:
    """``KEY=VALUE`` pairs; VALUE as JSON when it parses, else as the string it is.

    >>> parse_params(["seed=3", "scene=data/x.xml", 'peers=["a"]'])
    {'seed': 3, 'scene': 'data/x.xml', 'peers': ['a']}
    """
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"--param {item!r}: expected KEY=VALUE")
        try:
            out[key] = json.loads(value)
        except ValueError:
            out[key] = value
    return out


def _fail(message: str) -> int:
    return fail("sortbot node", message)  # bad input: exit 2 (cli/errors.py)


def run(args: argparse.Namespace) -> int:
    from sortbot.nodes.deps import require_dds
    from sortbot.nodes.errors import NodesError

    try:
        params = parse_params(args.param)
        require_dds()
        from sortbot.nodes.dds import Discovery, default_domain
        from sortbot.nodes.process import run_node

        if not 0.0 <= args.loss < 1.0:
            raise ValueError(f"--loss {args.loss}: a share in [0, 1)")
        discovery = Discovery(
            args.interface,
            tuple(args.peer or ("127.0.0.1",)),
            default_domain() if args.domain is None else args.domain,
            loss=args.loss,
        )
        return run_node(args.name, params, discovery)
    except (ValueError, NodesError) as err:
        return _fail(str(err))
