"""The explicit lifecycle every device-like object follows (py_trees style): ``__init__`` only
stores configuration, ``setup()`` acquires (simulator, bus, threads), ``shutdown()`` releases and
is idempotent; used as a context manager, ``with`` calls both."""

from __future__ import annotations

from abc import ABC, abstractmethod
from types import TracebackType
from typing import Self


class Lifecycle(ABC):
    @abstractmethod
    def setup(self) -> None:
        """Acquire what the object needs to work."""

    @abstractmethod
    def shutdown(self) -> None:
        """Release it again (safe to call twice)."""

    def __enter__(self) -> Self:
        self.setup()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.shutdown()
