"""What differs between languages for speech, as data: one :class:`SpeechLanguage` per code.

How a text splits into the recogniser's words, how words join back into a text, whether a
word is replaced at word boundaries, and which recogniser model and Piper voice (if any) a
registry package ships. A third language is one more entry, never a branch on its code.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

from sortbot.speech.errors import SpeechError

if TYPE_CHECKING:
    from sortbot.language.zh.dictionary import Segmenter

Tokens = tuple[str, ...]


def _latin_words(text: str) -> Tokens:
    """Lower-case letters and apostrophes; a hyphen splits words.

    >>> _latin_words("Put the left-hand one, please!")
    ('put', 'the', 'left', 'hand', 'one', 'please')
    """
    return tuple(re.findall(r"[a-z]+(?:'[a-z]+)*", text.lower().replace("-", " ")))


def _chinese_words(text: str) -> Tokens:
    """jieba-sized words of Chinese characters (what a Mandarin dictionary holds), cut as the
    dialogue cuts them."""
    return tuple(w for w, _ in _segmenter().cut(text) if re.fullmatch(r"[\u4e00-\u9fff]+", w))


@cache
def _segmenter() -> Segmenter:
    # Our segmenter over jieba's dictionary, loaded from the cache in ~50 ms; jieba's own
    # default one builds a half-million-entry dict (0.7 s, 4 s under load) on first use.
    from sortbot.language.zh.dictionary import Segmenter, load_table

    return Segmenter(load_table(), {})


@dataclass(frozen=True)
class SpeechLanguage:
    code: str
    words: Callable[[str], Tokens]  # a text as the recogniser's words
    joiner: str  # between words when a hypothesis is written as text
    word_boundaries: bool  # a word is replaced only as a whole word (\b); else as a substring
    stock_model: str | None  # the recogniser model a registry package ships (PocketSphinx's)
    piper_voice: bool  # the Piper voice package speaks it


LANGUAGES = {
    "en": SpeechLanguage("en", _latin_words, " ", True, "en-us", True),
    "zh": SpeechLanguage("zh", _chinese_words, "", False, None, False),
}


def speech_language(code: str) -> SpeechLanguage:
    """The speech settings of a language; an unknown code is one clear line."""
    try:
        return LANGUAGES[code]
    except KeyError:
        known = ", ".join(sorted(LANGUAGES))
        raise SpeechError(
            "bad_path", f"no speech settings for language {code!r} ({known})"
        ) from None
