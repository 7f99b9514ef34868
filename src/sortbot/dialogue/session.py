"""A conversation with the robot: one utterance in, one :class:`Reply` out (Algorithm 1).

The session holds the dialogue state (the pending desire, what was just asked, the intention
awaiting confirmation) and nothing global: two sessions in one process never interfere.
"""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.discourse import (
    Exclusion,
    Markers,
    exclusion_readings,
    joined_by_and,
    markers,
    split_commands,
)
from sortbot.dialogue.errors import DialogueError
from sortbot.dialogue.phrases import Phrasebook
from sortbot.dialogue.render import Renderer
from sortbot.dialogue.reply import Explanation, Reply
from sortbot.dialogue.state import (
    AwaitingWorld,
    Confirming,
    Discussing,
    Done,
    Idle,
    Pending,
    Plan,
    State,
)
from sortbot.dialogue.strategy import escalate
from sortbot.language.base import Language, Mention, Parse, Vocabulary
from sortbot.language.lexicon import Lexicon
from sortbot.language.text import prepare
from sortbot.reasoning.belief import Belief, Thing, build_belief, vocabulary
from sortbot.reasoning.cases import PICK_AND_PLACE, Case
from sortbot.reasoning.desire import (
    Change,
    Desire,
    ObjectSpec,
    keep_restated,
    refine_place,
    replenish,
)
from sortbot.reasoning.intention import Intention, return_solution, reuse_solution
from sortbot.reasoning.interaction import Assessment, assess_ask, assess_sort, without_location
from sortbot.reasoning.learning import LEARN_THRESHOLD, CaseBase
from sortbot.reasoning.matching import fits, sum_expobj
from sortbot.reasoning.retrieval import Retrieved
from sortbot.reasoning.slots import SORT_SLOTS, Slot, Topic, about_destination, about_object
from sortbot.scene.model import SemanticMap

#: Longest utterance the session reads (longer input is cut, not refused).
MAX_UTTERANCE = 2000


