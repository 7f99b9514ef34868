"""Errors of the node layer; each carries a ``kind`` so the sentence a user sees is chosen by it."""

from __future__ import annotations

from typing import Literal

from sortbot.errors import SortbotError

NodesErrorKind = Literal[
    "codec",  # bytes that are not a valid message of the topic's type
    "config",  # a launch configuration that cannot be used
    "transport",  # the middleware refused something (participant, topic, QoS)
    "record",  # an MCAP file that cannot be written or read
    "duplicate",  # an intention that was already executed
]


class NodesError(SortbotError):
    """A failure of the node layer, with its kind."""

    def __init__(self, kind: NodesErrorKind, message: str) -> None:
        super().__init__(message)
        self.kind: NodesErrorKind = kind
