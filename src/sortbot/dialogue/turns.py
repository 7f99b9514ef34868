"""A turn about a task or a question (Algorithm 1): topic selection and retrieval, the
desire replenished from the parse, the map matched, and the reply with the state it leaves
(a proposal to confirm, a question, a mismatch with its guidance, or an answer)."""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.discourse import markers
from sortbot.dialogue.reading import Reading
from sortbot.dialogue.render import tied_choices
from sortbot.dialogue.reply import Explanation, Reply
from sortbot.dialogue.reuse import CaseCycle
from sortbot.dialogue.rules import (
    QUESTIONED,
    answer_place,
    fragment,
    has_content,
    off_topic,
    one_for,
    only_number,
    replaced_destination,
    row_is_the_objects,
    same_destination,
    where_number,
)
from sortbot.dialogue.state import Confirming, Discussing, Idle, Pending
from sortbot.dialogue.strategy import escalate
from sortbot.language.base import Mention, Parse
from sortbot.reasoning.belief import Thing, select_place
from sortbot.reasoning.desire import (
    Change,
    Desire,
    ObjectSpec,
    keep_restated,
    refine_place,
    replenish,
)
from sortbot.reasoning.intention import one_per_container
from sortbot.reasoning.interaction import (
    Assessment,
    alike_pair,
    assess_ask,
    assess_sort,
    robot_chose_objects,
    which_or_how_many,
    without_location,
)
from sortbot.reasoning.matching import (
    excluding,
    fits,
    names_containers,
    object_pool,
    outline_judged,
    sum_expobj,
)
from sortbot.reasoning.retrieval import Retrieved
from sortbot.reasoning.slots import Slot, Topic, about_destination, about_object


