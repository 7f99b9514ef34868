"""Interruptions said to someone else (issue 9 §1, heldout25: parents interrupted by their
children): "Put the balm — Ben, shoes! — in the tray", "the twine — hold on, Oscar's climbing
again — the twine", "…, both in the basket — Mia, hands in your lap."

A stretch set off by dashes (between two, or from one to the end) that opens by calling a
name, or tells what another person does, and names nothing the scene has (no thing, colour,
size, place or number), is no part of the request: its words are global qualifiers.
"""

from __future__ import annotations

from collections.abc import Callable

from sortbot.language.en.resources import EnglishWords
from sortbot.language.en.tagging import Info
from sortbot.language.en.tokens import RawToken, is_dash
from sortbot.language.lexicon import Lexicon

#: Whether a word names a person first (WordNet): the language's own test ("sweetie", "kid").
IsPerson = Callable[[str, Info, frozenset[str]], bool]


def said_to_others(
    raw: tuple[RawToken, ...],
    infos: list[Info],
    names: frozenset[str],
    person: IsPerson,
    lexicon: Lexicon,
    words: EnglishWords,
) -> frozenset[int]:
    """The indices of the words of every interruption said to someone else."""
    cuts = [i for i, t in enumerate(raw) if t.norm == "," and is_dash(t.text)]
    if not cuts:
        return frozenset()
    out: set[int] = set()
    for start, end in zip(cuts, [*cuts[1:], len(raw)], strict=True):
        said = [k for k in range(start + 1, end) if not raw[k].punct]
        if not said or any(_of_scene(raw, infos, k, names, lexicon) for k in said):
            continue
        first = said[0]
        called = _called(raw, infos, first, names, person)
        called = called and first + 1 < end and raw[first + 1].punct
        told = any(
            _of_another(raw, infos, c, names, person, words) for c in _clauses(raw, start + 1, end)
        )
        if called or told:
            out.update(said)
    return frozenset(out)


def _of_scene(
    raw: tuple[RawToken, ...], infos: list[Info], k: int, names: frozenset[str], lexicon: Lexicon
) -> bool:
    """Word ``k`` says something of the scene: a thing it has, a colour, a size, a number, or
    a place said as one ("on the left", "the back one"; not the particle of "give that back",
    "sit down")."""
    info, norm = infos[k], raw[k].norm
    noun = info.lemmas.get("n", norm)
    if norm in names or noun in names or info.number is not None:
        return True
    if info.kinds & {"categories", "colors", "sizes"}:
        return True
    if any(c.key in names for w in (norm, noun) for c in lexicon.lookup(w, "en", "names")):
        return True  # "mug" for the scene's cup; not "shoes" on a table with none
    return "locations" in info.kinds and k > 0 and bool(infos[k - 1].closed & {"DET", "ADP"})


def _called(
    raw: tuple[RawToken, ...], infos: list[Info], k: int, names: frozenset[str], person: IsPerson
) -> bool:
    """Word ``k`` is a person's name ("Ben", "Oscar": capitalised in mid-utterance, known to no
    list, not the scene's) or a word for a person ("sweetie")."""
    t, info = raw[k], infos[k]
    if person(t.norm, info, names):
        return True
    proper = k > 0 and t.text[:1].isupper() and t.text[1:].islower()
    return proper and not (info.closed or info.kinds or t.norm in names)


def _of_another(
    raw: tuple[RawToken, ...],
    infos: list[Info],
    clause: list[int],
    names: frozenset[str],
    person: IsPerson,
    words: EnglishWords,
) -> bool:
    """A clause that tells what another person does ("Oscar's climbing again", "Daddy's
    talking", "she's crying"): a name, a person or he/she, then a verb."""
    if len(clause) < 2:
        return False
    first, verb = clause[0], clause[1]
    other = raw[first].norm in words.third_persons or _called(raw, infos, first, names, person)
    return other and "v" in infos[verb].lemmas and not infos[verb].kinds


def _clauses(raw: tuple[RawToken, ...], start: int, end: int) -> list[list[int]]:
    """The word indices of each clause between pauses from ``start`` to ``end``."""
    out: list[list[int]] = [[]]
    for k in range(start, end):
        if raw[k].punct:
            out.append([])
        else:
            out[-1].append(k)
    return [c for c in out if c]
