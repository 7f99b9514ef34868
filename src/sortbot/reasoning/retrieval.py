"""Case retrieval (Section IV-A-2, steps 1-4) over an index, and case reuse by desire state.

Step 1 narrows the cases to the topics the utterance's keywords suggest; step 2 scores them by
the relative-position-offset sentence similarity (eqs. 3-4) — blended with the agreement of the
slots the utterance fills with the case's initial state, the extra semantic information the
paper's conclusion asks for; step 3 ranks; step 4 keeps the best above a threshold.

Scoring every case with eqs. 3-4 costs O(cases); the index keeps per-turn cost flat as the case
base grows: an inverted index from lemmas to cases picks a short list by IDF-weighted overlap,
and only that list gets the full sentence similarity.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sortbot.language.base import Language, Parse, Sentence
from sortbot.reasoning.cases import Case

#: Step 4: below this a case is not "similar" (a new case is built instead).
SIMILARITY_THRESHOLD = 0.5
#: Weight of eqs. 3-4 in the blended score (the rest is slot agreement).
SENTENCE_WEIGHT = 0.5
#: How many index candidates get the full eqs. 3-4 similarity.
SHORTLIST = 24


@dataclass(frozen=True)
class Retriever:
    """Retrieval as a value (cbrkit's retriever-as-value): how the case index scores and picks.

    ``sentence_weight`` blends eqs. 3-4 with the slot agreement (1.0 = the sentence alone);
    ``shortlist`` is how many index candidates get the full similarity (None = every case of
    the topics); ``threshold`` is step 4's. The proposed mechanism uses :data:`BLENDED`; the
    traditional CBR-BDI baseline is :data:`SENTENCE_ONLY`, a configuration of the same code.
    """

    sentence_weight: float = 0.5
    shortlist: int | None = 24
    threshold: float = 0.5

    def score(self, sentence: float, structure: float) -> float:
        return self.sentence_weight * sentence + (1.0 - self.sentence_weight) * structure


#: The proposed mechanism's retrieval: eqs. 3-4 blended with slot agreement, IDF shortlist.
BLENDED = Retriever(SENTENCE_WEIGHT, SHORTLIST, SIMILARITY_THRESHOLD)
#: Section III's traditional CBR-BDI: eqs. 3-4 alone over every case.
SENTENCE_ONLY = Retriever(1.0, None, SIMILARITY_THRESHOLD)


@dataclass(frozen=True)
class Retrieved:
    case: Case
    similarity: float  # blended score used for ranking and the threshold
    sentence: float  # eqs. 3-4 alone
    structure: float  # slot agreement alone


def state_similarity(query: Mapping[str, str], case: Mapping[str, str]) -> float:
    """Agreement of two slot states in [0, 1]: same slot and value 1, same slot 0.5 (0 for
    another interrogative: "how many" and "what" are different questions).

    >>> a, b = {"Obj_name": "apple", "Obj_qty": "2"}, {"Obj_name": "apple", "Obj_qty": "1"}
    >>> state_similarity(a, b)
    0.75
    """
    query, case = _abstract(query), _abstract(case)
    keys = set(query) | set(case)
    if not keys:
        return 0.0
    total = 0.0
    for key in keys:
        if key in query and key in case:
            if query[key] == case[key]:
                total += 1.0
            elif key not in _CATEGORICAL:
                total += 0.5  # the same slot with another value: half a match
    return total / len(keys)


#: Slots whose values are kinds of task, not descriptions: another value is no match at all.
_CATEGORICAL = frozenset({"interrogative"})


def _abstract(state: Mapping[str, str]) -> Mapping[str, str]:
    """Compare a question's place by kind: the platform, or some container."""
    place = state.get("location")
    if place is None or place == "platform":
        return state
    return {**state, "location": "container"}


def topics_for(parse: Parse) -> tuple[str, ...]:
    """Step 1: the topics the utterance's keywords point to (both when it has none)."""
    if parse.interrogative is not None:
        return ("ask",)
    if parse.sort_cue:
        return ("sort",)
    return ("ask", "sort")


class CaseIndex:
    """Cases of one language, indexed for retrieval; grows as cases are learned."""

    def __init__(
        self, language: Language, cases: Iterable[Case] = (), retriever: Retriever = BLENDED
    ) -> None:
        self._language = language
        self.retriever = retriever
        self._cases: list[Case] = []
        self._sentences: list[Sentence] = []
        self._postings: dict[str, list[int]] = {}
        self._by_topic: dict[str, list[int]] = {}
        self._basic_by_topic: dict[str, list[int]] = {}
        self._by_state: dict[frozenset[tuple[str, str]], int] = {}
        self._arrays: dict[str, npt.NDArray[np.intp]] = {}
        for case in cases:
            self.add(case)

    def __len__(self) -> int:
        return len(self._cases)

    @property
    def cases(self) -> tuple[Case, ...]:
        return tuple(self._cases)

    @property
    def analysed(self) -> tuple[tuple[Case, Sentence], ...]:
        """Every case with its analysed problem sentence."""
        return tuple(zip(self._cases, self._sentences, strict=True))

    def add(self, case: Case) -> None:
        index = len(self._cases)
        sentence = self._language.analyse(case.problem)
        self._cases.append(case)
        self._sentences.append(sentence)
        for lemma in {t.lemma for t in sentence.tokens}:
            self._postings.setdefault(lemma, []).append(index)
        self._by_topic.setdefault(case.topic, []).append(index)
        if not case.learned:
            self._basic_by_topic.setdefault(case.topic, []).append(index)
        self._by_state.setdefault(frozenset(case.initial_state.items()), index)

    def _posting_array(self, lemma: str) -> npt.NDArray[np.intp] | None:
        posting = self._postings.get(lemma)
        if not posting:
            return None
        cached = self._arrays.get(lemma)
        if cached is None or len(cached) != len(posting):
            cached = np.asarray(posting, dtype=np.intp)
            self._arrays[lemma] = cached
        return cached

    def _shortlist(
        self, sentence: Sentence, topics: tuple[str, ...], size: int | None = SHORTLIST
    ) -> list[int]:
        allowed = [i for t in topics for i in self._by_topic.get(t, [])]
        if size is None or len(allowed) <= size:
            return allowed
        n = len(self._cases)
        scores = np.zeros(n)
        for lemma in {t.lemma for t in sentence.tokens}:
            posting = self._posting_array(lemma)
            if posting is not None:
                scores[posting] += math.log(1.0 + n / len(posting))  # IDF-weighted overlap
        if len(topics) < len(self._by_topic):
            mask = np.full(n, -1.0)
            mask[np.asarray(allowed, dtype=np.intp)] = 0.0
            scores = np.where(mask == 0.0, scores, -1.0)
        k = min(size, n)
        top = np.argpartition(-scores, k - 1)[:k]
        ranked = [int(i) for i in top[np.argsort(-scores[top], kind="stable")] if scores[i] >= 0]
        return ranked

    def retrieve(
        self,
        sentence: Sentence,
        state: Mapping[str, str],
        topics: tuple[str, ...] = ("ask", "sort"),
        retriever: Retriever | None = None,
    ) -> list[Retrieved]:
        """Steps 1-3: the candidate cases of ``topics``, best first (``retriever``: another
        configuration than the index's own)."""
        how = retriever or self.retriever
        out = []
        for i in self._shortlist(sentence, topics, how.shortlist):
            case = self._cases[i]
            sent = self._language.sentence_similarity(sentence, self._sentences[i])  # eqs. 3-4
            struct = state_similarity(state, case.initial_state) if how.sentence_weight < 1 else 0.0
            out.append(Retrieved(case, how.score(sent, struct), sent, struct))
        out.sort(key=lambda r: (-r.similarity, r.case.id))  # step 3
        return out

    def best(
        self,
        sentence: Sentence,
        state: Mapping[str, str],
        topics: tuple[str, ...] = ("ask", "sort"),
        retriever: Retriever | None = None,
    ) -> Retrieved | None:
        """Step 4: the most similar case, or None when none reaches the threshold."""
        how = retriever or self.retriever
        ranked = self.retrieve(sentence, state, topics, how)
        if ranked and ranked[0].similarity >= how.threshold:
            return ranked[0]
        return None

    def reuse(self, state: Mapping[str, str], topic: str) -> Case | None:
        """The case whose initial state best fits a complete desire (Section IV-F reuse).

        An exact state is found by hash; otherwise the basic cases are scanned (learned cases
        reuse a basic case's solution, so scanning them adds nothing but time).
        """
        exact = self._by_state.get(frozenset(state.items()))
        if exact is not None and self._cases[exact].topic == topic:
            return self._cases[exact]
        best: tuple[float, str, Case] | None = None
        for i in self._basic_by_topic.get(topic, []):
            case = self._cases[i]
            key = (state_similarity(state, case.initial_state), case.id, case)
            if best is None or key[:2] > best[:2]:
                best = key
        return best[2] if best else None
