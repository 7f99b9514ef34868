"""Fixtures every test package may use: where the repository's user-facing data lives."""

from __future__ import annotations

from pathlib import Path

import pytest

# The repository's own data for users and tests (evaluation sets, held-out sets, scenes): not
# part of the installed package, whose runtime data is ``sortbot.data_dir()``.
REPO_DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="session")
def repo_data() -> Path:
    """``data/`` at the repository root (``data/eval``, ``data/heldout``, ``data/scenes``)."""
    return REPO_DATA