class Session:
    """One conversation about one scene.

    With ``retain_after_execution``, a confirmed sorting desire is learned only once
    :meth:`report_outcome` says the executed intention succeeded (the whole loop checks the
    world first); otherwise it is learned when the user confirms.
    """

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
        #: the last proposal refused ("no") and how often in a row
        self._refusals: tuple[tuple[object, ...], int] = ((), 0)
        self._said: tuple[str, int] = ("", 0)  # the last reply's text and how often in a row
        self.update_scene(scene)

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

    def _discuss(
        self, pending: Pending | None, asked: tuple[Slot, ...] = (), key: str = ""
    ) -> None:
        self.state = Idle() if pending is None else Discussing(pending, asked, key)

    # -- scene ----------------------------------------------------------------------------------
    def update_scene(self, scene: SemanticMap) -> None:
        """Take a new semantic map (e.g. after the robot moved things)."""
        self.scene = scene
        destinations = self.cases.destination_names(self.lexicon)
        self.belief: Belief = build_belief(scene, self.lexicon, destinations)
        self.vocab = vocabulary(self.belief)

    # -- turns ----------------------------------------------------------------------------------
    def greet(self) -> Reply:
        return Reply(self.book.say("greet"), "greet")

    def step(self, utterance: str) -> Reply:
        """One user turn."""
        reply = self._step(utterance)
        text, times = self._said
        times = times + 1 if reply.text == text else 1
        if times > 2:
            # the third time in a row: no sentence is said verbatim more than twice
            self.state = Idle()
            reply = Reply(self.book.say("stuck"), "ask", ("interrogative", "Obj_name"))
            times = 1 if reply.text != text else times
        self._said = (reply.text, times)
        return reply

    def _lp(self, text: str, vocab: Vocabulary | None = None) -> Parse:
        """The language layer's parse of ``text``, once per turn (pieces are parsed again
        while splitting several commands and exclusions)."""
        found = self._parses.get(text)
        if found is None:
            found = self.language.parse(text, vocab or self.vocab)
            self._parses[text] = found
        return found

    def _step(self, utterance: str) -> Reply:
        self._parses = {}
        prepared = prepare(utterance, MAX_UTTERANCE)
        if prepared.junk:
            # "{{7*7}}", "-2": no number to act on, and nothing else is read around it
            text = self.book.say("not_understood", words=self.render.w.quote(prepared.junk[:3]))
            return Reply(text, "ask", self._asked or ("interrogative", "Obj_name"))
        text = prepared.text
        if not text:
            return self._repeat_or_greet()
        if isinstance(self.state, AwaitingWorld):
            self.state = Idle()  # the world never reported: nothing is learned from it
        m = markers(self.language.code)
        word = m.unhandled_word(text)
        if word is not None and not self._lp(text).any_choice:  # "the left or the right, any"
            # "or", "unless": a word that changes the meaning is said back, and nothing moves
            part = text if len(text) <= 80 else text[:77] + "..."
            return Reply(
                self.book.say("not_understood_word", word=word, part=part), "ask", self._asked
            )
        text = self._without_echo(text)
        memory = self._memory_turn(text, m)
        if memory is not None:
            return memory
        if not isinstance(self.state, Confirming):
            pieces = self._commands(text, m)
            if isinstance(pieces, Reply):
                return pieces
            if len(pieces) > 1:
                text, self.plan = pieces[0], Plan((), pieces[1:])
            elif not isinstance(self.state, Discussing):
                self.plan = Plan()  # a new request: an old plan is gone
        parse = self._parse(text, m)
        parse = self._opposite(parse, text, m) or self._other(parse, text, m)
        if self.plan.queue and parse.dest.empty and not parse.obj.empty:
            later = self._lp(self.plan.queue[0], self.vocab)
            if not later.dest.empty:
                parse = replace(parse, dest=later.dest, sort_cue=True)  # "A and B into X"
        if isinstance(self.state, Confirming):
            return self._on_confirmation(parse, self.state)
        return self._on_utterance(parse)

    # -- beyond the paper: exclusion, several commands, undo and memory (issue 9 §2) ------------
    def _without_echo(self, text: str) -> str:
        """ "no plums? fine, a lemon then", "没有红的？那就拿绿的": a question that echoes the
        robot's words and is followed by more is no request: what follows is."""
        for mark in ("?", "？"):
            head, sep, rest = text.partition(mark)
            if not sep or not rest.strip(" ,，.。!！"):
                continue
            said = self._lp(head + mark, self.vocab)
            after = self._lp(rest, self.vocab)
            if said.interrogative is None and not (after.obj.empty and after.dest.empty):
                return rest.strip(" ,，")
        return text

    def _other(self, parse: Parse, text: str, m: Markers) -> Parse:
        """ "sorry, I mean the other basket", "I meant the other banana", 另一个篮子: the one of
        that kind that is not the one meant so far (when there is exactly one such); what the
        withdrawn one was (its colour, its place) goes with it."""
        if not (parse.obj.other or parse.dest.other or m.says(text, m.others)):
            return parse
        bare = parse.obj == parse.dest  # "the other one": the slot asked decides
        side = self._other_side(parse, bare)
        if side == "dest":
            dest = self._other_container(parse.dest)
            if dest is None:
                return parse
            named_container = set(parse.obj.names) & self.vocab.containers
            obj = Mention() if bare or named_container else parse.obj
            return replace(parse, dest=dest, obj=obj, correction=True)
        if side == "obj":
            others = self._other_objects(parse.obj)
            if others is None:
                return parse
            dest = Mention() if bare else parse.dest
            return replace(parse, obj=others, dest=dest, correction=True)
        return parse

    def _opposite(self, parse: Parse, text: str, m: Markers) -> Parse | None:
        """ "Oh, it's on the other side": the direction meant so far, flipped (the object's
        when the robot asked about the object's place, else the destination's)."""
        if not m.says(text, m.other_side):
            return None
        pending = self._pending
        if pending is None or pending.desire.topic != "sort":
            return None
        about_obj = bool(self._asked) and self._asked[0] == "Obj_location"
        spec = pending.desire.obj if about_obj else pending.desire.dest
        flipped = _OPPOSITE.get(spec.location or "")
        if flipped is None or spec.also is not None:
            return None
        said = Mention(location=flipped)  # type: ignore[arg-type]  # its colour stays
        if about_obj:
            return replace(parse, obj=said, dest=Mention(), correction=True)
        return replace(parse, dest=replace(said, name=spec.name, names=spec.names), obj=Mention(),
                       correction=True)  # fmt: skip

    def _other_side(self, parse: Parse, bare: bool) -> str | None:
        """Whether "other" is about the destination or the object."""
        containers = self.vocab.containers
        if not bare and parse.dest.other:
            return "dest"
        if not bare and parse.obj.other:
            return "dest" if set(parse.obj.names) & containers else "obj"
        said = {n for mm in (parse.obj, parse.dest) for n in (mm.name, *mm.names) if n}
        if said & containers:
            return "dest"
        if bare and self._asked:
            return "dest" if about_destination(self._asked[0]) else "obj"
        return "dest" if any(about_destination(s) for s in self._asked) else None

    def _other_container(self, said: Mention) -> Mention | None:
        current = self._current_destination()
        if current is None:
            return None
        peers = [c for c in self.belief.containers if c.id != current.id]
        named = [c for c in peers if said.names and c.name in said.names]
        same = [c for c in peers if c.name == current.name]
        pool = named or same or peers
        if len(pool) != 1:
            return None
        other = pool[0]
        return Mention(
            name=other.name,
            names=frozenset({other.name}),
            word=other.label or other.name,
            color=other.color,
            location=self.render.relative_location(other, self.belief),  # type: ignore[arg-type]
            other=True,
        )

    def _other_objects(self, said: Mention) -> Mention | None:
        """The objects of the same kind that are not the ones the robot was about to take."""
        current = self._current_objects()
        kinds = {t.name for t in current}
        names = set(said.names) or kinds
        if not current or len(names) != 1:
            return None
        ids = {t.id for t in current}
        described = ObjectSpec(names=frozenset(names), color=said.color, size=said.size)
        pool = [
            t
            for t in self.belief.on_platform()
            if t.name in names and t.id not in ids and fits(t, described)  # 另外一个绿苹果
        ]
        if not pool or len(pool) > len(current):
            return None  # several others: which of them is discussed, not guessed
        colors, sizes = {t.color for t in pool}, {t.size_class for t in pool}
        (name,) = names
        spec = Mention(
            name=name,
            names=frozenset(names),
            word=said.word or name,
            color=colors.pop() if len(colors) == 1 else None,
            size=sizes.pop() if len(sizes) == 1 else None,
            other=True,
        )
        if any(fits(t, spec) for t in current):
            return None  # the others look the same: nothing but a place tells them apart
        return spec

    def _current_objects(self) -> tuple[Thing, ...]:
        s = self.state
        if isinstance(s, Confirming):
            return s.assessment.objects
        if isinstance(s, Discussing) and s.pending.desire.topic == "sort":
            return assess_sort(self.belief, s.pending.desire).objects
        return ()

    def _current_destination(self) -> Thing | None:
        s = self.state
        if isinstance(s, Confirming):
            return s.assessment.destination
        if isinstance(s, Discussing) and s.pending.desire.dest_id is not None:
            return self.belief.get(s.pending.desire.dest_id)
        return None

    def _parse(self, text: str, m: Markers) -> Parse:
        """The language layer's parse, with an exclusion read apart ("except the big one")."""
        ex = self._exclusion(text, m)
        if ex is None:
            return self._strict_containers(self._lp(text, self.vocab))
        main = self._strict_containers(self._lp(ex.main, self.vocab))
        left_out = self._lp(ex.excluded, self.vocab)
        spec = left_out.obj if not left_out.obj.empty else left_out.dest
        if spec.empty:
            return replace(main, unknown=(*main.unknown, ex.excluded))
        if main.qty is None:
            main = replace(main, qty="all")  # "everything but the red ones"
        return replace(main, exclude=spec)

    def _exclusion(self, text: str, m: Markers) -> Exclusion | None:
        """The reading of an exclusion whose left-out part is one phrase with no destination
        and whose main part keeps the destination, the longest such first."""
        if not m.says(text, m.excepts):
            return None  # (most turns: no tagging spent on them)
        verbs = frozenset(
            t.text.lower() for t in self.language.analyse(text).tokens if t.pos == "VERB"
        )
        start = m.find(text, m.excepts)[0][0]
        before = self._lp(text[:start], self.vocab) if m.spaced and start else None
        several = before is not None and before.plural is True and not before.obj.empty
        readings = exclusion_readings(text, m, verbs, several)
        for ex in readings:
            main, left_out = self._lp(ex.main, self.vocab), self._lp(ex.excluded, self.vocab)
            no_dest = left_out.dest.empty or left_out.dest == left_out.obj
            if no_dest and not left_out.obj.empty and not main.dest.empty:
                return ex
        return readings[-1] if readings else None

    def _commands(self, text: str, m: Markers) -> tuple[str, ...] | Reply:
        """The commands of one utterance, in order; a Reply when an "and" joins two objects
        the robot cannot take as one request (it says which part, and does nothing)."""
        pieces: list[str] = []
        for piece in split_commands(text, m):
            excepting = any(s == 0 for s, _ in m.find(piece, m.excepts))  # "…, but not X"
            if pieces and (
                excepting
                or not (self._is_command(piece) and self._is_command(pieces[-1], whole=True))
            ):
                pieces[-1] += (", " if m.spaced else "，") + piece  # one command after all
            else:
                pieces.append(piece)
        out: list[str] = []
        for piece in pieces:
            joined = joined_by_and(piece, m)
            if joined is None:
                out.append(piece)
                continue
            left, right = piece[: joined[0]].strip(" ,，"), piece[joined[1] :].strip(" ,，")
            gapped = self._gapped(left, right, m)
            if self._is_command(left, whole=True) and self._is_command(gapped):
                out.extend((left, gapped))
            elif self._shares_destination(left, gapped, m):
                out.extend((left, gapped))  # "put A and B in X": two tasks, one destination
            elif (
                self._two_objects(left, right, m) and not self._both_named(piece, left, right)
            ) or self._two_places(left, right):
                part = piece if len(piece) <= 80 else piece[:77] + "..."
                return Reply(self.book.say("not_understood_part", part=part), "ask", self._asked)
            else:
                out.append(piece)
        return tuple(out) or (text,)

    def _shares_destination(self, left: str, gapped: str, m: Markers) -> bool:
        """ "put the lemon and the banana in the box": a command with a verb and an object but
        no destination, joined to one that says where; both go there."""
        if self._verb_first(left, m) is None or not self._is_command(gapped, whole=True):
            return False
        a = self._lp(left, self.vocab)
        return a.dest.empty and not a.obj.empty and a.interrogative is None

    def _is_command(self, text: str, whole: bool = False) -> bool:
        """A piece that is a command of its own: a sorting verb with an object, or an object
        with a destination (``whole``: the object and the destination both said)."""
        p = self._lp(text, self.vocab)
        if p.interrogative is not None or p.obj == p.dest:
            return False  # a question, or a bare phrase that answers either slot
        if whole:
            return not p.obj.empty and not p.dest.empty
        return (p.sort_cue and not p.obj.empty) or (not p.obj.empty and not p.dest.empty)

    def _verb_first(self, text: str, m: Markers) -> str | None:
        """The sorting verb a piece starts with ("put", "把"), if any."""
        heads = [text.split()[0]] if m.spaced and text.split() else [text[:1], text[:2]]
        for head in heads:
            if head and self._lp(head, self.vocab).sort_cue:
                return head
        return None

    def _gapped(self, left: str, right: str, m: Markers) -> str:
        """ "put A in X and B in Y": the second clause shares the first one's verb."""
        verb = self._verb_first(left, m)
        if verb is None or self._verb_first(right, m) is not None:
            return right
        return f"{verb} {right}" if m.spaced else verb + right

    def _two_places(self, left: str, right: str) -> bool:
        """ "what is in the brown basket and the box?": a question about two containers (one
        question at a time: said back, not read as boxes in the basket)."""
        a, b = self._lp(left, self.vocab), self._lp(right, self.vocab)
        if a.interrogative is None or a.ask_location is None or a.ask_location.empty:
            return False
        named = set(b.obj.names) | set(b.dest.names)
        return bool(named) and named <= self.vocab.containers

    def _both_named(self, piece: str, left: str, right: str) -> bool:
        """ "the lemon and the banana": the language read the two names as one phrase."""
        names = set(self._lp(piece, self.vocab).obj.names)
        said = [self._lp(t, self.vocab).obj for t in (left, right)]
        return len(names) > 1 and all(s.name in names for s in said)

    def _two_objects(self, left: str, right: str, m: Markers) -> bool:
        """ "the red one and the green one": two object phrases joined, no verb after "and"."""
        a, b = self._lp(left, self.vocab), self._lp(right, self.vocab)
        if self._verb_first(right, m) is not None and not b.dest.empty:
            return False  # "grab X and put it into Y": one command, two verbs
        if b.obj.empty or a.obj.empty or "all" in (a.qty, b.qty):
            return False
        return (b.obj.name, b.obj.color, b.obj.size) != (a.obj.name, a.obj.color, a.obj.size)

    def _memory_turn(self, text: str, m: Markers) -> Reply | None:
        """Undo and questions about what the robot did, answered from the session's history."""
        if m.says(text, m.undo):
            rest = self._beside_undo(text, m)
            if rest is not None:
                # "put it back and put it in the right basket instead": the second part is
                # not acted on, so it is said back and nothing moves (never half a request)
                part = rest if len(rest) <= 80 else rest[:77] + "..."
                return Reply(self.book.say("undo_and_more", part=part), "ask", self._asked)
            return self._undo()
        if m.says(text, m.what_did_you_do):
            if not self.history:
                return Reply(self.book.say("did_nothing"), "inform", (), None, {"objects": []})
            batch = self._last_batch()
            said = [self.book.say("did", **self._done_words(d, d.moved)) for d in batch]
            return Reply(
                self.render.w.sentence_gap.join(said),
                "inform",
                (),
                None,
                {"objects": [i for d in batch for i in d.intention.objects]},
            )
        if m.says(text, m.where_did_you_put):
            spec = self._lp(text, self.vocab).obj
            for done in reversed(self.history):
                moved = tuple(t for t in done.moved if fits(t, without_location(spec)))
                if moved:
                    return Reply(
                        self.book.say("did_put", **self._done_words(done, moved)),
                        "inform",
                        (),
                        None,
                        {"objects": [t.id for t in moved]},
                    )
        return None  # nothing of the kind was moved: an ordinary "where is …?" question

    def _beside_undo(self, text: str, m: Markers) -> str | None:
        """What an undo utterance asks for besides the undo ("…, and put it in the right
        basket instead"): the words left when the undo phrases are taken out, if they name
        an object, a destination or a question."""
        rest, at = [], 0
        for start, end in m.find(text, m.undo):
            rest.append(text[at:start])
            at = end
        rest.append(text[at:])
        if self._names_the_undone(rest[0]):
            rest[0] = ""  # "把那个苹果放回去": the object put back, said before the undo
        left = " ".join(r.strip(" ,，.。!！;；") for r in rest if r.strip(" ,，.。!！;；"))
        if not left:
            return None
        p = self._lp(left, self.vocab)
        if p.obj.empty and p.dest.empty and p.interrogative is None:
            return None  # "no, put it back please", "undo it, thanks"
        return left

    def _names_the_undone(self, before: str) -> bool:
        """The words before an undo name nothing else than what the last confirmation moved
        (把它放回去, 把大红苹果放回去)."""
        p = self._lp(before, self.vocab)
        if not p.dest.empty or p.interrogative is not None:
            return False
        if p.obj.empty:
            return True  # "把它放回去": no name, only the undo's own words
        if not self.history:
            return False
        spec = without_location(p.obj)
        return any(fits(t, spec) for d in self._last_batch() for t in d.moved)

    def _done_words(self, done: Done, moved: tuple[Thing, ...]) -> dict[str, str]:
        return {
            "objects": self.render.things(moved),
            "destination": self.render.container(done.destination, self.belief),
        }

    def _last_batch(self) -> tuple[Done, ...]:
        """What the last confirmation executed (several commands said at once: all of them)."""
        last = self.history[-1].batch
        return tuple(d for d in self.history if d.batch == last)

    def _undo(self) -> Reply:
        """ "put it back": return intentions for what the last confirmation moved, the last
        moved first, to be confirmed together."""
        if not self.history:
            return Reply(self.book.say("undo_nothing"), "inform", (), None, {"objects": []})
        steps = tuple((s.op, s.at, s.dz) for s in PICK_AND_PLACE)
        undos: list[tuple[Intention, Assessment]] = []
        tasks: list[str] = []
        for done in reversed(self._last_batch()):
            now = []
            for t in done.moved:
                current = next((b for b in self.belief.things if b.id == t.id), None)
                now.append((t.id, current.xyz if current else done.destination.xyz))
            intention = return_solution(
                steps, tuple(now), tuple(t.xyz for t in done.moved), done.destination.id,
                self.cases.home,
            )  # fmt: skip
            many = len(done.moved) > 1
            tasks.append(
                self.book.say(
                    "undo_task",
                    objects=self.render.things(done.moved),
                    container=self.render.container(done.destination, self.belief),
                    them=self.book.say("them" if many else "it"),
                    they_were=self.book.say("they_were" if many else "it_was"),
                )
            )
            undo = Assessment("complete", "undo", (), Desire(topic="sort"), objects=done.moved,
                              destination=done.destination)  # fmt: skip
            undos.append((intention, undo))
        (first, _), *_ = undos
        if len(undos) == 1:
            done = self.history[-1]
            many = len(done.moved) > 1
            text = self.book.say(
                "undo_confirm",
                objects=self.render.things(done.moved),
                container=self.render.container(done.destination, self.belief),
                them=self.book.say("them" if many else "it"),
                they_were=self.book.say("they_were" if many else "it_was"),
            )
        else:
            text = self.book.say(
                "confirm_several",
                first=tasks[0],
                rest=self.book.say("then_sep").join(tasks[1:]),
            )
        *before, (last, assessed) = undos
        pending = Pending(Desire(topic="sort"), None)
        self.state = Confirming(pending, last, assessed, before=tuple(before))
        rest = tuple(i for i, _ in undos[1:])
        return Reply(text, "confirm", (), first, then=rest)

    def _repeat_or_greet(self) -> Reply:
        return Reply(self.book.say("ask_task"), "ask", ("interrogative", "Obj_name"))

    def _strict_containers(self, parse: Parse) -> Parse:
        """A container word the lexicon knows as another kind names that kind, not the nearest.

        The language layer maps an absent container word to the most similar one in the scene
        ("bin" -> the basket). That is right while the scene has one kind of container; with
        several kinds, "the bucket" on a table with a bowl and a box is no bowl.
        """
        kinds = {t.name for t in self.belief.containers}
        if len(kinds) <= 1:
            return parse
        dest = self._strict(parse.dest)
        place = self._strict(parse.ask_location) if parse.ask_location is not None else None
        if dest is parse.dest and place is parse.ask_location:
            return parse
        return replace(parse, dest=dest, ask_location=place)

    def _strict(self, m: Mention) -> Mention:
        targets = m.names or frozenset({m.name} if m.name else ())
        if not targets or not m.word or not targets <= self.vocab.containers:
            return m
        lemma = self.language.analyse(m.word)
        words = {m.word.lower(), *(t.lemma for t in lemma.tokens)}
        lang = self.language.code
        if any(self.lexicon.lookup(w, lang, "categories") for w in words):
            return m  # "the container on the left": a category covers every kind
        meant = {c.key for w in words for c in self.lexicon.lookup(w, lang, "names")}
        if not meant or meant & targets:
            return m
        return replace(m, name=None, names=frozenset(), unknown_name=m.word)

    # -- topic selection and retrieval (Section IV-A-2) -----------------------------------------
    def _retrieve(
        self, parse: Parse, topics: tuple[Topic, ...], state: dict[str, str]
    ) -> Retrieved | None:
        return self.cases.index.best(parse.sentence, state, topics)

    def _on_utterance(self, parse: Parse) -> Reply:
        pending = self._pending
        if parse.interrogative is not None:
            if _off_topic(parse):
                return self._not_understood(parse, off_topic=True)
            return self._ask_turn(parse)
        asking = pending is not None and pending.desire.topic == "ask" and bool(self._asked)
        if asking and _fragment(parse):
            return self._ask_turn(parse)  # "which one?" -> "the one in the red basket"
        if parse.sort_cue or (pending is not None and pending.desire.topic == "sort"):
            return self._sort_turn(parse)
        if pending is not None and pending.desire.topic == "ask":
            return self._ask_turn(parse)
        # No keyword: let the case base decide (step 1 falls back to every topic).
        if parse.unknown and not (pending is not None):
            return self._not_understood(parse)
        if not _has_content(parse):
            return self._not_understood(parse)
        state = replenish(Desire(), parse, (), self.vocab.containers)[0].slot_values()
        return self._sort_turn(parse, self._retrieve(parse, ("ask", "sort"), state))

    def _not_understood(self, parse: Parse, off_topic: bool = False) -> Reply:
        if off_topic:
            text = self.book.say("off_topic")
        elif parse.unknown:
            words = self.render.w.quote(parse.unknown[:3])
            text = self.book.say("not_understood", words=words)
        elif parse.affirm is not None:
            text = self.book.say("nothing_to_confirm")
        else:
            text = self.book.say("off_topic")
        return Reply(
            text,
            "ask",
            ("interrogative", "Obj_name"),
            explanation=Explanation(notes=("no topic keyword, no slot, no similar case",)),
        )

    def _is_new_desire(self, parse: Parse, pending: Desire) -> bool:
        """A fresh command rather than more detail for the pending one."""
        if parse.correction or any(about_object(s) for s in self._asked if s != "Obj_qty"):
            return False
        new, old = parse.obj, pending.obj
        asked_dest = bool(self._asked) and all(about_destination(s) for s in self._asked)
        if asked_dest and not (new.name or new.unknown_name):
            return False  # "the green one over on the right" answers "which container?"
        if parse.sort_cue and (new.name or new.unknown_name) and not parse.dest.empty:
            return True  # a whole new command: "put the big apple in the left basket"
        if new.name and old.name and new.name != old.name and new.name not in old.names:
            return True  # (a member of the category said before refines it: 东西 -> 苹果)
        if new.color and old.color and new.color != old.color:
            return True
        return bool(new.size and old.size and new.size != old.size)

    def _sort_turn(self, parse: Parse, best: Retrieved | None = None) -> Reply:
        pending = self._pending
        changes: list[Change] = []
        if (
            pending is not None
            and pending.desire.topic == "sort"
            and not self._is_new_desire(parse, pending.desire)
        ):
            desire, changes = replenish(pending.desire, parse, self._asked, self.vocab.containers)
            # A new value for a slot the robot just questioned is an answer, not a change of mind.
            # After "no" -> "what should I change?" the answer is a change: it is said back.
            if self._last_key != "rejected":
                changes = [c for c in changes if c.slot not in self._asked]
            if self._last_key == "mm_none":
                desire = keep_restated(desire, parse.obj, self._asked, pending.desire)
                desire = self._substitute(desire, parse)
                desire = self._withdrawn(desire, parse.obj)
            if self._last_key == "mm_location" and not parse.correction:
                desire = replace(desire, obj=refine_place(pending.desire.obj, desire.obj))
            if self._last_key == "mm_dest_attr" and not parse.dest.empty:
                # the destination said again: its colour and size are the ones said now
                desire = replace(
                    desire, dest=replace(desire.dest, color=parse.dest.color, size=parse.dest.size)
                )
            retrieved = pending.retrieved
        else:
            desire, _ = replenish(Desire(topic="sort"), parse, (), self.vocab.containers)
            retrieved = best or self._retrieve(parse, ("sort",), desire.slot_values())
        if parse.any_choice:
            desire = replace(desire, any_choice=True)
        if not desire.slot_values():
            self.state = Idle()
            return self._not_understood(parse)
        outcome = assess_sort(self.belief, desire)
        return self._reply_for(outcome, changes, Pending(outcome.desire, retrieved))

    def _substitute(self, desire: Desire, parse: Parse) -> Desire:
        """ "There is no red object" -> "then the lemon": a named substitute that fits on its
        own replaces the description nothing fitted (not a red lemon)."""
        said = parse.obj
        if not (said.name or said.names) or self._fits_any(desire.obj):
            return desire
        if not self._fits_any(said):
            return desire
        return replace(desire, obj=said)

    def _fits_any(self, spec: ObjectSpec) -> bool:
        return bool(sum_expobj(self.belief.on_platform(), without_location(spec)))

    def _withdrawn(self, desire: Desire, said: Mention) -> Desire:
        """ "There is no red apple in the back row" -> "then the big one at the right end of
        the back row" (那就拿后排最右边那个大的): an answer that describes the object anew
        without restating the questioned attribute withdraws it, when nothing fits with it
        and something does without it (issue 9 §1 echo, then replacement)."""
        if without_location(said).empty and not said.placed:
            return desire
        if assess_sort(self.belief, desire).key != "mm_none":
            return desire
        for slot in self._asked:
            attr = _QUESTIONED.get(slot)
            if attr is None or getattr(said, attr) is not None or getattr(desire.obj, attr) is None:
                continue
            obj = (
                replace(desire.obj, color=None)
                if attr == "color"
                else replace(desire.obj, size=None)
            )
            relaxed = replace(desire, obj=obj)
            if assess_sort(self.belief, relaxed).key != "mm_none":
                return relaxed
        return desire

    def _ask_turn(self, parse: Parse) -> Reply:
        pending = self._pending
        if parse.interrogative is None and pending is not None and pending.desire.topic == "ask":
            desire, _ = replenish(pending.desire, parse, self._asked, self.vocab.containers)
            about_place = bool(self._asked) and self._asked[0] in ("location", "Des_location")
            on_table = parse.ask_location is not None and parse.ask_location.name == "platform"
            if about_place or on_table or parse.dest.name in self.vocab.containers:
                # "which basket?" -> "the left one"; "which lemon?" -> 箱子里那个 (the one in it)
                desire = _answer_place(desire, parse)
            retrieved = pending.retrieved
        else:
            desire, _ = replenish(Desire(topic="ask"), parse, (), self.vocab.containers)
            if desire.obj.empty and pending is not None and not pending.desire.obj.empty:
                # "how many are there?" is about what we were just talking about.
                desire = replace(desire, obj=pending.desire.obj)
            retrieved = self._retrieve(parse, ("ask",), desire.slot_values())
        desire = _row_is_the_objects(desire)
        if desire.interrogative == "where":
            desire = _where_number(desire, parse)
        outcome = assess_ask(self.belief, desire)
        if outcome.key == "where_which" and self._last_key == "where_which":
            # the answer to "which one?" did not single one out: say where each of them is
            outcome = assess_ask(self.belief, replace(desire, qty="all"))
        if outcome.kind == "inform":
            self._retain(desire, retrieved, {"answer": [t.id for t in outcome.objects]})
            if pending is not None and pending.desire.topic == "ask":
                self.state = Idle()
            # a question asked in the middle of a task leaves the task where it was
            return self._reply_for(outcome, [], Pending(desire, retrieved), keep_state=True)
        return self._reply_for(outcome, [], Pending(desire, retrieved))

    # -- confirmation ---------------------------------------------------------------------------
    def _on_confirmation(self, parse: Parse, confirming: Confirming) -> Reply:
        intention, outcome, pending = (
            confirming.intention,
            confirming.assessment,
            confirming.pending,
        )
        new_info = _has_content(parse)
        if parse.affirm is True and not new_info:
            return self._execute(confirming)
        several = bool(confirming.before) or outcome.key == "undo"
        if several and (parse.affirm is False or new_info):
            self.state, self.plan = Idle(), Plan()  # the whole plan is called off
            return Reply(self.book.say("cancelled"), "ask", ("interrogative", "Obj_name"))
        if parse.interrogative is not None and not parse.sort_cue:
            return self._ask_turn(parse)
        if new_info:
            self._discuss(pending)  # a change at confirmation is reported back
            return self._sort_turn(parse)
        if parse.affirm is False:
            return self._rejected(confirming)
        question = self.render.outcome(outcome, self.belief)
        if confirming.repeats >= 2:
            self.state = Idle()  # a third unclear answer: say so, do nothing
            return Reply(self.book.say("stuck"), "fail")
        self.state = replace(confirming, repeats=confirming.repeats + 1)
        key = "again" if confirming.repeats == 0 else "yes_or_no"
        return Reply(self.book.say(key, question=question), "confirm", (), intention)

    def _rejected(self, confirming: Confirming) -> Reply:
        """A "no" at confirmation: ask what to change. The same proposal refused again means
        the answer did not help: ask about the other part first (the destination if the
        objects were asked, and back), then say plainly it cannot tell."""
        key = (confirming.intention.objects, confirming.intention.to)
        times = self._refusals[1] + 1 if self._refusals[0] == key else 1
        self._refusals = (key, times)
        slots = _rejection_slots(confirming.assessment)
        if times == 1:
            self._discuss(confirming.pending, slots, "rejected")
            return Reply(self.book.say("rejected"), "ask", slots)
        if times > 2:
            self.state, self._refusals = Idle(), ((), 0)
            return Reply(self.book.say("stuck"), "fail")
        dest_first = tuple(s for s in slots if about_destination(s))
        slots = (*dest_first, *(s for s in slots if s not in dest_first))
        # the question names one side ("which container?"): a bare answer is about that side
        side = about_destination(slots[0])
        self._discuss(
            confirming.pending, tuple(s for s in slots if about_destination(s) == side), "rejected"
        )
        return Reply(
            self.book.say("rejected_again", question=self.book.say(f"ask_slot_{slots[0]}")),
            "ask",
            slots,
        )

    def _execute(self, confirming: Confirming) -> Reply:
        """The user said yes: the intentions go, in order, and the history remembers them."""
        intention, outcome, pending = (
            confirming.intention,
            confirming.assessment,
            confirming.pending,
        )
        self.state, self.plan = Idle(), Plan()
        if outcome.key == "undo":
            if self.history:
                undone = self.history[-1].batch
                self.history = [d for d in self.history if d.batch != undone]
            chain = (*(i for i, _ in confirming.before), intention)
            return Reply(self.book.say("execute"), "execute", (), chain[0], then=chain[1:])
        final: dict[str, object] = {"objects": list(intention.objects), "to": intention.to}
        if self.retain_after_execution:
            self.state = AwaitingWorld(pending, final)
        else:
            self._retain(pending.desire, pending.retrieved, final)
        steps = (*confirming.before, (intention, outcome))
        batch = self.history[-1].batch + 1 if self.history else 1
        for did, assessed in steps:
            if assessed.destination is not None:
                self.history.append(Done(did, assessed.objects, assessed.destination, batch))
        chain = tuple(i for i, _ in steps)
        return Reply(
            self.book.say("execute"),
            "execute",
            (),
            chain[0],
            explanation=Explanation(notes=("confirmed",)),
            then=chain[1:],
        )

    # -- replies --------------------------------------------------------------------------------
    def _reply_for(
        self,
        outcome: Assessment,
        changes: list[Change],
        pending: Pending,
        keep_state: bool = False,
    ) -> Reply:
        """The reply to an assessment, and the state it leaves the session in (``keep_state``:
        an answer given in passing leaves the discussion as it was)."""
        retrieved = pending.retrieved
        text = self.render.changes(changes) + self.render.outcome(outcome, self.belief)
        explanation = Explanation(
            case_id=retrieved.case.id if retrieved else None,
            similarity=round(retrieved.similarity, 3) if retrieved else None,
            topic=outcome.desire.topic,
            filled=tuple(sorted(outcome.desire.slot_values().items())),
            map_match=outcome.map_match,
            missing=outcome.missing,
        )
        if outcome.kind == "inform":
            if not keep_state:
                self._discuss(self._pending)
            answer = (
                {"count": outcome.count}
                if outcome.key == "inform_count"
                else {"objects": [t.id for t in outcome.objects]}
            )
            return Reply(text, "inform", (), None, answer, explanation)
        if outcome.kind == "complete":
            intention = self._intention(outcome)
            plan = self.plan
            if plan.queue:
                # several commands: this one is ready, the next is discussed before anything moves
                self.plan = Plan((*plan.ready, (intention, outcome)), plan.queue[1:])
                self.state = Idle()
                nxt = self._parse(plan.queue[0], markers(self.language.code))
                return self._on_utterance(_one_for(nxt, outcome.desire.obj))
            if plan.ready:
                tasks = [self.render.task(a, self.belief) for _, a in plan.ready]
                text = self.render.changes(changes) + self.book.say(
                    "confirm_several",
                    first=tasks[0],
                    rest=self.book.say("then_sep").join(
                        [*tasks[1:], self.render.task(outcome, self.belief)]
                    ),
                )
                self.state = Confirming(pending, intention, outcome, before=plan.ready)
                first, *rest = (*(i for i, _ in plan.ready), intention)
                return Reply(text, "confirm", (), first, None, explanation, tuple(rest))
            self.state = Confirming(pending, intention, outcome)
            return Reply(text, "confirm", (), intention, None, explanation)
        prev = self.state if isinstance(self.state, Discussing) else None
        repeats = prev.repeats + 1 if prev is not None and prev.said == text else 0
        turn = escalate(
            text,
            outcome.slots,
            repeats,
            self._choices(outcome),
            self.book.say,
            lambda ts: self.render.choices(ts, self.belief),
            self.render.w.choices,
        )
        if turn.gives_up:
            self.state = Idle()
            return Reply(turn.text, "fail", (), None, None, explanation)
        self.state = Discussing(pending, turn.slots, outcome.key, text, repeats)
        act = "ask" if outcome.kind == "ask" else "mismatch"
        return Reply(turn.text, act, turn.slots, None, None, explanation)  # type: ignore[arg-type]

    def _choices(self, outcome: Assessment) -> tuple[Thing, ...]:
        """What "do you mean A or B?" lists: the objects, or the containers when every slot
        asked is about the destination (never the objects for "which basket?")."""
        if outcome.desire.topic != "sort":
            return ()
        if outcome.slots and all(about_destination(s) for s in outcome.slots):
            if all(t.container for t in outcome.fitting) and outcome.fitting:
                return outcome.fitting
            names = outcome.desire.dest.names or {outcome.desire.dest.name}
            named = tuple(c for c in self.belief.containers if c.name in names)
            return named or self.belief.containers
        return outcome.fitting

    def _intention(self, outcome: Assessment) -> Intention:
        if outcome.destination is None:
            raise DialogueError("a complete assessment names its destination")
        case = self.cases.index.reuse(outcome.desire.slot_values(), "sort")
        steps = case.solution if case is not None else PICK_AND_PLACE
        template = tuple((s.op, s.at, s.dz) for s in steps if s.op != "answer") or tuple(
            (s.op, s.at, s.dz) for s in PICK_AND_PLACE
        )
        return reuse_solution(
            template,
            tuple((t.id, t.xyz) for t in outcome.objects),
            (outcome.destination.id, outcome.destination.xyz),
            self.cases.home,
        )

    # -- case learning --------------------------------------------------------------------------
    def report_outcome(self, succeeded: bool) -> Case | None:
        """The world's verdict on the last confirmed intention (``retain_after_execution``):
        its case is retained only when it succeeded; a failed or partly failed execution
        stores nothing. Returns the new case, if one was learned."""
        awaiting = self.state
        if not isinstance(awaiting, AwaitingWorld):
            return None
        self.state = Idle()
        if not succeeded:
            return None
        return self._retain(awaiting.pending.desire, awaiting.pending.retrieved, awaiting.final)

    def _retain(
        self, desire: Desire, retrieved: Retrieved | None, final: dict[str, object]
    ) -> Case | None:
        if not self.learn or not desire.text:
            return None
        if retrieved is not None and retrieved.similarity >= LEARN_THRESHOLD:
            return None
        topic = desire.topic or "sort"
        template = self.cases.index.reuse(desire.slot_values(), topic)
        solution = template.solution if template is not None else PICK_AND_PLACE
        return self.cases.retain(topic, desire.text, desire.slot_values(), solution, final)


