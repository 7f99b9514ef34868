"""Topic cues and dialogue acts: sorting verbs, question words, yes/no, "any", corrections.

Read from phrase lists (``en.json``) over the whole utterance, before noun phrases are
chunked; the words they use are left out of the phrases (``Cues.used``).

Two cues shape the phrases rather than the acts: a *self-repair* marker said between two
phrases ("the small one on the right, sorry, on the left", "the red, no, the green ones",
"the tray, I mean the one on the left") makes the later phrase restate the earlier one (see
:mod:`sortbot.language.en.slots`); a "no" that repairs is no answer to the robot. A
*proposal* ("how about the big one", "what about the yellow ones", "go with the red one")
offers the phrase after it as a plain answer: no question, no preposition.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sortbot.language.base import Interrogative
from sortbot.language.en.resources import EnglishWords, Match
from sortbot.language.en.tagging import Word
from sortbot.language.en.tokens import is_dash


@dataclass(frozen=True)
class Cues:
    """Topic cues and dialogue acts of an utterance, with the word indices they used."""

    sort_cue: bool
    interrogative: Interrogative | None
    interrogative_at: int | None
    affirm: bool | None
    any_choice: bool
    correction: bool
    used: frozenset[int]  # words read as cues (not part of noun phrases)
    asking: bool
    negations: tuple[int, ...] = ()  # where "no", "not", "don't" ... start
    repairs: tuple[tuple[int, int], ...] = ()  # self-repair markers (start, end) between phrases


def read_cues(
    ws: tuple[Word, ...],
    words: EnglishWords,
    is_sort_verb: Callable[[Word], bool],
    names: frozenset[str] = frozenset(),
) -> Cues:
    """Dialogue acts and topic cues (no noun phrases yet); ``names`` are the scene's names (a
    denial word that is one of them, said as a noun, names things: "the pink scrap")."""
    norms = tuple(w.norm for w in ws)
    content = [i for i, w in enumerate(ws) if not w.punct]
    core = [i for i in content if not ws[i].qualifier]
    used: set[int] = set()

    def spans(found: list[Match[bool]]) -> list[Match[bool]]:
        return [m for m in found if not any(k in used for k in range(m.start, m.end))]

    question = "?" in norms
    proposed: set[int] = set()
    for m in words.proposals.find(norms):
        if _opens_phrase(ws, m.end, doing=True) and _starts_clause(ws, m.start):
            proposed.update(range(m.start, m.end))
    used.update(proposed)
    repairs = _repairs(ws, norms, words, used)
    for start, end in repairs:
        used.update(range(start, end))
    # a filler or an aside asks nothing: "i wonder if you could put ...", "oh, what is it"
    asks = [m for m in spans(words.asking.find(norms)) if not _quiet(ws, m)]
    for m in asks:
        used.update(range(m.start, m.end))
    interrogative, at = _interrogative(ws, norms, words, asks, question, frozenset(proposed))
    if at is not None:
        end = _phrase_end(words, norms, at)
        used.update(range(at, end))
    if interrogative is None and asks:
        interrogative, at = "what", asks[0].start
    answered = _answered_where(ws, words, interrogative, at)
    if answered is not None:
        # "the purple cabbage, where should it go... the box": a question the user answers
        # at once is no question; its words are no phrase
        used.update(range(at or 0, answered))
        interrogative, at = None, None
    wondered = _wondered_where(ws, words, interrogative, at)
    if wondered is not None:
        # "the one behind the bait, where's it go, er", "the red magazine, in the, in the...
        # oh where": the user wonders where the thing goes and leaves it open
        used.update(range(at or 0, wondered))
        interrogative, at = None, None
    anys = [
        m
        for m in spans(words.any_choice.find(norms))
        if not _verb_with_object(ws, m)
        and not _free_relative(ws, m)
        # "at either end": a place, not a free choice
        and words.location_phrases.at(norms, m.start) is None
    ]
    if interrogative is not None:
        anys = []
    for m in anys:
        used.update(range(m.start, m.end))

    named = {i for i, w in enumerate(ws) if w.pos == "NOUN" and w.lemma in names}
    affirm, negations = _yes_no(
        ws, norms, words, content, core, used, interrogative is not None, frozenset(named)
    )
    corrections = spans(words.correction.find(norms))
    for m in corrections:
        used.update(range(m.start, m.end))
    sort_at = _sort_cue(ws, norms, words, used, is_sort_verb)
    sort_cue = (sort_at is not None and not asks) or answered is not None or wondered is not None
    if sort_cue and at is not None and sort_at is not None:
        if at < sort_at:
            sort_cue = False
        else:
            interrogative, at = None, None
    return Cues(
        sort_cue=sort_cue,
        interrogative=interrogative,
        interrogative_at=at,
        affirm=affirm,
        any_choice=bool(anys),
        correction=bool(corrections) or bool(repairs),
        used=frozenset(used),
        asking=bool(asks) or interrogative is not None,
        negations=negations,
        repairs=repairs,
    )


def _answered_where(
    ws: tuple[Word, ...], words: EnglishWords, interrogative: Interrogative | None, at: int | None
) -> int | None:
    """Where the clause of a "where should it go / where do I put it" question ends when the
    user answers it in the same breath ("…, where should it go... the box", "where does it
    belong? in the bowl"): a where-question about placing, closed by a pause and followed by
    more words. None when there is no such question."""
    if interrogative != "where" or at is None:
        return None
    end = next((k for k in range(at + 1, len(ws)) if ws[k].punct), None)
    if end is None:
        return None
    placing = words.placing_verbs | words.put_verbs
    if not any(ws[k].norm in placing or ws[k].lemma in placing for k in range(at + 1, end)):
        return None
    if not any(not w.punct and not w.qualifier for w in ws[end:]):
        return None
    return end


def _wondered_where(
    ws: tuple[Word, ...], words: EnglishWords, interrogative: Interrogative | None, at: int | None
) -> int | None:
    """Where the clause of a where-question ends that the user asks of a thing they have just
    named, apart (a pause between), and leaves unanswered: "the one behind the bait, where's
    it go, er" (a placing verb), "the red magazine, in the, in the... oh where" (a bare
    "where" after a destination begun, its noun never said). It asks nothing of the robot's
    own: the thing is to go somewhere not yet said. None when there is no such clause ("where
    does the red magazine go?" asks where it belongs; "the red magazine, where is it?" asks
    where it stands)."""
    if interrogative != "where" or at is None:
        return None
    before = [k for k in range(at) if not ws[k].punct and not ws[k].qualifier]
    if not before or not any(ws[k].punct for k in range(before[-1] + 1, at)):
        return None
    end = next((k for k in range(at + 1, len(ws)) if ws[k].punct), len(ws))
    if any(not w.punct and not w.qualifier for w in ws[end:]):
        return None
    clause = [k for k in range(at + 1, end) if not ws[k].qualifier]
    placing = words.placing_verbs | words.put_verbs
    if any(ws[k].norm in placing or ws[k].lemma in placing for k in clause):
        return end
    norms = tuple(w.norm for w in ws)
    begun = any(
        (m := words.directional.at(norms, k)) is not None
        and all(ws[j].pos == "DET" or ws[j].punct or ws[j].qualifier for j in range(m.end, at))
        for k in before
    )
    return end if not clause and begun else None


def _yes_no(
    ws: tuple[Word, ...],
    norms: tuple[str, ...],
    words: EnglishWords,
    content: list[int],
    core: list[int],
    used: set[int],
    question: bool,
    named: frozenset[int] = frozenset(),
) -> tuple[bool | None, tuple[int, ...]]:
    """Yes / no / neither, and where negations start; the words read are added to ``used``.
    ``named`` are words that name the scene's things (never a denial: "the pink scrap")."""
    bare = tuple(norms[i] for i in content)
    if bare and (bare in words.affirm_alone_only or bare in words.affirm):
        if bare not in words.affirm_alone_only:
            used.update(content)  # "right" alone stays readable as a place too
        return True, ()
    if bare and bare in words.deny and not named.intersection(content):
        used.update(content)
        return False, ()
    affirm: bool | None = None
    first = next((i for i in core if i not in used), None)
    if first is None and content:
        first = content[0]
    if (
        first is not None
        and (norms[first],) in words.affirm_alone_only
        and first + 1 < len(ws)
        and ws[first + 1].punct
    ):
        used.add(first)  # "oh right, just the big one": a discourse marker, not a place
    if first is not None:
        a = words.affirm.at(norms, first)
        if a is not None and a.value and norms[a.start : a.end] not in words.affirm_alone_only:
            affirm = True
            used.update(range(a.start, a.end))
    denies = [
        m
        for m in words.deny.find(norms)
        if not any(k in used or k in named for k in range(m.start, m.end))
        and (not question or m.start == first)
        and not _quiet(ws, m)  # "if it is no trouble"
    ]
    if affirm is None and denies:
        affirm = False
        for m in denies:
            used.update(range(m.start, m.end))
    return affirm, tuple(m.start for m in denies)