class Turns(Reading, CaseCycle):
    """Sorting and question turns, and the reply each leaves."""

    # -- topic selection and retrieval (Section IV-A-2) -----------------------------------------
    def _retrieve(
        self, parse: Parse, topics: tuple[Topic, ...], state: dict[str, str]
    ) -> Retrieved | None:
        return self.cases.index.best(parse.sentence, state, topics)

    def _on_utterance(self, parse: Parse) -> Reply:
        again = self._asked_again(parse)
        if again is not None:
            return again
        pending = self._pending
        if parse.interrogative is not None:
            if off_topic(parse):
                return self._not_understood(parse, off_topic=True)
            if parse.meaning_unread:
                return self._not_understood(parse)  # a denial the robot cannot read
            return self._ask_turn(parse)
        asking = pending is not None and pending.desire.topic == "ask" and bool(self._asked)
        if asking and (fragment(parse) or only_number(parse)):
            return self._ask_turn(parse)  # "which one?" -> "the one in the red basket", 两个都要
        if parse.sort_cue or (pending is not None and pending.desire.topic == "sort"):
            return self._sort_turn(parse)
        if pending is not None and pending.desire.topic == "ask":
            return self._ask_turn(parse)
        # No keyword: let the case base decide (step 1 falls back to every topic).
        if parse.unknown and not (pending is not None):
            return self._not_understood(parse)
        if not has_content(parse):
            return self._not_understood(parse)
        state = replenish(Desire(), parse, (), self.vocab.containers)[0].slot_values()
        return self._sort_turn(parse, self._retrieve(parse, ("ask", "sort"), state))

    def _asked_again(self, parse: Parse) -> Reply | None:
        """ "How many balls are there?" -> "and cubes?", "what about the blue ones?", "and
        in the back box?": a fragment right after an answer asks the same question about
        what it names (its object, or the container it names)."""
        last = self._answered_before
        if last is None or not isinstance(self.state, Idle) or parse.sort_cue:
            return None
        text = parse.sentence.text.strip()
        m = markers(self.language.code)
        follows = m.opens_with(text, m.follow_up) or text.endswith(("?", "？"))
        verbs = [t for t in parse.sentence.tokens if t.pos == "VERB" and t.lemma != "be"]
        if not follows or verbs or (parse.obj.empty and parse.dest.empty):
            return None
        place = parse.ask_location or parse.dest
        containers = self.vocab.containers
        in_one = parse.obj.empty and place is not None and place.location is not None
        if place is not None and not place.empty and (place.names & containers or in_one):
            desire = answer_place(replace(last, location=None), parse)
        elif not parse.obj.empty and not (parse.obj.names and parse.obj.names <= containers):
            said = one_for(parse, last.obj).obj  # "what about the blue ones?": blue balls
            desire = replace(last, obj=said, qty=None, exclude=None)
        else:
            return None
        desire = row_is_the_objects(desire)
        if desire.interrogative == "where":
            desire = where_number(desire, parse)
        return self._reply_for(assess_ask(self.belief, desire), [], Pending(desire, None))

    def _not_understood(self, parse: Parse, off_topic: bool = False) -> Reply:
        if off_topic:
            text = self.book.say("off_topic")
        elif parse.unknown:
            text = self._said_back(parse.unknown) + self.book.say("can_do")
        elif parse.affirm is False and parse.sort_cue:
            text = self.book.say("declined")  # "don't put the lemon in the box": nothing moves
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
        counted = "Obj_qty" in self._asked and old.name in new.names
        if new.name and old.name and new.name != old.name and new.name not in old.names:
            # (a member of the category said before refines it: 东西 -> 苹果; "how many
            # cheeses?" - "both pieces" counts the cheeses)
            return not counted
        if new.color and old.color and new.color != old.color:
            return True
        return bool(new.size and old.size and new.size != old.size)

    def _side_of_change(
        self, parse: Parse, desire: Desire, before: Assessment, another: bool = False
    ) -> Parse:
        """ "No, the front one" at confirmation, or after "what should I change?": a phrase
        that could name the object or the destination is a change, so it is about the
        destination when, read as about the object, it would leave the proposal as it is (one
        green cube, two boxes) or fit nothing while the destination reading fits ("the brown
        one" with no brown cup)."""
        if parse.obj != parse.dest or parse.obj.empty or desire.topic != "sort":
            return parse
        containers = self.vocab.containers
        as_obj = assess_sort(self.belief, replenish(desire, replace(parse, dest=Mention()),
                                                    (), containers)[0])  # fmt: skip
        as_dest = replace(parse, obj=Mention(), qty=None, exclude=None)  # "not the green one"
        same = (
            as_obj.kind == "complete"
            and {t.id for t in as_obj.objects} == {t.id for t in before.objects}
            and as_obj.destination == before.destination
        )
        if same:
            return as_dest
        if as_obj.kind != "complete":
            # after "what should I change?" the container itself may be what changes
            starts = (
                (desire, replace(desire, dest=ObjectSpec(), dest_id=None)) if another else (desire,)
            )
            for start in starts:
                dest = assess_sort(self.belief, replenish(start, as_dest, (), containers)[0])
                if dest.kind == "complete" and dest.destination != before.destination:
                    return as_dest
        return parse

    def _another_container(self, parse: Parse, pending: Pending) -> Pending:
        """After "what should I change?", a place or colour of a destination that the container
        proposed cannot have ("the one on the right" with the only basket on the left) names
        another container: the one proposed is dropped when what was said then fits one."""
        d = pending.desire
        if not parse.obj.empty or parse.dest.empty or parse.dest.name or parse.dest.names:
            return pending
        containers = self.vocab.containers
        kept = assess_sort(self.belief, replenish(d, parse, (), containers)[0])
        if kept.kind == "complete":
            return pending
        fresh = replace(d, dest=ObjectSpec(), dest_id=None)
        other = assess_sort(self.belief, replenish(fresh, parse, (), containers)[0])
        if other.kind != "complete" or other.destination == assess_sort(self.belief, d).destination:
            return pending
        return replace(pending, desire=fresh)

    def _count_of_a_kind(self, desire: Desire, parse: Parse, was: Desire) -> Desire:
        """ "Yogurts to the tray" - "how many?" - "two": a number alone, answering how many
        of a kind said with no number and no article, is as indefinite as "a yogurt": any of
        that kind will do, and the reply says which the robot took (of a row said alone, any
        in that row). A place or a particular thing said of them still picks; a word for
        several kinds ("green stuff": a marble or a dinosaur?) leaves the choice to the user,
        as a part of several commands said at once does ("mugs and scones"): a "no" to their
        proposal calls them all off, so a choice the robot made there could not be turned
        down on its own."""
        obj, plan = desire.obj, self.plan
        if "Obj_qty" not in self._asked or was.qty is not None:
            return desire  # the number was asked for, not said again
        if plan.ready or plan.queue or plan.current is not None:
            return desire
        said_only_count = isinstance(parse.qty, int) and parse.obj.empty and not parse.correction
        # (a row said alone is a group: "some from the front" - "two" is any two in that row)
        picks = obj.location is not None or obj.rank is not None
        if not said_only_count or picks or obj.thing is not None:
            return desire
        fitting = sum_expobj(object_pool(self.belief, obj), obj, self.belief.things)
        if len({t.name for t in fitting}) != 1:
            return desire
        return replace(desire, any_choice=True)

    def _one_offered(self, desire: Desire, parse: Parse) -> Desire:
        """ "Which lure on the left: the green one or the yellow one?" - "the green one": that
        one of those offered; the place that tied is settled."""
        offered = self.state.offered if isinstance(self.state, Discussing) else ()
        picked = _picked(offered, parse.obj)
        if picked is None:
            return desire
        spot = dict(location=None, also=None, rank=None, row=None, row_rank=None)
        obj = replace(desire.obj, thing=picked.id, **spot)  # type: ignore[arg-type]
        return replace(desire, obj=obj, qty=1)

    def _pointed_back(self, parse: Parse) -> Parse:
        """ "Where is the orange?" - "put it in the box", 将佢放入托盘: a pronoun said right
        after an answer, with nothing else of the object, stands for what the answer was about
        ("them": all of it; "it": one of it)."""
        last = self._answered_before
        if last is None or last.obj.empty or not parse.obj.empty or parse.plural is None:
            return parse
        if parse.qty is not None or parse.interrogative is not None:
            return parse
        obj = replace(last.obj, word=None)
        return replace(parse, obj=obj, qty="all" if parse.plural else 1)

    def _sort_turn(self, parse: Parse, best: Retrieved | None = None) -> Reply:
        pending = self._pending
        changes: list[Change] = []
        if pending is None or pending.desire.topic != "sort":
            parse = self._pointed_back(parse)
        if self._last_key == "rejected" and pending is not None and pending.desire.topic == "sort":
            # the answer to "what should I change?" is a change, as it is at the confirmation
            told = parse.obj.empty and not parse.dest.empty
            self._refusals = replace(self._refusals, told_destination=told)
            parse = self._side_of_change(
                parse, pending.desire, assess_sort(self.belief, pending.desire), another=True
            )
            pending = self._another_container(parse, pending)
        if (
            pending is not None
            and pending.desire.topic == "sort"
            and not self._is_new_desire(parse, pending.desire)
        ):
            parse = self._taken_from(parse, pending.desire)
            desire, changes = replenish(pending.desire, parse, self._asked, self.vocab.containers)
            # A new value for a slot the robot just questioned is an answer, not a change of mind.
            # After "no" -> "what should I change?" the answer is a change: it is said back.
            if self._last_key != "rejected":
                changes = [c for c in changes if c.slot not in self._asked]
            if self._last_key == "rejected" or parse.correction:
                desire = self._said_over(desire, parse.obj, pending.desire)
            if self._last_key == "mm_none":
                desire = keep_restated(desire, parse.obj, self._asked, pending.desire)
                desire = self._substitute(desire, parse)
                desire = self._withdrawn(desire, parse.obj)
                plural = parse.plural is True and parse.qty is None and not parse.obj.placed
                if plural and pending.desire.qty == 1:
                    # "no purple? the pink ones then": a substitute in the plural is not the
                    # one thing asked for; how many of them is asked, not taken as one (a place
                    # said with it picks, as "the one in the middle" does)
                    desire = replace(desire, qty=None)
            if self._last_key == "mm_location" and not parse.correction:
                desire = replace(desire, obj=refine_place(pending.desire.obj, desire.obj))
                desire = self._one_offered(desire, parse)
            if self._last_key == "mm_dest_attr" and not parse.dest.empty:
                # the destination said again: its colour and size are the ones said now
                desire = replace(
                    desire, dest=replace(desire.dest, color=parse.dest.color, size=parse.dest.size)
                )
            if names_containers(self.belief, parse.exclude) and parse.dest.empty:
                # 别放左边那个 / "not in that basket": the destination meant so far is ruled
                # out (when it is one of those left out), any other will do
                meant = assess_sort(self.belief, replace(desire, exclude=None)).destination
                left_out = excluding(self.belief.containers, parse.exclude, self.belief.things)
                if meant is not None and meant not in left_out:
                    desire = replace(desire, dest=ObjectSpec(), dest_id=None)
            desire = self._count_of_a_kind(desire, parse, pending.desire)
            offered = self.state.offered if isinstance(self.state, Discussing) else ()
            among = _among(offered, parse.dest) if not parse.correction else None
            if among is not None:
                # "at the back: the tray or the bowl?" - "the left one": the left of those two
                dest = replace(desire.dest, location=None, also=None, rank=None, row=None)
                names = frozenset({among.name})
                desire = replace(
                    desire, dest=replace(dest, name=among.name, names=names, thing=among.id)
                )
                changes = [c for c in changes if not about_destination(c.slot)]
            retrieved = pending.retrieved
        else:
            desire, _ = replenish(Desire(topic="sort"), parse, (), self.vocab.containers)
            retrieved = best or self._retrieve(parse, ("sort",), desire.slot_values())
        desire = self._same_place(self._choice(desire, parse), parse)
        if not desire.slot_values():
            self.state = Idle()
            return self._not_understood(parse)
        if not parse.obj.empty:
            self._either_number = parse.either_number  # 把火龙果放进篮子里: one, or more?
        desire, parse = self._outline_said_back(desire, parse)
        outcome = assess_sort(self.belief, desire)
        if pending is not None and pending.desire.topic == "sort":
            withdrawn = self._dest_looks_withdrawn(outcome, parse, pending.desire)
            old = assess_sort(self.belief, pending.desire).destination
            if withdrawn is not outcome and old is not None and parse.dest.location is not None:
                where = self.render.relative_location(old, self.belief)
                if where:  # "Got it: left instead of right."
                    changes = [Change("Des_location", where, parse.dest.location, "location")]
            outcome = withdrawn
        before = pending.desire.obj if pending is not None else None
        outcome, said_back = self._unread_said_back(outcome, parse)
        pending_now = Pending(outcome.desire, retrieved)
        return self._reply_for(outcome, changes, pending_now, before=before, said_back=said_back)

    def _choice(self, desire: Desire, parse: Parse) -> Desire:
        """Which of those that fit the robot may choose itself, as the words let it."""
        if parse.pair:
            desire = alike_pair(self.belief, desire)  # 那双白袜子: the two white socks
        if parse.any_choice:
            return _any(desire, parse, self._asked, self.vocab.containers, self._one_fits(desire))
        if parse.indefinite and not parse.obj.empty:
            # "a white sock", "one glove": any of those that fit will do (the reply says which
            # one the robot took); a place said with it still picks among them
            return replace(desire, any_choice=True)
        return desire

    def _outline_said_back(self, desire: Desire, parse: Parse) -> tuple[Desire, Parse]:
        """An outline said of the object (圆圆的那个, 长长的那个黑的) that the scene cannot judge
        for the things the rest may mean (``outline_judged``) is dropped from the desire and
        said back as a word the robot cannot read, as any unread modifier is."""
        shape = desire.obj.shape
        if shape is None or outline_judged(self.belief, desire.obj):
            return desire, parse
        word = self.lexicon.word("shapes", shape, self.language.code)
        unread = parse.unread if word in parse.unread else (*parse.unread, word)
        return replace(desire, obj=replace(desire.obj, shape=None)), replace(parse, unread=unread)

    def _unread_said_back(self, outcome: Assessment, parse: Parse) -> tuple[Assessment, str]:
        """A word said of the object that the robot cannot read ("the florpy toothbrush", "a
        shiny thing") is said back when it would have to pick among several that fit the
        rest: the robot asks which one (which ones, of all that fit said in the plural: "all the
        shiny things"), listing them, and acts on nothing. When what was said
        besides singles one out (one toothbrush, or "the florpy one on the left") the word
        cannot change which is meant, and the robot acts with no remark. Said with no noun at all
        ("the wooden one"), the word is said back with the question what to move."""
        d = outcome.desire
        if not parse.unread or d.topic != "sort":
            return outcome, ""
        if outcome.objects and outcome.key not in _WHICH_OBJECT:
            # the objects are settled ("confirm", or the destination is asked next): said back
            # only where the word could change which of them are meant
            every = d.qty == "all" and len(outcome.objects) > 1 and not d.obj.placed
            if not (every or robot_chose_objects(outcome)):
                return outcome, ""  # one fits, or as many as were asked for are all there
            which = assess_sort(self.belief, replace(d, qty=1, any_choice=False))
            if every and which.key == "mm_many":
                # "all the shiny things": which ones, of those
                which = replace(which, desire=d, fitting=outcome.objects)
            outcome = which
        if outcome.key not in _WHICH_OBJECT:
            return outcome, ""
        return outcome, self._said_back(parse.unread)

    def _dest_looks_withdrawn(self, outcome: Assessment, parse: Parse, was: Desire) -> Assessment:
        """ "Put it on the grey tray" - "no, on the left one" (the grey tray is on the right):
        a place said anew for the destination that no container of the colour or size said
        before stands at replaces the container, its colour and size with it (issue 9 §1
        corrections replace), when a container of that kind stands there."""
        if outcome.key not in ("mm_dest_location", "mm_dest_none", "mm_dest_attr"):
            return outcome
        said, dest = parse.dest, outcome.desire.dest
        if said.location is None or said.color is not None or said.size is not None:
            return outcome
        if was.dest.location == said.location or (dest.color is None and dest.size is None):
            return outcome
        relaxed = replace(outcome.desire, dest=replace(dest, color=None, size=None), dest_id=None)
        again = assess_sort(self.belief, relaxed)
        if again.destination is None and again.kind != "ask":
            return outcome
        return again

    def _said_over(self, desire: Desire, said: Mention, before: Desire) -> Desire:
        """A correction's description wins over the one it turns down: when nothing fits
        what is said now together with the colour, size or place said before, those the
        correction does not say again are dropped (the left pencil turned down, "the blue
        one": the blue pencil, wherever it lies). A description that still fits stays whole,
        and so does one that fits nothing either way (said back as it is)."""
        told = ("color", "size", "location", "also", "rank", "row", "row_rank")
        new = [a for a in told if getattr(said, a) is not None]
        old = [a for a in told if getattr(said, a) is None and getattr(before.obj, a) is not None]
        if not new or not old or assess_sort(self.belief, desire).kind != "mismatch":
            return desire
        kept = replace(desire, obj=replace(desire.obj, **dict.fromkeys(old)))  # type: ignore[arg-type]
        return kept if assess_sort(self.belief, kept).kind != "mismatch" else desire

    def _taken_from(self, parse: Parse, desire: Desire) -> Parse:
        """ "There are not enough red pens" - "the one in the bin": after a question or a
        complaint about the objects, a phrase with no object of its own that names a
        container holding something of the kind discussed tells that thing by where it is
        (taken from there), not where it goes."""
        asked = self._asked
        if not asked or not all(about_object(s) for s in asked) or not parse.obj.empty:
            return parse
        said = parse.dest
        if said.empty or said == parse.obj or not said.named <= self.vocab.containers:
            return parse
        kind = without_location(replace(desire.obj, within=None))
        inside = object_pool(self.belief, replace(kind, within=said))
        if not sum_expobj(inside, kind, self.belief.things):
            return parse  # nothing of that kind in it: where it goes, as said
        return replace(parse, obj=Mention(within=said), dest=Mention())

    def _same_place(self, desire: Desire, parse: Parse) -> Desire:
        """ "In the same basket", "there too", 放那儿, 同一个篮子: the container of the last move,
        when nothing said names another one."""
        if not self.history:
            return desire
        m = markers(self.language.code)
        text = parse.sentence.text
        place, same = m.says(text, m.same_place), m.says(text, m.same_container)
        if not (place or same):
            return desire
        last = self.history[-1].destination
        said = parse.dest if parse.dest != parse.obj else Mention()
        # "the same basket", 刚才那个篮子: the noun of the last one (however the rest was read)
        noun = same and self.render.noun(last).lower() in text.lower()
        named = said.location is None and said.color is None and (said.name == last.name or noun)
        # "where?" - "the same one": the container the robot used last
        asked = any(about_destination(s) for s in self._asked) and said.name is None
        bare = same and asked and said.location is None and said.color is None
        if not ((place and said.empty) or named or bare) or desire.dest.placed:
            return desire
        names = frozenset({last.name})
        return replace(
            desire,
            dest=replace(
                desire.dest, name=last.name, names=names, unknown_name=None, thing=last.id
            ),
        )

    def _substitute(
        self, desire: Desire, parse: Parse, pool: tuple[Thing, ...] | None = None
    ) -> Desire:
        """ "There is no red object" -> "then the lemon": a named substitute that fits on its
        own replaces the description nothing fitted (not a red lemon). ``pool`` is where it
        is looked for (the platform's objects unless said)."""
        said = parse.obj
        among = self.belief.on_platform() if pool is None else pool
        if not (said.name or said.names) or self._fits_any(desire.obj, among):
            return desire
        if not self._fits_any(said, among):
            return desire
        return replace(desire, obj=said)

    def _one_fits(self, desire: Desire) -> bool:
        """The objects leave nothing to choose: as many fit as are wanted (one for a number
        not said), or every one is wanted."""
        if desire.qty == "all" or desire.obj.empty:
            return desire.qty == "all"
        fitting = sum_expobj(self.belief.on_platform(), without_location(desire.obj))
        return 0 < len(fitting) <= (desire.qty if isinstance(desire.qty, int) else 1)

    def _fits_any(self, spec: ObjectSpec, pool: tuple[Thing, ...]) -> bool:
        return bool(sum_expobj(pool, without_location(spec)))

    def _withdrawn(self, desire: Desire, said: Mention, anew: bool = False) -> Desire:
        """ "There is no red apple in the back row" -> "then the big one at the right end of
        the back row" (那就拿后排最右边那个大的): an answer that describes the object anew
        without restating the questioned attribute withdraws it, when nothing fits with it
        and something does without it (issue 9 §1 echo, then replacement)."""
        if without_location(said).empty and not said.placed and not anew:
            return desire  # ("anew": "the one on the table" tells it by where it is)
        if not self._fits_nothing(desire):
            return desire
        for slot in self._asked:
            attr = QUESTIONED.get(slot)
            if attr is None or getattr(said, attr) is not None or getattr(desire.obj, attr) is None:
                continue
            obj = (
                replace(desire.obj, color=None)
                if attr == "color"
                else replace(desire.obj, size=None)
            )
            relaxed = replace(desire, obj=obj)
            if not self._fits_nothing(relaxed):
                return relaxed
        return desire

    def _fits_nothing(self, desire: Desire) -> bool:
        """Map matching finds nothing for the desire's object (eq. 16 = 0)."""
        if desire.topic == "ask":
            return assess_ask(self.belief, desire).key == "inform_where_none"
        return assess_sort(self.belief, desire).key == "mm_none"

    def _ask_turn(self, parse: Parse) -> Reply:
        pending = self._pending
        if parse.interrogative is None and pending is not None and pending.desire.topic == "ask":
            desire, _ = replenish(pending.desire, parse, self._asked, self.vocab.containers)
            if self._last_key == "inform_where_none":
                # "where's the purple one?" - "sorry, I mean the banana": a thing named anew
                # that is there replaces the description nothing fitted (not a purple banana)
                desire = keep_restated(desire, parse.obj, self._asked, pending.desire)
                desire = self._substitute(desire, parse, self.belief.items)
                on_table = parse.ask_location is not None and parse.ask_location.name == "platform"
                desire = self._withdrawn(desire, parse.obj, anew=on_table)
            about_place = bool(self._asked) and self._asked[0] in ("location", "Des_location")
            on_table = parse.ask_location is not None and parse.ask_location.name == "platform"
            if about_place or on_table or parse.dest.name in self.vocab.containers:
                # "which basket?" -> "the left one"; "which lemon?" -> 箱子里那个 (the one in it)
                desire = answer_place(desire, parse)
            retrieved = pending.retrieved
        else:
            if pending is not None:
                # "no green one? where's the silver one, then?": a thing said by its look
                # alone is of the kind just talked about (a thimble, not silver scissors)
                parse = one_for(parse, pending.desire.obj)
            desire, _ = replenish(Desire(topic="ask"), parse, (), self.vocab.containers)
            if desire.obj.empty and pending is not None and not pending.desire.obj.empty:
                # "how many are there?" is about what we were just talking about.
                desire = replace(desire, obj=pending.desire.obj)
            retrieved = self._retrieve(parse, ("ask",), desire.slot_values())
        desire = row_is_the_objects(desire)
        if desire.interrogative == "where":
            desire = where_number(desire, parse)
        elif desire.interrogative == "what" and desire.obj.placed and desire.qty is None:
            # "which can is on the far right?" asks for one; "what's on the left?" for all
            # that are there
            desire = replace(desire, qty=1) if parse.plural is False else desire
        desire, parse = self._outline_said_back(desire, parse)
        outcome = assess_ask(self.belief, desire)
        if outcome.key == "where_which" and self._last_key == "where_which":
            # the answer to "which one?" did not single one out: say where each of them is
            outcome = assess_ask(self.belief, replace(desire, qty="all"))
        outcome, said_back = self._unread_asked(outcome, parse)
        if said_back:
            return self._reply_for(outcome, [], Pending(desire, retrieved), said_back=said_back)
        if outcome.kind == "inform":
            self._retain(desire, retrieved, {"answer": [t.id for t in outcome.objects]})
            if pending is not None and pending.desire.topic == "ask":
                self.state = Idle()
            # a question asked in the middle of a task leaves the task where it was
            return self._reply_for(outcome, [], Pending(desire, retrieved), keep_state=True)
        return self._reply_for(outcome, [], Pending(desire, retrieved))

    def _unread_asked(self, outcome: Assessment, parse: Parse) -> tuple[Assessment, str]:
        """A question with a word said of its object that the robot cannot read ("how many
        shiny cups are there?", 有几个闪亮的罐子？): its answer would depend on the word, so the
        word is said back and the robot says what it sees of the rest ("There is a white cup
        and a red cup"), never a count or a choice made as if the word were not said. When one
        thing fits the rest ("what colour is the shiny cup?" with one cup) the word cannot
        change the answer, and it is answered with no remark."""
        d = outcome.desire
        if not parse.unread or d.topic != "ask":
            return outcome, ""
        about = outcome.objects or outcome.fitting
        counted = d.interrogative == "how_many" and outcome.kind == "inform"
        if not about or (len(about) < 2 and not counted):
            return outcome, ""
        if counted:  # what there is of the kind, not how many of them the word would leave
            listed = replace(d, interrogative="what", qty=None, obj=without_location(d.obj))
            outcome = assess_ask(self.belief, listed)
        return outcome, self._said_back(parse.unread)

    # -- replies --------------------------------------------------------------------------------
    def _reply_for(
        self,
        outcome: Assessment,
        changes: list[Change],
        pending: Pending,
        keep_state: bool = False,
        before: ObjectSpec | None = None,
        said_back: str = "",
    ) -> Reply:
        """The reply to an assessment, and the state it leaves the session in (``keep_state``:
        an answer given in passing leaves the discussion as it was; ``before``: the object as
        meant before this turn, so a change says what the answer made of it)."""
        if self._either_number:
            outcome = which_or_how_many(self.belief, outcome)
        now = outcome.desire.obj
        described: ObjectSpec | None = now
        if before is None or (before.color, before.size) == (now.color, now.size):
            described = None  # the number alone changed: "one instead of two"
        retrieved = pending.retrieved
        # "the comb and the razor": "where are you going to put them?" when the parts that
        # wait say no place of their own (they go where this one goes)
        together = (
            outcome.key == "ask_destination"
            and bool(self.plan.queue)
            and all(_no_place(self._lp(p, self.vocab)) for p in self.plan.queue)
        )
        text = (
            said_back
            + self.render.changes(changes, described)
            + self.render.outcome(outcome, self.belief, together)
        )
        explanation = Explanation(
            case_id=retrieved.case.id if retrieved else None,
            similarity=round(retrieved.similarity, 3) if retrieved else None,
            topic=outcome.desire.topic,
            filled=tuple(sorted(outcome.desire.slot_values().items())),
            map_match=outcome.map_match,
            missing=outcome.missing,
        )
        if outcome.kind == "inform":
            if outcome.desire.topic == "ask":
                self._answered = outcome.desire
            if not keep_state:
                self._discuss(self._pending)
            answer = (
                {"count": outcome.count}
                if outcome.key in ("inform_count", "inform_count_no_place")
                else {"objects": [t.id for t in outcome.objects]}
            )
            return Reply(text, "inform", (), None, answer, explanation)
        if outcome.kind == "complete":
            intention = self._intention(outcome)
            plan = self.plan
            if plan.queue:
                # several commands: this one is ready, the next is discussed before anything moves
                self.plan = replace(
                    plan,
                    ready=(*plan.ready, (intention, outcome)),
                    queue=plan.queue[1:],
                    current=plan.queue[0],
                )
                self.state = Idle()
                m = markers(self.language.code)
                nxt = self._parse(plan.queue[0], m)
                if plan.all_of_each and nxt.qty is None:
                    nxt = replace(nxt, qty="all")  # "all four": all of this part too
                same = m.says(plan.queue[0], m.same_container)  # "…, same box"
                nxt = same_destination(one_for(nxt, outcome.desire.obj), outcome.desire, same)
                said = self._lp(plan.current, self.vocab).dest if plan.current else None
                if said is not None:
                    nxt = replaced_destination(nxt, said, outcome.desire)
                return self._on_utterance(nxt)
            if plan.ready:
                tasks = [self.render.task(a, self.belief) for _, a in plan.ready]
                text = self.render.changes(changes, described) + self.book.say(
                    "confirm_several",
                    first=tasks[0],
                    rest=self.book.say("then_sep").join(
                        [*tasks[1:], self.render.task(outcome, self.belief)]
                    ),
                )
                self.state = Confirming(pending, intention, outcome, before=plan.ready)
                first, *rest = one_per_container((*(i for i, _ in plan.ready), intention))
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
        offered = outcome.choices
        if not offered and outcome.key == "mm_location" and len(outcome.fitting) > 1:
            offered = tied_choices(outcome.fitting, outcome.desire.obj)  # those listed
        self.state = Discussing(pending, turn.slots, outcome.key, text, repeats, offered)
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
            names = outcome.desire.dest.named
            named = tuple(c for c in self.belief.containers if c.name in names)
            left_out = outcome.dest_out  # "the basket that isn't green": never offered
            if left_out is not None:
                named = excluding(named or self.belief.containers, left_out, self.belief.things)
            return named or self.belief.containers
        return outcome.fitting