#: The attribute of the object a complaint about a slot questioned.
_QUESTIONED: dict[str, str] = {"Obj_color": "color", "Obj_size": "size"}


def _rejection_slots(outcome: Assessment) -> tuple[Slot, ...]:
    """After a "no": ask about what the robot inferred first, then everything else."""
    d = outcome.desire
    inferred: list[Slot] = []
    if d.any_choice or (d.obj.location is None and len(outcome.fitting) > len(outcome.objects)):
        inferred.append("Obj_location")
    if d.dest.location is None:
        inferred.append("Des_location")
    rest = [s for s in SORT_SLOTS if s not in inferred]
    return (*inferred, *rest)


def _where_number(desire: Desire, parse: Parse) -> Desire:
    """ "Where is the tomato?" asks for one, "where are the tomatoes?" for all of them: the
    number of the phrase said last decides, unless a quantity was said."""
    if parse.qty is not None or parse.plural is None:
        return desire
    if parse.plural:
        return replace(desire, qty="all")
    return desire if desire.qty is not None else replace(desire, qty=1)


def _row_is_the_objects(desire: Desire) -> Desire:
    """ "How many are there in the front row?": a row names no container; it is where the
    objects asked about stand."""
    place = desire.location
    if place is None or place.row is None or place.name or place.names or place.word:
        return desire
    obj = desire.obj
    if obj.row is not None:
        return replace(desire, location=None)
    return replace(desire, obj=replace(obj, row=place.row, row_rank=place.row_rank), location=None)


