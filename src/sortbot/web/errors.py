"""Errors of the web console; ``kind`` chooses the sentence the page or the command shows."""

from __future__ import annotations

from typing import Literal

from sortbot.errors import SortbotError

WebErrorKind = Literal["address", "token", "static", "graph"]


class WebError(SortbotError):
    """The console cannot start or serve (one line for the user)."""

    def __init__(self, message: str, kind: WebErrorKind) -> None:
        super().__init__(message)
        self.kind = kind