def _repairs(
    ws: tuple[Word, ...], norms: tuple[str, ...], words: EnglishWords, used: set[int]
) -> tuple[tuple[int, int], ...]:
    """Self-repair markers with a phrase word before them and a phrase after them. Editing
    terms said one after another ("no, actually, just one", "sorry, no, the red one") are
    one marker."""
    terms: list[tuple[int, int]] = []
    for table, after_pause in ((words.repair, False), (words.repair_after_pause, True)):
        for m in table.find(norms):
            if any(k in used for k in range(m.start, m.end)):
                continue
            if any(m.start < e and s < m.end for s, e in terms):
                continue
            if after_pause and not _after_pause(ws, m.start):
                continue
            terms.append((m.start, m.end))
    found: list[tuple[int, int]] = []
    for start, end in _chains(ws, sorted(terms)):
        before = _prev_content(ws, start)
        if before is None:
            continue
        k = before
        while k >= 0 and (ws[k].punct or ws[k].qualifier):
            k -= 1
        if k > 0 and ws[k].pos == "CONJ" and k + 1 < len(ws) and ws[k + 1].punct:
            # "in the bucket and, no wait, in the box": a conjunction broken off at the
            # pause was the start of what the repair abandons
            start, k = k, k - 1
            while k >= 0 and (ws[k].punct or ws[k].qualifier):
                k -= 1
        if k < 0 or not _phrase_word(ws[k]):
            continue
        if not _opens_phrase(ws, end) or (end < len(ws) and norms[end] == "than"):
            continue  # "the red ones rather than the green": a preference, no repair
        if found and _closes_dashed_repair(ws, found[-1], start, end):
            continue
        found.append((start, end))
    return tuple(sorted(found + _closing_repairs(ws, norms, words, found)))


