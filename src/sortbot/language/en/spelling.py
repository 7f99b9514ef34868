"""Typing slips: which known word a misspelt one was meant as (issue 9: hurried phone typing).

A word nobody knows is mended only to a word one slip of typing away (two neighbouring
letters swapped, one letter left out, added or replaced). When several known words are one
slip away, the one that sounds like what was typed wins ("wite": "white", not "with"; "evry":
"every", not "very"), then one the scene has ("yelow" beside yellow things), then two
neighbouring letters swapped or a replaced letter that is a neighbour on the keyboard ("bkue":
"blue"); a tie at the top is no correction: the word is said back, never guessed.
"""

from __future__ import annotations

from collections.abc import Iterable

_LETTERS = "abcdefghijklmnopqrstuvwxyz"
_VOWELS = frozenset("aeiouy")
_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
#: letter groups spelled alike to the ear, longest first ("wh" in "white" is the "w" of "wite")
_SOUNDS = (
    ("tch", "x"),
    ("sch", "sk"),
    ("wh", "w"),
    ("ph", "f"),
    ("ck", "k"),
    ("gh", ""),
    ("th", "0"),
    ("sh", "x"),
    ("ch", "x"),
    ("dg", "j"),
    ("ce", "se"),
    ("ci", "si"),
    ("cy", "sy"),
    ("c", "k"),
    ("q", "k"),
    ("x", "ks"),
    ("z", "s"),
    ("v", "f"),
)


def _keyboard() -> dict[str, frozenset[str]]:
    """Each letter's neighbours on a QWERTY keyboard (same row, and the rows above and below,
    one key either side)."""
    where = {c: (r, i) for r, row in enumerate(_ROWS) for i, c in enumerate(row)}
    out: dict[str, frozenset[str]] = {}
    for c, (r, i) in where.items():
        near = {
            d for d, (r2, i2) in where.items() if d != c and abs(r2 - r) <= 1 and abs(i2 - i) <= 1
        }
        out[c] = frozenset(near)
    return out


_NEAR = _keyboard()


def swaps(word: str) -> frozenset[str]:
    """The words with two neighbouring letters of ``word`` swapped."""
    return frozenset(word[:i] + word[i + 1] + word[i] + word[i + 2 :] for i in range(len(word) - 1))


def edits(word: str, shortest: int = 5) -> frozenset[str]:
    """The words one slip of typing away: two neighbouring letters swapped; from ``shortest``
    letters on, also one letter left out, added or replaced.

    >>> sorted(edits("teh"))
    ['eth', 'the']
    >>> "bucket" in edits("bucet") and "basket" in edits("baskett")
    True
    """
    n = len(word)
    out = set(swaps(word))
    if n >= shortest:
        out |= {word[:i] + word[i + 1 :] for i in range(n)}
        out |= {word[:i] + c + word[i:] for i in range(n + 1) for c in _LETTERS}
        out |= {word[:i] + c + word[i + 1 :] for i in range(n) for c in _LETTERS}
    out.discard(word)
    return frozenset(out)


def sound_key(word: str) -> str:
    """How a word sounds, roughly: its consonants after the spellings that sound alike are
    made one, letters said twice once; a first vowel is kept as ``"a"``.

    >>> sound_key("wite") == sound_key("white") != sound_key("with")
    True
    >>> sound_key("yelow") == sound_key("yellow") != sound_key("below")
    True
    >>> sound_key("exept") == sound_key("except")
    True
    """
    w = word.lower()
    if w[:2] in ("kn", "wr", "gn"):
        w = w[1:]
    out: list[str] = []
    i = 0
    while i < len(w):
        for spelled, said in _SOUNDS:
            if w.startswith(spelled, i):
                piece, i = said, i + len(spelled)
                if spelled in ("ce", "ci", "cy"):
                    piece, i = said[0], i - 1  # the vowel is read as one of its own
                break
        else:
            piece, i = w[i], i + 1
        for c in piece:
            if c in _VOWELS or c in "hw":
                if not out and c in _VOWELS:
                    out.append("a")
                elif not out:
                    out.append(c)
                continue
            if not out or out[-1] != c:
                out.append(c)
    return "".join(out)


def keyboard_slip(typed: str, meant: str) -> bool:
    """``typed`` is ``meant`` with one letter replaced by a neighbour on the keyboard
    ("bkue" for "blue").

    >>> keyboard_slip("bkue", "blue"), keyboard_slip("bxue", "blue")
    (True, False)
    """
    if len(typed) != len(meant):
        return False
    diff = [(a, b) for a, b in zip(typed, meant, strict=True) if a != b]
    return len(diff) == 1 and diff[0][0] in _NEAR.get(diff[0][1], frozenset())


def nearest(typed: str, candidates: Iterable[str], preferred: frozenset[str]) -> str | None:
    """The one word of ``candidates`` (each one slip from ``typed``) it was meant as: the only
    one, or the only one best by sound, then by being ``preferred`` (the scene's own words),
    then by a swap or a keyboard slip; None when the best are several.

    >>> nearest("wite", ["white", "with"], frozenset())
    'white'
    >>> nearest("gren", ["green", "grey"], frozenset({"grey"}))
    'green'
    >>> nearest("cat", ["cot", "cut"], frozenset()) is None
    True
    """
    found = sorted(set(candidates))
    if len(found) <= 1:
        return found[0] if found else None
    key = sound_key(typed)

    swapped = swaps(typed)

    def rank(w: str) -> tuple[bool, bool, bool]:
        return sound_key(w) == key, w in preferred, w in swapped or keyboard_slip(typed, w)

    ranked = sorted(found, key=rank, reverse=True)
    best = rank(ranked[0])
    if not any(best) or rank(ranked[1]) == best:
        return None
    return ranked[0]


def one(words: Iterable[str]) -> str | None:
    """The only word of ``words``; None for none or several."""
    found = set(words)
    return found.pop() if len(found) == 1 else None
