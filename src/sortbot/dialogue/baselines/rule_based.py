"""The rule-based mechanism (after Ros et al., the paper's [10]).

IF-THEN rules written from the 15 basic cases: each basic sentence becomes an exact phrase
pattern in which only the words of a closed class (number, colour, size, object name, place,
container) may vary over the lexicon's words for that class; everything else must be said word
for word. IF the utterance matches a rule THEN its topic and attributes are known and the
action follows if the scene fits; there is no similarity and no dialogue.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

from sortbot.dialogue.baselines.common import OneShot
from sortbot.dialogue.wording import EN_NUMBERS
from sortbot.language.base import Parse
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.desire import Topic


@dataclass(frozen=True)
class Script:
    """How a language's text is matched by a rule: its quantity words, whether words are
    separated by spaces (and must match whole), and its plural endings."""

    numbers: tuple[str, ...]
    spaced: bool
    plurals: tuple[str, ...] = ()


SCRIPTS = {
    "en": Script(
        ("a", "an", *EN_NUMBERS[1:11], "both", "all", "every"),
        spaced=True,
        plurals=("es", "s"),
    ),
    "zh": Script((*"一二两三四五六七八九十", "俩", "所有", "全部"), spaced=False),
}
_PUNCT = re.compile(r"[\s,.!?;:，。！？；：、'\"“”]+")


def _alternation(words: Iterable[str]) -> str:
    ordered = sorted({w for w in words if w}, key=len, reverse=True)
    return "(?:" + "|".join(re.escape(w) for w in ordered) + ")"


def rule_patterns(
    problems: Iterable[tuple[str, Topic]], lexicon: Lexicon, lang: str
) -> list[tuple[re.Pattern[str], Topic]]:
    """One exact pattern per basic sentence, closed-class words generalised."""
    classes: dict[str, list[str]] = {}
    for kind in ("colors", "sizes", "locations", "names"):
        for concept in lexicon.concepts(kind):
            for word in concept.words.get(lang, ()):
                classes.setdefault(word.lower(), []).extend(
                    w.lower() for c in lexicon.concepts(kind) for w in c.words.get(lang, ())
                )
    script = SCRIPTS[lang]
    numbers = list(script.numbers)
    for n in numbers:
        classes.setdefault(n, []).extend(numbers + [str(i) for i in range(1, 21)])
    vocab_words = sorted(classes, key=len, reverse=True)
    out = []
    for text, topic in problems:
        norm = normalise(text, lang)
        pattern, i = "", 0
        while i < len(norm):
            for word in vocab_words:
                if norm.startswith(word, i) and (
                    not script.spaced or _boundary(norm, i, len(word))
                ):
                    plural = _alternation(script.plurals) + "?" if script.plurals else ""
                    pattern += _alternation(classes[word]) + plural
                    i += len(word) + _plural_len(norm, i + len(word), script.plurals)
                    break
            else:
                pattern += re.escape(norm[i])
                i += 1
        out.append((re.compile("^" + pattern + "$"), topic))
    return out


def _boundary(text: str, start: int, length: int) -> bool:
    before = start == 0 or not text[start - 1].isalnum()
    end = start + length
    rest = text[end:]
    after = (
        end == len(text)
        or not text[end].isalnum()
        or rest.startswith(("s ", "es "))
        or rest in ("s", "es")
    )
    return before and after


def _plural_len(text: str, end: int, plurals: tuple[str, ...]) -> int:
    for suffix in plurals:
        if text.startswith(suffix, end) and (
            end + len(suffix) == len(text) or not text[end + len(suffix)].isalnum()
        ):
            return len(suffix)
    return 0


def normalise(text: str, lang: str) -> str:
    sep = " " if SCRIPTS[lang].spaced else ""
    return sep.join(w for w in _PUNCT.split(text.lower()) if w)


class RuleBased(OneShot):
    name = "rule-based"

    @cached_property
    def rules(self) -> list[tuple[re.Pattern[str], Topic]]:
        basic = [(c.problem, c.topic) for c in self.cases.index.cases if not c.learned]
        return rule_patterns(basic, self.lexicon, self.language.code)

    def topic(self, parse: Parse) -> Topic | None:
        text = normalise(parse.sentence.text, self.language.code)
        for pattern, topic in self.rules:
            if pattern.match(text):  # IF the phrase is exactly a rule's THEN ...
                return topic
        return None
