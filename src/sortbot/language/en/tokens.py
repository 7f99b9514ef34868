"""English tokenisation: robust to case, punctuation, contractions, digits, hyphens and junk.

A token keeps the user's text and a normalised form (``norm``) used for every lookup:
lower case, contractions expanded (``don't`` -> ``do`` + ``not``, ``I'd`` -> ``i`` + ``would``),
so a phrase list written once matches all the ways people type it. A dash set off from the
words ("on the right — sorry, on the left —", " - ", "--") marks a clause like a comma does and
is normalised to ``","``; a hyphen inside a word ("left-hand") is not a dash. An arrow ("->",
"=>", "→") says where things go, as "into" does.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass

#: Longer inputs are cut here: no utterance to a sorting robot is longer, and it bounds time.
MAX_TOKENS = 200
MAX_CHARS = 4000

_QUOTES = str.maketrans({"’": "'", "‘": "'", "`": "'", "´": "'", "ʼ": "'"})
_TOKEN = re.compile(
    r"\d+(?i:st|nd|rd|th)\b"  # ordinals in digits ("the 2nd cup"), one word
    r"|\d+(?:[.,]\d+)?"  # numbers
    r"|'?[^\W\d_]+(?:'[^\W\d_]+)*'?"  # words, with inner apostrophes ("don't", "'em")
    r"|-+>|=+>|[\u2192\u21d2\u27f6]"  # arrows: "the grey one -> tray", "→ tray"
    r"|[?!.,;:]"  # punctuation that marks clauses and questions
    r"|[\u2012-\u2015\u2212]|(?<![^\W_])-+(?![^\W_])"  # dashes: en/em dash, a spaced hyphen
)
PUNCT = frozenset("?!.,;:")
#: the characters a dash is typed with ("—", "–", "-", "--")
DASHES = frozenset("-\u2012\u2013\u2014\u2015\u2212")
_ARROWS = frozenset(">\u2192\u21d2\u27f6")


def is_dash(text: str) -> bool:
    """Whether a token's surface is a dash (the tokenizer keeps a run of them as one token).

    >>> [is_dash(t) for t in ("\u2014", "--", "\u2015", "-x", "x")]
    [True, True, True, False, False]
    """
    return bool(text) and all(c in DASHES for c in text)


@dataclass(frozen=True)
class RawToken:
    """A token before tagging: surface text and normalised form."""

    text: str
    norm: str

    @property
    def punct(self) -> bool:
        return self.norm in PUNCT


def clean(text: str) -> str:
    """NFKC, unified apostrophes, control characters turned into spaces, length-capped."""
    t = unicodedata.normalize("NFKC", text[: MAX_CHARS * 2])[:MAX_CHARS].translate(_QUOTES)
    return "".join(ch if ch.isprintable() else " " for ch in t)


def tokenize(
    text: str,
    contractions: Mapping[str, tuple[str, ...]],
    suffixes: Mapping[str, str],
) -> tuple[RawToken, ...]:
    """Split text into tokens, expanding contractions.

    >>> [t.norm for t in tokenize("the 2nd, 3RD or 11th", {}, {})]
    ['the', '2nd', ',', '3rd', 'or', '11th']
    >>> tokenize("Don't grab the 2 apples!", {}, {"n't": "not"})  # doctest: +NORMALIZE_WHITESPACE
    (RawToken(text='Do', norm='do'), RawToken(text="n't", norm='not'),
     RawToken(text='grab', norm='grab'), RawToken(text='the', norm='the'),
     RawToken(text='2', norm='2'), RawToken(text='apples', norm='apples'),
     RawToken(text='!', norm='!'))
    """
    out: list[RawToken] = []
    for m in _TOKEN.finditer(clean(text)):
        if len(out) >= MAX_TOKENS:
            break
        surface = m.group()
        if surface[-1] in _ARROWS:
            out.append(RawToken(surface, "into"))  # "-> tray": where the things go
            continue
        if is_dash(surface):
            out.append(RawToken(surface, ","))  # a pause, like a comma
            continue
        out.extend(_split_word(surface, contractions, suffixes))
    return tuple(out[:MAX_TOKENS])


def _split_word(
    surface: str, contractions: Mapping[str, tuple[str, ...]], suffixes: Mapping[str, str]
) -> list[RawToken]:
    low = surface.lower()
    whole = contractions.get(low)
    if whole is not None:
        return [RawToken(w, w) for w in whole]
    stripped = low.strip("'")
    if "'" not in stripped or low == "'em":
        norm = low if low == "'em" else stripped
        return [RawToken(surface.strip("'") or surface, norm)] if norm else []
    for suffix, expansion in suffixes.items():
        if stripped.endswith(suffix) and len(stripped) > len(suffix):
            base = stripped[: -len(suffix)]
            cut = len(surface) - len(suffix) - (len(low) - len(low.rstrip("'")))
            head = contractions.get(base)
            first = [RawToken(w, w) for w in head] if head else [RawToken(surface[:cut], base)]
            return [*first, RawToken(surface[cut : cut + len(suffix)], expansion)]
    return [RawToken(surface, stripped)]


def norms(tokens: tuple[RawToken, ...]) -> tuple[str, ...]:
    """The normalised words of tokens, punctuation left out."""
    return tuple(t.norm for t in tokens if not t.punct)
