"""Per-language speech settings are data, not branches on a language code (issue 11/12)."""

from __future__ import annotations

import pytest

from sortbot.speech.errors import SpeechError
from sortbot.speech.languages import LANGUAGES, speech_language


def test_every_language_says_how_its_words_split_and_join() -> None:
    assert speech_language("en").words("Put the left-hand one!") == (
        "put",
        "the",
        "left",
        "hand",
        "one",
    )
    assert speech_language("en").joiner == " " and speech_language("zh").joiner == ""
    assert set(LANGUAGES) >= {"en", "zh"}


def test_chinese_is_split_into_words_of_characters() -> None:
    pytest.importorskip("jieba")
    words = speech_language("zh").words("把红苹果放进篮子。")
    assert words and all(w.isalpha() for w in words) and "".join(words) == "把红苹果放进篮子"


def test_an_unknown_language_is_one_line() -> None:
    with pytest.raises(SpeechError) as err:
        speech_language("fr")
    assert "'fr'" in str(err.value) and "\n" not in str(err.value)
