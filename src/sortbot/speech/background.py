"""The background unigrams: the most frequent words of PocketSphinx's stock en-us model.

They give out-of-domain speech a path of its own in the domain model (a general word loop)
instead of forcing it into an in-domain sentence.
"""

from __future__ import annotations

import heapq
import math
import re
from collections.abc import Iterable
from pathlib import Path

from sortbot.speech.errors import SpeechError, missing_extra

TOP_WORDS = 5000
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")


def stock_model_dir() -> Path:
    try:
        import pocketsphinx
    except ImportError as err:
        raise missing_extra(err.name or "pocketsphinx") from None
    return Path(pocketsphinx.get_model_path()) / "en-us"


def background_unigrams(words: Iterable[str], top: int = TOP_WORDS) -> dict[str, float]:
    """word -> unigram probability in the stock model, for the ``top`` most probable ``words``."""
    import pocketsphinx as ps

    lm_path = stock_model_dir() / "en-us.lm.bin"
    config, logmath = ps.Config(), ps.LogMath()  # kept alive: the model points into them
    try:
        lm = ps.NGramModel(config, logmath, str(lm_path))
    except (RuntimeError, OSError, ValueError) as err:
        raise SpeechError("no_model", f"{lm_path}: cannot read the stock model ({err})") from None
    ln_base = math.log(float(config["logbase"]) if "logbase" in config else 1.0001)
    scored = []
    for w in words:
        if _WORD.fullmatch(w):
            scored.append((lm.prob([w]), w))
    best = heapq.nlargest(top, scored)
    return {w: math.exp(v * ln_base) for v, w in best}
