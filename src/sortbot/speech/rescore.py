"""Choosing among the recogniser's hypotheses with what the dialogue can read in them.

The decoder ranks its N-best by acoustic and language-model score only; many of its errors
are one word that the scene contradicts ("could you put the blue one ..." on a table with
nothing blue, "the blue bottles" where there are balls) or an answer that answers nothing
("what" when asked which side). Each hypothesis is parsed by the language layer against the
scene, and counted for what does not fit; the one with the fewest misfits wins, the decoder's
own order breaking ties, so a hypothesis the dialogue reads as well as the first never
replaces it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace

from sortbot.language.base import Language, Mention, Parse, Vocabulary
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import Belief, build_belief, vocabulary
from sortbot.scene.model import SemanticMap
from sortbot.speech.languages import speech_language
from sortbot.speech.recognizer import Recognition


def _fills(parse: Parse, slot: str) -> bool:
    """Does the parse say something for ``slot`` (a reply's slot, or "confirm")?"""
    obj, dest = parse.obj, parse.dest
    said = {
        "Obj_name": bool(obj.name or obj.names or obj.unknown_name),
        "Obj_color": obj.color is not None,
        "Obj_size": obj.size is not None,
        "Obj_location": obj.location is not None or parse.any_choice,
        "Obj_qty": parse.qty is not None,
        "Des_name": bool(dest.name or dest.names or dest.unknown_name),
        "Des_location": dest.location is not None or obj.location is not None,
        "confirm": parse.affirm is not None or parse.correction,
    }
    return said.get(slot, True)


def _no_such_object(m: Mention, belief: Belief) -> bool:
    """A colour or size said of objects of which none has it (nothing named: any object)."""
    if m.color is None and m.size is None:
        return False
    for t in belief.things:
        if t.container or (m.names and t.name not in m.names):
            continue
        if (m.color is None or t.color == m.color) and (m.size is None or t.size_class == m.size):
            return False
    return True


def misfits(parse: Parse, belief: Belief, expect: Sequence[str] = ()) -> int:
    """What in the parse does not fit the scene or the question just asked (0: all fits).

    One each for: a word the layer could not interpret, a name of nothing in the scene, a
    colour or size no such object has (outside questions), nothing understood at all, and
    (when the robot asked for slots) an answer that fills none of them.
    """
    n = len(parse.unknown)
    n += sum(1 for m in (parse.obj, parse.dest) if m.unknown_name)
    if parse.interrogative is None:  # a question may ask about what is not there
        n += _no_such_object(parse.obj, belief)
    understood = (
        parse.sort_cue
        or parse.interrogative is not None
        or not parse.obj.empty
        or not parse.dest.empty
        or parse.affirm is not None
        or parse.qty is not None
        or parse.any_choice
        or parse.correction
    )
    n += not understood
    if expect and not any(_fills(parse, s) for s in expect):
        n += 1
    return n


def best(candidates: Sequence[int]) -> int:
    """The index of the fewest misfits, the earliest among equals.

    >>> best([2, 0, 0, 1])
    1
    >>> best([0, 0])
    0
    """
    return min(range(len(candidates)), key=lambda i: (candidates[i], i))


class SceneReader:
    """The language layer and the scene's belief, to count a hypothesis's misfits."""

    def __init__(
        self, language: Language, lexicon: Lexicon, destinations: Iterable[str], scene: SemanticMap
    ) -> None:
        self.language = language
        self.lexicon = lexicon
        self.destinations = frozenset(destinations)
        self.update_scene(scene)

    def update_scene(self, scene: SemanticMap) -> None:
        self.belief: Belief = build_belief(scene, self.lexicon, self.destinations)
        self.vocab: Vocabulary = vocabulary(self.belief)

    def misfits(self, text: str, expect: Sequence[str] = ()) -> int:
        return misfits(self.language.parse(text, self.vocab), self.belief, expect)

    def choose(
        self,
        rec: Recognition,
        expect: Sequence[str] = (),
        vocabulary: frozenset[str] | None = None,
    ) -> Recognition:
        """``rec`` with the hypothesis that fits best first (the others as alternatives);
        ``vocabulary``: the domain model's words, for the words outside it."""
        if not rec.words or not rec.alternatives:
            return rec
        texts = [rec.text, *rec.alternatives]
        i = best([self.misfits(t, expect) for t in texts])
        if i == 0:
            return rec
        words = speech_language(self.language.code).words(texts[i])
        ood = tuple(w for w in words if vocabulary is not None and w not in vocabulary)
        others = tuple(t for j, t in enumerate(texts) if j != i)
        # the confidence stays the decoder's (its lattice's best path); the words' posteriors
        # were of that path's words, not of these
        return replace(
            rec, text=texts[i], words=words, alternatives=others, out_of_domain=ood, posteriors=()
        )
