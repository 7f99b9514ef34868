"""Speech tests need the 'speech' extra and espeak-ng; without them they skip with that reason."""

from __future__ import annotations

import importlib.util
import shutil

import pytest

HAVE_SPHINX = importlib.util.find_spec("pocketsphinx") is not None
HAVE_ESPEAK = shutil.which("espeak-ng") is not None

needs_asr = pytest.mark.skipif(
    not (HAVE_SPHINX and HAVE_ESPEAK),
    reason="needs the 'speech' extra (pip install '.[speech]') and espeak-ng (apt)",
)
needs_espeak = pytest.mark.skipif(not HAVE_ESPEAK, reason="needs espeak-ng (apt-get install)")
