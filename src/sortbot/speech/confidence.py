"""Word posteriors from the word search's lattice: a confidence that does not fall with length.

The posterior of the whole best path falls with every word an utterance has: a path is one
sequence of words *and of word boundaries*, and a long utterance has many paths that differ
only in where a short word ends or in a "the" against an "a" somewhere else. A right
twelve-word hypothesis scored 3e-05 where a right three-word one scored 0.2 (docs/speech.md,
session 9). The frame-based word posterior (Wessel, Schlueter, Macherey and Ney, "Confidence
measures for large vocabulary continuous speech recognition", IEEE TSAP 2001) asks of each
word of the best path only whether the lattice agrees on *that word at that time*: the
posteriors of every lattice link that carries the same word over a frame are summed, whatever
the link's boundaries and neighbours, and the word's confidence is the best such sum over its
frames. The utterance's confidence is the geometric mean of its words' posteriors
(:func:`utterance_confidence`): the evidence per word, not a product that shrinks with every
word added.

Pure functions over PocketSphinx's HTK lattice text (``Lattice.write_htk``: nodes carry a word
and its start time, links a posterior ``p``; a link's word spans from its source node's start
to its target node's).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass

FRAME_RATE = 100  # frames per second of the lattice's times (PocketSphinx's -frate)
TINY = 1e-12  # a word the lattice does not hold at all (pruned) counts as this posterior


@dataclass(frozen=True)
class Span:
    """One lattice link: ``word`` from frame ``start`` up to (not including) ``end``."""

    word: str
    start: int
    end: int
    posterior: float


@dataclass(frozen=True)
class Segment:
    """A word of the best path, first and last frame (inclusive, as PocketSphinx's ``seg``)."""

    word: str
    start: int
    end: int


def read_htk(
    text: str, words: Collection[str] | None = None, frame_rate: int = FRAME_RATE
) -> list[Span]:
    """The links of an HTK lattice as word spans with their posteriors (only those of
    ``words``, if given: a noise burst's lattice has ten thousand links).

    >>> lat = "I=0\\tt=0.00\\tW=!SENT_START\\tv=1\\nI=1\\tt=0.10\\tW=go\\tv=1\\n" \\
    ...       "I=2\\tt=0.40\\tW=!SENT_END\\tv=1\\nJ=0\\tS=0\\tE=1\\ta=-1\\tp=1\\n" \\
    ...       "J=1\\tS=1\\tE=2\\ta=-9\\tp=0.75\\n"
    >>> read_htk(lat)[1]
    Span(word='go', start=10, end=40, posterior=0.75)
    >>> read_htk(lat, words={"no"})
    []
    """
    nodes: dict[str, tuple[str, int]] = {}
    spans = []
    for line in text.splitlines():
        if line.startswith("I="):
            f = dict(x.split("=", 1) for x in line.split("\t"))
            nodes[f["I"]] = (f.get("W", "!NULL"), round(float(f["t"]) * frame_rate))
        elif line.startswith("J="):
            f = dict(x.split("=", 1) for x in line.split("\t"))
            source, target = nodes.get(f["S"]), nodes.get(f["E"])
            if source is None or target is None or (words is not None and source[0] not in words):
                continue
            word, start = source
            spans.append(Span(word, start, max(start + 1, target[1]), float(f.get("p", "0"))))
    return spans


def word_posteriors(spans: Sequence[Span], best: Sequence[Segment]) -> tuple[float, ...]:
    """Each word of the best path: the most, over its frames, of the summed posteriors of the
    lattice's links carrying the same word over that frame (C_max of Wessel et al.).

    >>> spans = [Span("go", 10, 40, 0.5), Span("go", 12, 40, 0.3), Span("no", 10, 40, 0.2)]
    >>> word_posteriors(spans, [Segment("go", 10, 39)])
    (0.8,)
    """
    by_word: dict[str, list[Span]] = {}
    for s in spans:
        by_word.setdefault(s.word, []).append(s)
    out = []
    for seg in best:
        same = [s for s in by_word.get(seg.word, ()) if s.start <= seg.end and s.end > seg.start]
        # the sum over a frame changes only where a link starts or ends: its most is at the
        # segment's first frame or where a link starts inside it
        marks = {seg.start, *(s.start for s in same if s.start > seg.start)}
        top = max(sum(s.posterior for s in same if s.start <= f < s.end) for f in marks)
        out.append(min(1.0, round(top, 12)))
    return tuple(out)


def utterance_confidence(
    posteriors: Sequence[float], general: Sequence[bool], factor: float
) -> float:
    """The geometric mean over the words of their posteriors, a word of the general loop
    (outside the task's vocabulary) counted at ``factor`` times its own: the mean evidence per
    word, so a long request heard as clearly as a short one scores as high. 0 for no words.

    >>> round(utterance_confidence([0.9] * 3, [False] * 3, 0.1), 6)
    0.9
    >>> round(utterance_confidence([0.9] * 12, [False] * 12, 0.1), 6)  # length does not count
    0.9
    >>> round(utterance_confidence([1.0, 1.0], [False, True], 0.01), 6)  # half general words
    0.1
    >>> utterance_confidence([], [], 0.1)
    0.0
    """
    if not posteriors:
        return 0.0
    logs = [
        math.log(max(p, TINY)) + (math.log(factor) if g else 0.0)
        for p, g in zip(posteriors, general, strict=True)
    ]
    return math.exp(sum(logs) / len(logs))


#: The longest a phone of a word is taken to last (s), and the longest any word may last
#: whatever its phones: a word heard over longer than ``max(WORD_SECONDS_MIN, phones x
#: PHONE_SECONDS_MAX)`` is no word said but a stretch of noise the search had to put a word on
#: (brown noise, a rumble, heard as one "what" of 1.2-2.7 s). Phones of read speech rarely last
#: over 0.3 s; the longest word of 454 heard right (episode utterances, espeak at 100 and 160
#: wpm, Piper; docs/speech.md, session 11) lasted 0.77 s, and a one-phone hesitation ("ah")
#: 0.61 s.
PHONE_SECONDS_MAX = 0.3
WORD_SECONDS_MIN = 1.0


def overlong(
    best: Sequence[Segment], phones: Sequence[int], frame_rate: int = FRAME_RATE
) -> tuple[str, ...]:
    """The words of the best path that last longer than their phones allow (see
    :data:`PHONE_SECONDS_MAX`), given each word's number of phones.

    >>> overlong([Segment("what", 10, 60), Segment("what", 80, 300)], [4, 4])
    ('what',)
    >>> overlong([Segment("ah", 0, 90)], [1])  # a long hesitation, under a second
    ()
    """
    out = []
    for seg, n in zip(best, phones, strict=True):
        seconds = (seg.end - seg.start + 1) / frame_rate
        if seconds > max(WORD_SECONDS_MIN, n * PHONE_SECONDS_MAX):
            out.append(seg.word)
    return tuple(out)