def _closes_dashed_repair(
    ws: tuple[Word, ...], before: tuple[int, int], start: int, end: int
) -> bool:
    """An editing term said after a repair that a dash set off, closing that part before its
    dash ("the ring nearest to me — er, nearest to you, I mean, dear — the gold ring"): it
    confirms the repair, and the phrase after the dash goes on with the one repaired, no new
    repair of it."""
    k = before[0] - 1
    while k >= 0 and (ws[k].punct or ws[k].qualifier) and not _dash(ws[k]):
        k -= 1
    if k < 0 or not _dash(ws[k]) or any(_dash(w) for w in ws[before[1] : start]):
        return False
    k = end
    while k < len(ws) and (ws[k].punct or ws[k].qualifier) and not _dash(ws[k]):
        k += 1
    return k < len(ws) and _dash(ws[k])


def _dash(w: Word) -> bool:
    return w.punct and is_dash(w.text.strip())


def _closing_repairs(
    ws: tuple[Word, ...], norms: tuple[str, ...], words: EnglishWords, found: list[tuple[int, int]]
) -> list[tuple[int, int]]:
    """A phrase said on its own after a pause and closed by a marker that it replaces what was
    said ("Put the drumstick in the tray. The bowl instead."): the pause before it is the
    repair ("instead of the tray" is no such close)."""
    out: list[tuple[int, int]] = []
    for m in words.repair_closing.find(norms):
        if m.end < len(ws) and not ws[m.end].punct:
            continue
        p = m.start - 1
        while p >= 0 and not ws[p].punct and ws[p].pos not in ("VERB", "CONJ"):
            p -= 1
        if p < 1 or not ws[p].punct or p + 1 == m.start or not _opens_phrase(ws, p + 1):
            continue
        if any(p <= s < m.start for s, _ in found):
            continue  # "hang on, the bowl instead": the marker before it repairs already
        k = p
        while k >= 0 and (ws[k].punct or ws[k].qualifier):
            k -= 1
        if k >= 0 and _phrase_word(ws[k]):
            out.append((p, p + 1))
    return out