def _answer_place(desire: Desire, parse: Parse) -> Desire:
    """Fold an answer to "which basket?" into the asking desire's place."""
    for mention in (parse.ask_location, parse.dest, parse.obj):
        if mention is None or mention.empty:
            continue
        old = desire.location or ObjectSpec()
        new = mention
        merged = ObjectSpec(
            name=new.name or old.name,
            names=new.names or old.names,
            word=new.word or old.word,
            color=new.color or old.color,  # "the brown one", "the one in the red basket"
            size=new.size or old.size,
            location=new.location or old.location,
            unknown_name=new.unknown_name if new.name is None else None,
        )
        return replace(desire, location=merged)
    return desire


def _off_topic(parse: Parse) -> bool:
    """A question about something that is not on the platform ("what's the weather like?")."""
    if not (parse.obj.empty and parse.dest.empty) or parse.ask_location is not None:
        return False
    unknown = set(parse.unknown)
    return any(
        t.pos == "NOUN" and (t.text in unknown or t.lemma in unknown) for t in parse.sentence.tokens
    )


_OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front"}


def _one_for(parse: Parse, before: ObjectSpec) -> Parse:
    """ "the big apple and the small ones": an object said without a noun in the next command
    is of the kind the one before named."""
    obj = parse.obj
    if obj.empty or obj.name or obj.names or obj.unknown_name or not before.name:
        return parse
    return replace(parse, obj=replace(obj, name=before.name, names=before.names, word=before.word))


def _fragment(parse: Parse) -> bool:
    """A phrase with no verb: it answers what was just asked rather than starting a command."""
    return not any(t.pos == "VERB" for t in parse.sentence.tokens)


def _has_content(parse: Parse) -> bool:
    return not (parse.obj.empty and parse.dest.empty) or parse.qty is not None
