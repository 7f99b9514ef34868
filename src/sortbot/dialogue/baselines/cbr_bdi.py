"""Traditional CBR-BDI (the paper's Section III, Fig. 3).

The desire is the first utterance; retrieval finds the most similar case by the sentence
similarity of eqs. 3-4 alone (no slot agreement, no dialogue); its attributes are extracted,
map-matched against the scene, and its solution reused. An incomplete desire or one that does
not fit the scene cannot be repaired: the mechanism fails.
"""

from __future__ import annotations

from sortbot.dialogue.baselines.common import OneShot
from sortbot.language.base import Parse
from sortbot.reasoning.desire import Topic
from sortbot.reasoning.retrieval import SIMILARITY_THRESHOLD


class CbrBdi(OneShot):
    name = "cbr-bdi"

    def topic(self, parse: Parse) -> Topic | None:
        best: tuple[float, Topic] | None = None
        for case, sentence in self.cases.index.analysed:
            score = self.language.sentence_similarity(parse.sentence, sentence)  # eqs. 3-4
            if best is None or score > best[0]:
                best = (score, case.topic)
        if best is None or best[0] < SIMILARITY_THRESHOLD:
            return None
        return best[1]
