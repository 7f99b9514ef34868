"""The similarity test of Section V (the paper's 86.81%): does retrieval return the basic case
a paraphrase was written from?"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

from sortbot.eval.episodes import Episode
from sortbot.eval.runner import Resources
from sortbot.reasoning.belief import build_belief, vocabulary
from sortbot.reasoning.desire import Desire, replenish
from sortbot.reasoning.retrieval import topics_for


@dataclass(frozen=True)
class SimilarityResult:
    episode: Episode
    expected: str
    got: str | None
    similarity: float

    @property
    def correct(self) -> bool:
        return self.got == self.expected


def similarity_test(
    episodes: Iterable[Episode], res: Resources, tick: Callable[[], None] | None = None
) -> list[SimilarityResult]:
    out = []
    for ep in episodes:
        if ep.case is None:
            continue
        lang = res.language(ep.lang)
        cases = res.case_base(ep.lang)
        belief = build_belief(
            res.scene(ep.scene), res.lexicon, cases.destination_names(res.lexicon)
        )
        vocab = vocabulary(belief)
        parse = lang.parse(ep.say, vocab)
        topics = topics_for(parse)
        topic = topics[0] if len(topics) == 1 else None
        desire = Desire(topic=topic)  # type: ignore[arg-type]
        state = replenish(desire, parse, (), vocab.containers)[0].slot_values()
        ranked = cases.index.retrieve(parse.sentence, state, topics)
        basic = [r for r in ranked if not r.case.learned]
        top = basic[0] if basic else None
        out.append(
            SimilarityResult(
                ep, ep.case, top.case.id if top else None, top.similarity if top else 0.0
            )
        )
        if tick:
            tick()
    return out
