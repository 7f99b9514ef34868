"""Traditional CBR-BDI (the paper's Section III, Fig. 3).

The desire is the first utterance; retrieval finds the most similar case by the sentence
similarity of eqs. 3-4 alone (no slot agreement, no dialogue); its attributes are extracted,
map-matched against the scene, and its solution reused. An incomplete desire or one that does
not fit the scene cannot be repaired: the mechanism fails.

Its retrieval is the proposed mechanism's case index configured with
:data:`~sortbot.reasoning.retrieval.SENTENCE_ONLY` (retrieval as a value), not a second
implementation.
"""

from __future__ import annotations

from sortbot.dialogue.baselines.common import OneShot
from sortbot.language.base import Parse
from sortbot.reasoning.retrieval import SENTENCE_ONLY
from sortbot.reasoning.slots import TOPICS, Topic


class CbrBdi(OneShot):
    name = "cbr-bdi"

    def topic(self, parse: Parse) -> Topic | None:
        best = self.cases.index.best(parse.sentence, {}, TOPICS, retriever=SENTENCE_ONLY)
        return best.case.topic if best is not None else None