def _chains(ws: tuple[Word, ...], terms: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Editing terms with only pauses and fillers between them, each run as one span."""
    out: list[tuple[int, int]] = []
    for start, end in terms:
        if out and all(ws[k].punct or ws[k].qualifier for k in range(out[-1][1], start)):
            out[-1] = (out[-1][0], end)
        else:
            out.append((start, end))
    return out


def _after_pause(ws: tuple[Word, ...], i: int) -> bool:
    """A pause comes before ``i``, fillers between them skipped: "the razor, ah no, the comb",
    "the red, um, no wait, the green ones"."""
    j = i - 1
    while j >= 0 and ws[j].qualifier and not ws[j].punct:
        j -= 1
    return j >= 0 and ws[j].punct


def _phrase_word(w: Word) -> bool:
    """A word a noun phrase can end with: "the apple", "the red", "on the left", "two"."""
    return w.pos in ("NOUN", "ADJ", "NUM", "PRON", "X") or (w.pos == "ADV" and w.norm != "not")


def _opens_phrase(ws: tuple[Word, ...], j: int, doing: bool = False) -> bool:
    """A noun phrase (or a bare place) starts at ``j``, pauses and qualifiers skipped; with
    ``doing``, a verb's ``-ing`` form too ("what about putting the stove in …")."""
    while j < len(ws) and (ws[j].punct or ws[j].qualifier):
        j += 1
    if j < len(ws) and doing and ws[j].pos == "VERB" and ws[j].norm.endswith("ing"):
        return True
    return j < len(ws) and ws[j].pos in ("DET", "ADJ", "NUM", "NOUN", "PRON", "ADP", "X")


def _starts_clause(ws: tuple[Word, ...], i: int) -> bool:
    prev = _prev_content(ws, i)
    return prev is None or ws[prev].punct or ws[prev].pos in ("CONJ", "INTJ")


def _verb_with_object(ws: tuple[Word, ...], m: Match[bool]) -> bool:
    """ "you pick" is a choice left to the robot, "you pick up the apple" a request."""
    if not any(ws[k].pos == "VERB" for k in range(m.start, m.end)) or m.end >= len(ws):
        return False
    after = ws[m.end]
    return after.pos in ("DET", "NOUN", "NUM", "ADJ") or after.norm in ("up", "out", "it", "them")


def _free_relative(ws: tuple[Word, ...], m: Match[bool]) -> bool:
    """ "Whatever's on the far right goes in the box", "whatever is in front": the thing
    described by the clause, no choice left to the robot."""
    k = m.end
    return (
        m.end - m.start == 1
        and ws[m.start].norm == "whatever"
        and k + 1 < len(ws)
        and ws[k].lemma == "be"
        and ws[k + 1].pos == "ADP"
    )


def _phrase_end(words: EnglishWords, norms: tuple[str, ...], at: int) -> int:
    m = words.interrogatives.at(norms, at)
    return m.end if m is not None else at + 1


def _interrogative(
    ws: tuple[Word, ...],
    norms: tuple[str, ...],
    words: EnglishWords,
    asks: list[Match[bool]],
    question: bool,
    proposed: frozenset[int],
) -> tuple[Interrogative | None, int | None]:
    after_ask = {m.end for m in asks}
    found: list[tuple[bool, Match[str]]] = []
    for m in words.interrogatives.find(norms):
        i = m.start
        if i in proposed or _quiet(ws, m):
            continue  # "what about the big ones": a proposal, not a question
        prev = _prev_content(ws, i)
        clause_start = prev is None or ws[prev].punct or ws[prev].pos in ("CONJ", "INTJ")
        phrase = norms[m.start : m.end]
        strong = phrase in (("how", "many"), ("how", "much"), ("number", "of"))
        wh = phrase[0] in ("what", "which", "where", "how")
        relative = (
            prev is not None and ws[prev].pos in ("NOUN", "PRON") and phrase[0] in ("which", "that")
        )
        after_prep = prev is not None and ws[prev].pos == "ADP"
        if relative:
            continue
        if strong or clause_start or i in after_ask or (wh and (after_prep or question)):
            found.append((strong, m))
    if not found:
        return None, None
    best = next((m for strong, m in found if strong), found[0][1])
    return best.value, best.start  # type: ignore[return-value]


def _quiet(ws: tuple[Word, ...], m: Match[bool] | Match[str]) -> bool:
    """Every word of the match is a global qualifier (a filler, an aside)."""
    return all(ws[k].qualifier for k in range(m.start, m.end))


def _prev_content(ws: tuple[Word, ...], i: int) -> int | None:
    j = i - 1
    while j >= 0 and ws[j].qualifier:
        j -= 1
    return j if j >= 0 else None


def _sort_phrases(
    ws: tuple[Word, ...], norms: tuple[str, ...], words: EnglishWords
) -> list[tuple[int, int]]:
    """Where sorting phrases are, left to right, also those said with adjectives inside
    ("find somewhere sensible for", "find a good spot for": read with the adjectives left
    out, as "find somewhere for"); the longer reading wins."""
    at = [k for k, w in enumerate(ws) if w.pos != "ADJ"]
    spans = {m.start: m.end for m in words.sort_phrases.find(norms)}
    for m in words.sort_phrases.find(tuple(norms[k] for k in at)):
        start, end = at[m.start], at[m.end - 1] + 1
        if end > spans.get(start, start):
            spans[start] = end
    return sorted(spans.items())


def _sort_cue(
    ws: tuple[Word, ...],
    norms: tuple[str, ...],
    words: EnglishWords,
    used: set[int],
    is_sort_verb: Callable[[Word], bool],
) -> int | None:
    for start, end in _sort_phrases(ws, norms, words):
        if not any(k in used for k in range(start, end)):
            used.update(range(start, end))
            return start
    for i, w in enumerate(ws):
        if i in used or w.pos != "VERB" or not is_sort_verb(w):
            continue
        nxt = next((j for j in range(i + 1, len(ws)) if not ws[j].qualifier), None)
        if w.lemma in ("want", "need", "like") and nxt is not None and ws[nxt].norm == "to":
            continue  # "want to know": the next verb decides
        if _perfect(ws, i):
            continue  # "I've put them down somewhere": what was done, not what to do
        return i
    return None


def _perfect(ws: tuple[Word, ...], i: int) -> bool:
    """``ws[i]`` is a past participle after "have" ("I've put", "she had already moved"):
    the verb tells what was done."""
    k = i - 1
    while k >= 0 and (ws[k].qualifier or ws[k].pos == "ADV"):
        k -= 1
    return k > 0 and ws[k].lemma == "have" and ws[k - 1].pos == "PRON"
