"""The state one conversation holds, and the views every part of a turn reads.

:class:`SessionCore` owns the dialogue state (the pending desire, what was just asked, the
intention awaiting confirmation), the scene's belief and this turn's parses; the parts of a turn
(:mod:`.reading`, :mod:`.other`, :mod:`.commands`, :mod:`.memory`, :mod:`.reuse`, :mod:`.turns`,
:mod:`.confirmation`) build on it, and :class:`~sortbot.dialogue.session.Session` puts them
together. Nothing is global: two sessions in one process never interfere.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from sortbot.dialogue.discourse import Markers, markers, without_spans
from sortbot.dialogue.phrases import Phrasebook
from sortbot.dialogue.render import Renderer
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.state import (
    Confirming,
    Discussing,
    Done,
    Idle,
    Pending,
    Plan,
    Refusal,
    State,
)
from sortbot.language.base import Language, Parse, Vocabulary
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import Belief, Thing, build_belief, vocabulary
from sortbot.reasoning.desire import Desire
from sortbot.reasoning.interaction import robot_chose_destination, robot_chose_objects
from sortbot.reasoning.learning import CaseBase
from sortbot.reasoning.slots import Slot
from sortbot.scene.model import SemanticMap


class SessionCore:
    """The state of one conversation about one scene, and its views."""

    def __init__(
        self,
        scene: SemanticMap,
        language: Language,
        cases: CaseBase | None = None,
        *,
        lexicon: Lexicon | None = None,
        phrasebook: Phrasebook | None = None,
        learn: bool = True,
        retain_after_execution: bool = False,
    ) -> None:
        self.language = language
        self.lexicon = lexicon or Lexicon.load()
        self.cases = cases or CaseBase.load(language)
        self.learn = learn
        self.retain_after_execution = retain_after_execution
        self.render = Renderer.load(language.code, self.lexicon, phrasebook)
        self.book = self.render.book
        self.state: State = Idle()
        self._parses: dict[str, Parse] = {}  # this turn's parses, by text
        self.plan = Plan()  # several commands said at once: those ready, those to come
        self.history: list[Done] = []  # what was executed, oldest first
        #: what the last executed undo put back, until something is moved again
        self.put_back: tuple[Thing, ...] = ()
        #: the last proposal refused ("no") and how often in a row
        self._refusals = Refusal()
        #: how often each sentence was said in the task under way (none a third time)
        self._said: dict[str, int] = {}
        self._last_act = ""  # the last reply's act ("execute": a correction may move it again)
        #: the scene's own belief while a plan is discussed against the table as it will be
        #: after an undo ("put it back and put it in the right basket"); None otherwise
        self._world: tuple[Belief, Vocabulary] | None = None
        #: the question the last turn answered, and the one the turn before answered ("how
        #: many balls?" -> "and cubes?" asks it again about the cubes)
        self._answered: Desire | None = None
        self._answered_before: Desire | None = None
        #: the object under discussion was said definite with no number (把火龙果): "how
        #: many?" about it asks which one, or how many
        self._either_number = False
        self.update_scene(scene)

    def _said_back(self, words: Sequence[str]) -> str:
        """The sentence saying back words the robot did not understand, each quoted (three at
        most), with the gap before the next sentence: the one way a word it could not read
        reaches a reply (an unknown word, a meaning-changing word it cannot act on, a word
        said of an object it cannot judge), worded by the phrasebook's ``unread``; an outline
        the scene cannot judge (长长的 of things of no known proportions) by ``unjudged``."""
        w = self.render.w
        code = self.language.code
        shapes = [x for x in words if self.lexicon.lookup(x, code, "shapes")]
        unread = [x for x in words if x not in shapes]
        out = ""
        if unread:
            out += self.book.say("unread", words=w.quote(tuple(unread)[:3])) + w.sentence_gap
        if shapes:
            # 长长的 where no one knows which thing is long: a word read, a look not judged
            out += self.book.say("unjudged", words=w.quote(tuple(shapes)[:1])) + w.sentence_gap
        return out

    def _is_command(self, text: str, whole: bool = False) -> bool:
        """A piece that is a command of its own: a sorting verb with an object, or an object
        with a destination (``whole``: the object and the destination both said)."""
        p = self._lp(text, self.vocab)
        rest = p.obj.empty and self._rest_of_objects(text)  # ("put the rest away")
        if p.interrogative is not None or (p.obj == p.dest and not rest):
            return False  # a question, or a bare phrase that answers either slot
        said = not p.obj.empty or rest
        if whole:
            return said and not p.dest.empty
        return (p.sort_cue and said) or (said and not p.dest.empty)

    def _rest_of_objects(self, text: str) -> bool:
        """``text`` says its objects as what is left ("the others in the left basket", 剩下的
        放左边): a ``rest`` marker that says nothing of where things go (放到其他篮子 does), in
        a request, not a question (``dialogue.remainder``)."""
        m = markers(self.language.code)
        spans = m.rest_said(text)
        if not spans:
            return False
        p = self._lp(text, self.vocab)
        if p.interrogative is not None:
            return False
        return self._lp(without_spans(text, spans), self.vocab).dest == p.dest

    def _cannot_act_on(self, word: str, text: str) -> Reply:
        """The reply to a request holding a word that changes its meaning and that the robot
        cannot act on ("or", "unless", a "stay" it could not read as leaving a thing out): the
        word and the part it is in are said back, and nothing moves."""
        part = text if len(text) <= 80 else text[:77] + "..."
        return Reply(self.book.say("not_understood_word", word=word, part=part), "ask", self._asked)

    # -- state views ----------------------------------------------------------------------------
    @property
    def _pending(self) -> Pending | None:
        """The desire under discussion (or awaiting confirmation), if any."""
        s = self.state
        return s.pending if isinstance(s, Discussing | Confirming) else None

    @property
    def _asked(self) -> tuple[Slot, ...]:
        """The slots the robot just asked or complained about."""
        return self.state.asked if isinstance(self.state, Discussing) else ()

    @property
    def _last_key(self) -> str:
        return self.state.key if isinstance(self.state, Discussing) else ""

    def _robot_chose(self) -> str | None:
        """The side of the proposal awaiting confirmation that the robot chose itself among
        several that fit ("a green apple": which apple; "any basket": which basket), when it
        chose only one of them; None otherwise."""
        s = self.state
        if not isinstance(s, Confirming) or s.before:
            return None
        objects = robot_chose_objects(s.assessment)
        destination = robot_chose_destination(self.belief, s.assessment)
        if objects == destination:
            return None
        return "obj" if objects else "dest"

    def _turns_down_choice(self, parse: Parse, text: str, m: Markers) -> bool:
        """ "No, the other one", "not that one", "another one", "the other apple": the user
        turns down the objects the robot chose, saying nothing of what else they should be
        (nothing but the kind of those chosen) and nothing that only a container can be."""
        s = self.state
        if self._robot_chose() != "obj" or not isinstance(s, Confirming):
            return False
        # 另一个, 换一个: "one" says no new number when the robot chose one
        qty = None if parse.qty == len(s.assessment.objects) else parse.qty
        if parse.interrogative is not None or qty is not None or parse.any_choice:
            return False
        kinds = {t.name for t in s.assessment.objects}
        said = (parse.obj, parse.dest) + ((parse.exclude,) if parse.exclude is not None else ())
        for mention in said:
            rest = replace(mention, name=None, names=frozenset(), word=None, other=False)
            if not rest.empty or not mention.named <= kinds or mention.unknown_name:
                return False
        other = parse.obj.other or parse.dest.other or m.says(text, m.others)
        that_one = parse.exclude is not None  # "not that one", "not this apple"
        return (other or that_one) and not parse.unknown

    def _discuss(
        self, pending: Pending | None, asked: tuple[Slot, ...] = (), key: str = ""
    ) -> None:
        self.state = Idle() if pending is None else Discussing(pending, asked, key)

    # -- scene ----------------------------------------------------------------------------------
    def update_scene(self, scene: SemanticMap) -> None:
        """Take a new semantic map (e.g. after the robot moved things)."""
        self.scene, self._world = scene, None
        destinations = self.cases.destination_names(self.lexicon)
        self.belief: Belief = build_belief(scene, self.lexicon, destinations)
        self.vocab = vocabulary(self.belief)
        self.render.scene(self.vocab.names)

    def _suppose(self, belief: Belief) -> None:
        """Discuss what follows against ``belief`` (the table as an undo will leave it) until
        the plan is executed or dropped."""
        if self._world is None:
            self._world = (self.belief, self.vocab)
        self.belief = belief

    def _drop_plan(self) -> None:
        """No plan any more: the commands said together are gone, and the belief is the
        scene's own again."""
        self.plan = Plan()
        if self._world is not None:
            self.belief, self.vocab = self._world
            self._world = None

    def _lp(self, text: str, vocab: Vocabulary | None = None) -> Parse:
        """The language layer's parse of ``text``, once per turn (pieces are parsed again
        while splitting several commands and exclusions)."""
        found = self._parses.get(text)
        if found is None:
            found = self.language.parse(text, vocab or self.vocab)
            self._parses[text] = found
            self.render.heard(found.obj, found.dest)  # replies keep the user's words
        return found