#: Keys of a reply that asks which objects, or how many, are meant ("the wooden one": which
#: one?; 把闪亮的杯子放进盒子: which one, or both?): where an unread word is said back.
_WHICH_OBJECT = frozenset({"mm_many", "ask_object", "ask_which_or_qty", "ask_qty"})


def _no_place(parse: Parse) -> bool:
    """The parse says no place to put its objects (a bare "the red one" is an object here)."""
    return parse.dest.empty or parse.dest == parse.obj


def _picked(offered: tuple[Thing, ...], said: Mention) -> Thing | None:
    """The one of the objects offered that a colour or size said alone picks out ("the green
    one"), or a colour or size with a place among those offered (右边那个，小的 of a big and a
    small white mug both on the left: the right one of the two, which is the small one); None
    when no objects were offered, another name was said, or the words fit none or several of
    them (or the place picks one the colour or size does not fit)."""
    if len(offered) < 2 or any(t.container for t in offered):
        return None
    if said.color is None and said.size is None:
        return None
    if said.name is not None and not any(t.name == said.name for t in offered):
        return None
    spec = ObjectSpec(color=said.color, size=said.size)
    chosen = [t for t in offered if fits(t, spec)]
    if said.placed:
        if said.location is None or said.row is not None or said.near is not None:
            return None
        there = select_place(offered, said.location, 1, said.rank, said.also)
        chosen = [t for t in there if t in chosen]
    return chosen[0] if len(chosen) == 1 else None


