"""English relative clauses under negation (issue 9 §2): "the basket that isn't green", "the
apples which are not red", "the one that's not big". The clause is cut out of the text and its
predicate read as what the phrase before it leaves out: "the basket that isn't green" is a
basket, never the green one. Only a predicate of attributes is read (colour, size: one or two
words); any other clause under negation stays in the text, and its "not" is said back
(``Parse.unread``: where several things fit the rest, the robot asks which).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from sortbot.language.base import Mention

_CLAUSE = re.compile(
    r"\s*,?\s*\b(?:that|which|who)\s+(?:is\s+not|isn't|are\s+not|aren't|'s\s+not|is\s+n't)"
    r"\s+(?P<what>[A-Za-z]+(?:\s+[A-Za-z]+)?)\b",
    re.IGNORECASE,
)

#: The same predicate with no relative pronoun, in a question about the things ("how many
#: jars are not white?", "which cups aren't red?"): read only where the text asks.
_PREDICATE = re.compile(
    r"\s+(?:is\s+not|isn't|are\s+not|aren't|'s\s+not|'re\s+not|is\s+n't|are\s+n't)"
    r"\s+(?P<what>[A-Za-z]+(?:\s+[A-Za-z]+)?)\b",
    re.IGNORECASE,
)
_ASKED = re.compile(r"^\s*(?:how\s+many|which|what)\b", re.IGNORECASE)
#: An attribute said with "non-" before the noun ("the non-white jars", "non red cups").
_NON = re.compile(r"\bnon-?\s*(?P<what>[A-Za-z]+)\s+(?P<noun>[A-Za-z]+)\b", re.IGNORECASE)

Reader = Callable[[str], Mention]


def negated_predicate(text: str) -> bool:
    """The text denies a predicate with no relative pronoun ("the cups are not on the left")."""
    return _PREDICATE.search(text) is not None


@dataclass(frozen=True)
class Negated:
    """A text without its negated attribute clauses, what each leaves out, and whether a
    negated predicate was left unread ("the jars that are not on the left": said back)."""

    text: str
    left_out: tuple[Mention, ...] = ()
    unread: bool = False


def cut_negated_clauses(
    text: str, read: Reader, noun_before: Callable[[str], str | None]
) -> Negated:
    """The text without its negated attribute clauses, and what each leaves out.

    >>> def read(t):
    ...     w = t.split()
    ...     return Mention(name=w[-1], names=frozenset({w[-1]}), color=w[1] if len(w) > 2 else None)
    >>> cut_negated_clauses("put it in the basket that isn't green", read, lambda t: "basket")
    Negated(text='put it in the basket', left_out=(Mention(name='basket', ...color='green'...),), unread=False)
    """
    text, non = _cut_non(text, read)
    out, found, cut = "", list(non), 0
    clauses = list(_CLAUSE.finditer(text))
    if not clauses and _ASKED.match(text):
        clauses = list(_PREDICATE.finditer(text))
    asked = bool(_ASKED.match(text))
    unread = False
    for m in clauses:
        noun = noun_before(text[: m.start()])
        if noun is None and asked:
            noun = "things"  # "what is not white?": of all the things
        if noun is None:
            continue
        for words in (m.group("what"), m.group("what").split()[0]):
            what = read(f"the {words} {noun}")
            if (what.color or what.size) and (what.name or what.names):
                break
        else:
            unread = True  # "the jars that are not on the left": not ignored, said back
            continue
        end = m.start("what") + len(words)
        out += text[cut : m.start()]
        found.append(what)
        cut = end
    if not found:
        return Negated(text, (), unread)
    return Negated(" ".join((out + text[cut:]).split()), tuple(found), unread)


def _cut_non(text: str, read: Reader) -> tuple[str, tuple[Mention, ...]]:
    """``text`` with "non-white jars" said as "jars", and what each such prefix leaves out
    (the white jars); a "non-" word that is no colour or size stays, to be said back.

    >>> def read(t):
    ...     w = t.split()
    ...     return Mention(name=w[-1], names=frozenset({w[-1]}), color=w[1])
    >>> _cut_non("how many non-white jars are there", read)[0]
    'how many jars are there'
    """
    found: list[Mention] = []
    out, cut = "", 0
    for m in _NON.finditer(text):
        what = read(f"the {m.group('what')} {m.group('noun')}")
        if not ((what.color or what.size) and (what.name or what.names)):
            continue
        out += text[cut : m.start()] + m.group("noun")
        found.append(what)
        cut = m.end()
    return (out + text[cut:], tuple(found)) if found else (text, ())
