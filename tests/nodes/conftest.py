"""Fixtures of the node tests: the dds extra or a clean skip."""

from __future__ import annotations

import pytest

from sortbot.nodes.deps import MISSING, dds_available

needs_dds = pytest.mark.skipif(not dds_available(), reason=MISSING)