def _among(offered: tuple[Thing, ...], said: Mention) -> Thing | None:
    """The one of the containers offered that a place said alone picks out (左边那个, "the
    one on the right"); None when nothing was offered, more than a place was said, or the
    place does not pick one of them."""
    if len(offered) < 2 or said.location is None or said.row is not None:
        return None
    if not all(t.container for t in offered):
        return None
    if said.name or said.names or said.color or said.size or said.unknown_name or said.near:
        return None
    chosen = select_place(offered, said.location, 1, said.rank, said.also)
    return chosen[0] if len(chosen) == 1 else None


def _any(
    desire: Desire,
    parse: Parse,
    asked: tuple[Slot, ...],
    containers: frozenset[str],
    objects_settled: bool = False,
) -> Desire:
    """ "Any", 随便, 哪个都行: the robot may choose the container when that is what was asked
    or what the words name (哪个篮子都可以, "any basket", "the big apple in any basket" when
    the objects leave nothing to choose: ``objects_settled``), else the objects."""
    of_dest = any(about_destination(s) for s in asked) and not any(about_object(s) for s in asked)
    said = parse.dest
    alone = parse.obj.empty or parse.obj == said or objects_settled
    names_dest = said.name in containers and alone
    # "put it anywhere", 放哪儿都行: a destination of every container, no one of them named
    anywhere = said.name is None and bool(said.names) and said.names <= containers
    if (of_dest and parse.obj.name is None) or names_dest or (anywhere and not said.placed):
        return replace(desire, any_dest=True)
    if "Obj_qty" in asked and desire.qty is None:
        # "how many?" - 哪根都行 / "any": one of them, and the reply says which it took
        return replace(desire, any_choice=True, qty=1)
    return replace(desire, any_choice=True)
