"""What both baselines share: one shot from the first utterance to an answer or an action."""

from __future__ import annotations

from abc import ABC, abstractmethod

from sortbot.dialogue.render import Renderer
from sortbot.dialogue.reply import Explanation, Reply
from sortbot.language.base import Language, Parse
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import Belief, build_belief, vocabulary
from sortbot.reasoning.desire import Desire, Topic, replenish
from sortbot.reasoning.intention import Intention, intention_for
from sortbot.reasoning.interaction import Assessment, assess_ask, assess_sort
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SemanticMap


class OneShot(ABC):
    """A mechanism without dialogue: it acts on the first utterance or fails (Fig. 3)."""

    name = "baseline"

    def __init__(
        self,
        scene: SemanticMap,
        language: Language,
        cases: CaseBase | None = None,
        *,
        lexicon: Lexicon | None = None,
        learn: bool = False,
    ) -> None:
        self.language = language
        self.lexicon = lexicon or Lexicon.load()
        self.cases = cases or CaseBase.load(language)
        self.render = Renderer.load(language.code, self.lexicon)
        self.book = self.render.book
        destinations = self.cases.destination_names(self.lexicon)
        self.belief: Belief = build_belief(scene, self.lexicon, destinations)
        self.vocab = vocabulary(self.belief)
        self._done = False

    def greet(self) -> Reply:
        return Reply(self.book.say("greet"), "greet")

    def step(self, utterance: str) -> Reply:
        if self._done:
            return self._fail("one request per session")
        self._done = True
        parse = self.language.parse(utterance, self.vocab)
        topic = self.topic(parse)
        if topic is None:
            return self._fail("no case or rule fits the request")
        desire, _ = replenish(Desire(topic=topic), parse, (), self.vocab.containers)
        if not desire.slot_values():
            return self._fail("no attribute could be extracted")
        outcome = (
            assess_sort(self.belief, desire) if topic == "sort" else assess_ask(self.belief, desire)
        )
        return self._act(outcome)

    @abstractmethod
    def topic(self, parse: Parse) -> Topic | None:
        """The topic the mechanism assigns to the utterance, or None when it cannot."""

    def _act(self, outcome: Assessment) -> Reply:
        note = (f"map_match={outcome.map_match}",)
        if outcome.kind == "inform":
            answer = (
                {"count": outcome.count}
                if outcome.key == "inform_count"
                else {"objects": [t.id for t in outcome.objects]}
            )
            return Reply(
                self.render.outcome(outcome, self.belief),
                "inform",
                (),
                None,
                answer,
                Explanation(topic=outcome.desire.topic, notes=note),
            )
        if outcome.kind == "complete":
            intention = self._intention(outcome)
            return Reply(
                self.book.say("execute"),
                "execute",
                (),
                intention,
                None,
                Explanation(topic="sort", notes=note),
            )
        why = (
            "the desire is incomplete"
            if outcome.kind == "ask"
            else "the desire does not fit the scene"
        )
        return self._fail(
            f"{why} ({', '.join(outcome.slots) or outcome.key}); no dialogue to repair it"
        )

    def _intention(self, outcome: Assessment) -> Intention:
        case = self.cases.index.reuse(outcome.desire.slot_values(), "sort")
        return intention_for(outcome, case.solution if case is not None else (), self.cases.home)

    def _fail(self, why: str) -> Reply:
        text = self.book.say("cannot", why=why)
        return Reply(text, "fail", (), explanation=Explanation(notes=(why,)))
