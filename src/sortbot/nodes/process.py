"""One node as a process (``sortbot node NAME``): on the DDS bus until it is done, or until
SIGINT/SIGTERM, then shut down cleanly."""

from __future__ import annotations

import logging
import signal
import sys
import threading
from collections.abc import Mapping
from typing import Any

from sortbot.errors import SortbotError
from sortbot.nodes.dds import DdsBus, Discovery
from sortbot.nodes.registry import NODES


def run_node(name: str, params: Mapping[str, Any], discovery: Discovery) -> int:
    """Run node ``name``; 0 when it finished its work or was stopped, 1 if it failed."""
    logging.basicConfig(level=logging.INFO, format=f"{name}: %(message)s", stream=sys.stderr)
    stop = threading.Event()

    def on_signal(signum: int, _: Any) -> None:
        stop.set()

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    bus = DdsBus(discovery)
    node = NODES[name](bus, params)
    try:
        try:
            node.setup()
        except Exception as err:  # a node that cannot start says why in one line
            logging.getLogger("sortbot.nodes").debug("setup failed", exc_info=True)
            why = (
                str(err)
                if isinstance(err, SortbotError | ValueError)
                else f"{type(err).__name__}: {err}"
            )
            print(f"sortbot node {name}: cannot start: {why}", file=sys.stderr)
            return 2 if isinstance(err, ValueError) else 1
        while not stop.is_set() and not node.done.wait(0.1):
            pass
    finally:
        node.shutdown()
        bus.close()
    if node.failed:
        print(f"sortbot node {name}: {node.failed}", file=sys.stderr)
        return 1
    return 0
