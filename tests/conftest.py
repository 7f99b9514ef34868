"""Fixtures every test package may use: where the repository's user-facing data lives, and the
``sortbot`` command run as a user runs it."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

# Each test run speaks DDS on a domain of its own (ROS 2's variable, inherited by the node
# processes the tests start), so two runs on one machine never hear each other's nodes.
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 200))

# The repository's own data for users and tests (evaluation sets, held-out sets, scenes): not
# part of the installed package, whose runtime data is ``sortbot.data_dir()``.
REPO_DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="session")
def repo_data() -> Path:
    """``data/`` at the repository root (``data/eval``, ``data/heldout``, ``data/scenes``)."""
    return REPO_DATA


#: Runs ``sortbot ARGS...`` in a fresh interpreter: (args..., stdin=, env=) -> the finished process.
Sortbot = Callable[..., subprocess.CompletedProcess[str]]


def _run_sortbot(
    *args: str, stdin: str = "", env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sortbot", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )


@pytest.fixture(scope="session")
def sortbot() -> Sortbot:
    """The ``sortbot`` command as a user types it (stdout, stderr and the exit code kept)."""
    return _run_sortbot
