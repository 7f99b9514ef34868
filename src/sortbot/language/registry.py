"""Choose a language implementation by its code."""

from __future__ import annotations

import importlib

from sortbot.language.base import Language
from sortbot.language.errors import LanguageError
from sortbot.language.lexicon import Lexicon

#: code -> (module, class); a new language is one more entry.
LANGUAGES = {
    "en": ("sortbot.language.en", "EnglishLanguage"),
    "zh": ("sortbot.language.zh", "ChineseLanguage"),
}


def load_language(code: str, lexicon: Lexicon | None = None) -> Language:
    """Instantiate the language ``code`` ("en" or "zh")."""
    try:
        module_name, cls_name = LANGUAGES[code]
    except KeyError:
        raise LanguageError(
            f"unknown language {code!r}; choose one of {', '.join(sorted(LANGUAGES))}"
        ) from None
    cls = getattr(importlib.import_module(module_name), cls_name)
    language: Language = cls(lexicon)
    return language
