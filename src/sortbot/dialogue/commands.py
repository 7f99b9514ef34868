"""Several commands said at once ("put A in X and B in Y"): where one utterance splits into
commands, and the "and" the robot cannot take as one request (said back, nothing moves)."""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from sortbot.dialogue.counted import CountedKinds
from sortbot.dialogue.discourse import (
    PUNCTUATION,
    SENTENCE_BREAK,
    Markers,
    command_pieces,
    exclusion_markers,
    joined_by_and,
    repair_points,
    then_markers,
)
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.rules import fragment, has_content, one_for
from sortbot.dialogue.state import Confirming, Discussing, Idle, Pending, Plan
from sortbot.language.base import Mention, Parse
from sortbot.reasoning.belief import select_by_location
from sortbot.reasoning.desire import Desire, replenish
from sortbot.reasoning.interaction import Assessment, assess_sort, without_location
from sortbot.reasoning.matching import match_objects, sum_expobj
from sortbot.reasoning.slots import about_object

#: The first pause of a part ("both, the brown"): a comma, a dash, a colon.
_PAUSE = re.compile(r"\s*(?:\u2014|\u2013|--+|\s-\s|[,:;])\s*")


@dataclass(frozen=True)
class Split:
    """The commands one utterance holds, in order, and the one of them that waits beside
    a part the table has nothing for ("the green ball and the pink block" with no pink
    block: the green ball waits while the block is discussed; :attr:`Plan.beside`)."""

    commands: tuple[str, ...]
    beside: str | None = None


class Commands(CountedKinds):
    """Splitting an utterance into the commands it holds."""

    def _commands(self, text: str, m: Markers) -> Split | Reply:
        """The commands of one utterance, in order; a Reply when an "and" joins two objects
        the robot cannot take as one request (it says which part, and does nothing)."""
        beside: str | None = None
        pieces: list[str] = []
        text = self._added_sentence(text, m)
        counted = self._counted_kinds(text, m)
        if isinstance(counted, Reply):
            return counted
        if counted is not None:
            return Split(counted)  # 苹果两个，梨一个: each kind its own part
        for said in command_pieces(self._run_on(text, m), m):
            piece = said.text
            excepting = any(s == 0 for s, _ in exclusion_markers(piece, m))  # "…, but not X"
            # "…，不过只要红的": a contrast that narrows what came before, no command of its own
            excepting = excepting or any(s == 0 for s, _ in m.find(piece, m.restrict))
            # ("ok then a peach": a particle before "then" is no command of its own)
            # ("put A in X, and B, and C too": an object said after ", and" is one more
            # object of the command before it, never folded into it with its "and" lost)
            also = (
                bool(pieces)
                and has_content(self._lp(pieces[-1], self.vocab))
                and (self._after_then(text, piece, m) or self._after_and(text, piece, m))
                and (
                    self._object_only(piece)
                    or self._one_of_kind(self._lp(pieces[-1], self.vocab).obj, piece)
                )
            )
            # "no grey one? then the blue one, and the bottles to the basket": the answer to
            # what the robot asked, then a whole command of its own: two parts
            answered = (
                len(pieces) == 1
                and isinstance(self.state, Discussing)
                and not self._is_command(pieces[0])
                and has_content(self._lp(pieces[0], self.vocab))
                and self._command_of_its_own(piece)
            )
            if (
                pieces
                and not also
                and not answered
                and (
                    excepting
                    or not (self._is_command(piece) and self._is_command(pieces[-1], whole=True))
                    or self._remark_after(pieces[-1], piece, m)
                )
            ):
                # one command after all ("A and also B into X": its "and" is kept)
                joint = (" and " if said.and_joined else ", ") if m.spaced else "，"
                pieces[-1] += joint + piece
            else:
                pieces.append(piece)
        out: list[str] = []
        for piece in pieces:
            narrowed = self._narrowed(piece, m)
            if narrowed is not None:
                out.extend(narrowed)  # "cookies and chocolate, but only the small cookies"
                continue
            two = self._contrasted(piece, m)
            if two is not None:
                out.extend(two)  # "put A in X but B in Y": two commands, not an exclusion
                continue
            joined = joined_by_and(piece, m, self._after_thing) or self._juxtaposed(piece)
            if joined is not None and self._joins_left_out(piece, joined[0], m):
                out.append(piece)  # "everything except the kneepad and the puck": one task
                continue
            if joined is None:
                # "put the plate, the spoon in the box": a list without "and", each its task
                out.extend(self._enumerated(piece, m, last=True) or [piece])
                continue
            left, right = piece[: joined[0]].strip(" ,，"), piece[joined[1] :].strip(" ,，")
            listed = self._enumerated(left, m)
            if listed:
                # "put the plate, the spoon and the red mug in the box": the ones listed
                # before the last go where it goes, one task each
                out.extend(listed[:-1])
                left = listed[-1]
            gapped = self._gapped(left, right, m)
            whole = self._is_command(left, whole=True)
            put = self._lp(gapped, self.vocab).dest
            # a place that picks no container ("at the front" of two baskets side by side)
            # tells where the object is; one that picks one ("on the right") is where it goes
            named = bool(put.name or put.names or put.by_contents) or bool(
                put.location and select_by_location(self.belief.containers, put.location, 1)
            )
            if whole and not named and self._object_only(right):
                out.extend((left, right))  # "put A in X and B at the front": B goes to X too
            elif whole and self._is_command(gapped):
                # ("put A on the left and B in X": A on the left, both into X)
                out.extend((self._place_of_objects(left, m, named) or left, gapped))
            elif self._shares_destination(left, gapped, m, piece):
                # "put A and B in X": two tasks, one destination
                out.extend(self._shared_parts(left, gapped, m))
            elif (each := self._each_answers(left, right)) is not None:
                return each  # "which ones?" -> "the big red one and the small green one"
            elif (parts := self._part_absent(left, right)) is not None:
                # "the green ball and the pink block" with no pink block: that part is
                # discussed first (said back, nothing moves), the other waits beside it
                beside = parts[1]
                out.extend(parts)
            elif self._set_of_objects(left, right) or self._verb_and_set(left, right):
                out.extend((left, right))  # "the orange can and the green can": one each
                if isinstance(self.state, Discussing):
                    # "grab three balls" -> "the two red ones and the green one": the parts
                    # say how many each, not the number first asked for
                    p = self.state.pending
                    asked_for = Pending(replace(p.desire, qty=None), p.retrieved)
                    self.state = replace(self.state, pending=asked_for)
            elif self._both_named(piece, left, right) and self._told_apart(left, gapped):
                # "the small car and the big doll", 把西瓜和大菠萝拿走: one phrase cannot
                # carry the size of one kind and not the other's: two parts, one destination
                out.extend((self._each(left, gapped, m), gapped))
            elif (
                self._two_objects(left, right, m)
                and not self._both_named(piece, left, right)
                and not self._one_absent(left, right)
            ) or self._two_places(left, right):
                part = piece if len(piece) <= 80 else piece[:77] + "..."
                return Reply(self.book.say("not_understood_part", part=part), "ask", self._asked)
            else:
                out.append(piece)
        return Split(tuple(out) or (text,), beside)

    def _leave_said_first(self, text: str, m: Markers) -> str:
        """ "Leave the white mug, put the red mugs in the box", "keep the big one and put the
        rest away": a clause opening the utterance with a word of leaving a thing where it is,
        with no destination of its own, before a whole command, is what that command leaves
        out: read as said after it ("put the red mugs in the box, leave the white mug"). "Leave
        it in the box" names where it goes and stays as it is."""
        if not m.spaced or not any(s == 0 for s, _ in m.find(text, m.leave_first)):
            return text
        cut = _CLAUSE_END.search(text)
        if cut is None:
            return text
        clause, rest = text[: cut.start()].strip(), text[cut.end() :].strip()
        said = self._lp(clause, self.vocab)
        if (not said.dest.empty and said.dest != said.obj) or not self._is_command(rest):
            return text
        return f"{rest.rstrip(' .!')}, {clause}"

    def _left_out_after(self, piece: str, at: int, m: Markers) -> bool:
        """The clause of ``piece`` that holds ``at`` ends with a marker said after what it
        leaves out (剪刀跟针插都不要动), with nothing in it that says where things go."""
        if m.spaced:
            return False
        end = next((p.start() for p in PUNCTUATION.finditer(piece, at)), len(piece))
        start = max((p.end() for p in PUNCTUATION.finditer(piece, 0, at)), default=0)
        clause = piece[start:end].rstrip(" !！吧了啊")
        marker = next((w for w in m.except_after if clause.endswith(w)), None)
        if marker is None:
            return False
        said = self._lp(clause.removesuffix(marker), self.vocab)
        return said.dest.empty or said.dest == said.obj

    def _joins_left_out(self, piece: str, at: int, m: Markers) -> bool:
        """The "and" at ``at`` joins what an exclusion leaves out ("all the cones except the
        yellow and blue ones", "everything but the kneepad and the puck"): an exclusion marker
        comes before it with nothing between them that says where things go; or the "and"
        opens the exclusion itself ("..., and keep the blue one"); or, in Chinese, the clause it
        is in ends with a marker said after what it leaves out (剪刀跟针插都不要动: both)."""
        found = exclusion_markers(piece, m)
        if any(s == at for s, _ in found) or self._left_out_after(piece, at, m):
            return True
        marks = [e for s, e in found if e <= at]
        if not marks:
            return False
        between = self._lp(piece[marks[-1] : at], self.vocab)
        return between.dest.empty or between.dest == between.obj

    def _parts_counted(self, parse: Parse, text: str = "") -> Parse:
        """ "The comb and the razor" - "where?" - "both into the back box": a number said with
        no object while the parts of one request are discussed counts those parts together
        ("both", "all of them", "the two"), not more of the part discussed now. When it is
        every one of each part ("plasters and bandages" - "how many plasters?" - "all four",
        two of each; "all of them"), each part whose number was not said takes all of its
        own (:attr:`Plan.all_of_each`). So does a number said apart before the parts of this
        very utterance ("how many?" - "both, the brown and the white one": one each)."""
        qty = parse.qty
        if not self.plan.queue or qty is None:
            return parse
        later = [self._lp(p, self.vocab) for p in self.plan.queue]
        if not parse.obj.empty:
            # (or a number of more than one said of a singular part: "both the brown bunny
            # and the white one", the two together)
            apart = self._counted_apart(text, qty) or (parse.plural is False and qty != 1)
            if not apart or any(isinstance(p.qty, str) for p in later):
                return parse
            single = all(n is not True for n in (parse.plural, *(p.plural for p in later)))
            together = 1 + sum(p.qty if isinstance(p.qty, int) else 1 for p in later)
            together += sum(len(a.objects) for _, a in self.plan.ready)
            return replace(parse, qty=None) if single and qty == together else parse
        if not isinstance(self.state, Discussing) or self.state.pending.desire.topic != "sort":
            return parse
        desire = self.state.pending.desire
        parts = [(desire.qty, desire.obj), *((p.qty, p.obj) for p in later)]
        counted = sum(len(a.objects) for _, a in self.plan.ready)
        one_each = counted + sum(n if isinstance(n, int) else 1 for n, _ in parts)
        if qty == one_each:
            return replace(parse, qty=None)
        fits = [len(sum_expobj(self.belief.on_platform(), without_location(o))) for _, o in parts]
        every = counted + sum(
            n if isinstance(n, int) else f for (n, _), f in zip(parts, fits, strict=True)
        )
        if qty == "all" or qty == every:
            self.plan = replace(self.plan, all_of_each=True)
            return replace(parse, qty="all" if desire.qty is None else None)
        return parse

    def _counted_apart(self, text: str, qty: object) -> bool:
        """``text`` is the first part of this utterance's parts, and opens with the number
        ``qty`` said alone before a pause ("both, the brown"), not one of the part's own
        ("two red cups")."""
        if not text or self.plan.current != text:
            return False
        head = _PAUSE.split(text, maxsplit=1)
        if len(head) < 2 or not head[1].strip():
            return False
        said = self._lp(head[0], self.vocab)
        return said.qty == qty and said.obj.empty and said.dest.empty

    def _withdrawal(self, text: str, m: Markers) -> str | Reply | None:
        """A part of a request taken back (markers ``withdraw``, and ``only`` before what is
        still wanted), in either of two readings:

        - a kind of thing of a request of several parts ("never mind the blocks",
          算了，不要积木了，只要绿球, 积木就算了): the parts about it go wherever they are
          (discussed, still to come, being confirmed; :meth:`_kind_withdrawn`);
        - the part the robot just said the table has nothing for ("forget the block", "never
          mind the banana" with no word known for it, "just the green ball" naming the part
          that waits; :meth:`_missing_withdrawn`).

        Returns the text to read as the request (the state and plan updated), the reply, or
        None when nothing is taken back (the utterance is read as usual)."""
        phrases, rest = self._withdrawn_clauses(text, m)
        kinds: set[str] = set()
        for phrase in phrases:
            obj = self._lp(phrase, self.vocab).obj
            if not (obj.name or obj.names):
                kinds = set()  # 不要红的, "never mind the banana": no kind of the request
                break
            kinds |= obj.named
        taken = self._kind_withdrawn(kinds, rest, m) if kinds else None
        return taken if taken is not None else self._missing_withdrawn(phrases, rest)

    def _withdrawn_clauses(self, text: str, m: Markers) -> tuple[list[str], str]:
        """The phrases the clauses of ``text`` take back with a ``withdraw`` marker ("forget
        the block", 积木不要了, 不要积木了: "the block", 积木), and the other clauses ("just the
        green ball", 只要绿球). A clause whose marker takes back nothing named (算了, "forget
        it") gives up on what was just said: it is neither."""
        withdrawn: list[str] = []
        kept: list[str] = []
        for clause in re.split(r"[,，;；。.!！]", text):
            clause = clause.strip()
            # ("the pink scrap": a marker that is a name of the scene's things, said inside
            # a phrase, names them; opening the clause it is the verb, "scrap the blue one")
            said = [
                (a, b)
                for a, b in m.find(clause, m.withdraw)
                if a == 0 or clause[a:b].lower() not in self.vocab.names
            ]
            if not said:
                kept.append(clause)
                continue
            words = (clause[a:b].strip() for a, b in _gaps(said, len(clause)))
            rest = (" " if m.spaced else "").join(w for w in words if w).strip(" 了")
            if rest and not self._lp(rest, self.vocab).obj.empty:
                withdrawn.append(rest)
        return withdrawn, (", " if m.spaced else "，").join(k for k in kept if k)

    def _kind_withdrawn(self, withdrawn: set[str], said_now: str, m: Markers) -> Reply | None:
        """The ``withdrawn`` kinds of thing dropped from a request of several parts (the parts
        about them discussed, still to come, or being confirmed); what else is said
        (``said_now``: 只要绿球) is the request, or, when it is a part still to come, that
        part; after an ``only`` marker nothing else of the request stays. With nothing left,
        the task is called off. None when no part of the request is of those kinds."""
        pending = self._pending
        if pending is None or pending.desire.topic != "sort":
            return None
        state = self.state
        confirming = state if isinstance(state, Confirming) else None
        ready = (
            (*confirming.before, (confirming.intention, confirming.assessment))
            if confirming is not None
            else self.plan.ready
        )
        queue = () if confirming is not None else self.plan.queue

        def gone(spec: Mention) -> bool:
            return bool(spec.named) and not spec.named - withdrawn

        cut = _without_kinds(pending.desire, withdrawn)
        if cut is not None and not said_now and not (confirming and confirming.before):
            # 把西瓜和石榴放进托盘 -> 西瓜就算了: the part of two kinds goes on with the other
            self.state = Idle()
            outcome = assess_sort(self.belief, cut)
            return self._reply_for(outcome, [], Pending(outcome.desire, pending.retrieved))
        kept = tuple((i, a) for i, a in ready if not gone(a.desire.obj))
        left = [q for q in queue if not gone(self._lp(q, self.vocab).obj)]
        current_gone = confirming is None and gone(pending.desire.obj)
        if len(kept) == len(ready) and len(left) == len(queue) and not current_gone:
            return None
        if said_now:
            now = self._lp(said_now, self.vocab).obj

            def same(spec: Mention) -> bool:
                return spec.names == now.names and now.color in (None, spec.color)

            later = [q for q in left if same(self._lp(q, self.vocab).obj)]
            if m.says(said_now, m.only):
                left = later  # 只要红球: only that, nothing else of the request
                kept = tuple((i, a) for i, a in kept if same(a.desire.obj))
            if later or any(same(a.desire.obj) for _, a in kept):
                said_now = ""  # 只要绿球: the part still to come, with its own destination
        self.state = Idle()
        if confirming is None and not current_gone:
            # a later part taken back (绿球不要了): the part discussed goes on, asked anew
            self.plan = Plan(kept, tuple(left))
            return self._reply_for(assess_sort(self.belief, pending.desire), [], pending)
        pieces = [p for p in (said_now, *left) if p]
        if pieces:
            self.plan = Plan(kept, tuple(pieces[1:]))
            nxt = self._lp(pieces[0], self.vocab)
            if nxt.dest.empty and not pending.desire.dest.empty:
                nxt = replace(nxt, dest=pending.desire.dest, sort_cue=True)  # the same place
            return self._on_utterance(nxt)
        if kept:
            *before, (_, last) = kept
            self.plan = Plan(tuple(before), ())
            return self._reply_for(last, [], Pending(last.desire, pending.retrieved))
        self._drop_plan()
        return Reply(self.book.say("cancelled"), "ask", ("interrogative", "Obj_name"))

    def _contrasted(self, piece: str, m: Markers) -> tuple[str, str] | None:
        """ "Put the bottle in the tray but the red can in the box": a contrast between two
        whole commands (the second may share the first's verb); None when what follows the
        marker is no command of its own ("… but not the red one" leaves something out)."""
        for s, e in m.find(piece, m.contrast):
            left, right = piece[:s].strip(" ,，"), piece[e:].strip(" ,，")
            if not left or not right or not self._is_command(left, whole=True):
                continue
            gapped = self._gapped(left, right, m)
            if self._is_command(gapped, whole=True) and self._lp(right).affirm is not False:
                return left, gapped
        return None

    def _enumerated(self, text: str, m: Markers, last: bool = False) -> list[str]:
        """ "put the plate, the spoon" (before "and the red mug …"): a command with no
        destination and object phrases listed after it, each a command of its own sharing the
        verb; [] when ``text`` is no such list. With ``last`` the list is the whole request
        and its last phrase may say where all go ("put the plate, the spoon in the box"); then
        each phrase names a kind of its own (not "the cup, the red cup": said again). A
        phrase broken off for another ("put the cups— no, the plates, in the box") is a
        self-repair, no list."""
        # (a dash parts phrases too: "那个小的白线轴——哦不，那个白色的划粉" is a self-repair)
        parts = [p.strip() for p in re.split(r"[,，、]|—+", text) if p.strip()]
        if len(parts) < 2 or not self._is_command(parts[0]) or repair_points(text, m):
            return []
        first = self._lp(parts[0], self.vocab)
        if not first.dest.empty:
            return []
        listed = [self._gapped(parts[0], p, m) for p in parts[1:]]
        for k, p in enumerate(parts[1:]):
            placed = last and k == len(parts) - 2 and self._is_command(listed[k], whole=True)
            if not ((self._object_only(p) or placed) and self._on_table(p)):
                return []
        names = [self._lp(p, self.vocab).obj.name for p in parts]
        if last and (None in names or len(set(names)) < len(names)):
            return []
        return [parts[0], *listed]

    def _verb_and_set(self, left: str, right: str) -> bool:
        """ "put the knife and the red lid away", "move the stapler and the green pen": a
        sorting verb, then two object phrases and no destination for either (one container,
        asked once, for both)."""
        if isinstance(self.state, Discussing):
            return False
        a = self._lp(left, self.vocab)
        if not a.sort_cue or a.obj.empty or not a.dest.empty or a.interrogative is not None:
            return False
        if not self._on_table(left):
            return False
        if self._object_only(right):
            return self._on_table(right)
        return self._one_of_kind(a.obj, right)

    def _one_of_kind(self, before: Mention, right: str) -> bool:
        """ "put the white radish and the red one": a phrase after "and" that says only what
        the object is like, no noun, no verb, no place, is one of the kind named before it;
        something of that kind and look is on the table. After a phrase that names no kind
        either ("take the yellow one and the blue one") it is whatever has that look."""
        p = self._lp(right, self.vocab)
        said = p.obj
        like = bool(said.color or said.size) and not (said.name or said.names or said.unknown_name)
        if not like or not fragment(p):
            return False
        if not (p.dest.empty or p.dest == said) or p.interrogative is not None or p.unknown:
            return False
        if not (before.name or before.names) and (before.unknown_name or not before.color):
            return False
        one = one_for(p, before)
        desire, _ = replenish(
            Desire("sort"), replace(one, dest=Mention()), (), self.vocab.containers
        )
        outcome = assess_sort(self.belief, desire)
        counted = p.qty is not None or p.plural or len(outcome.fitting) == 1
        return outcome.key != "mm_none" and counted

    def _set_of_objects(self, left: str, right: str) -> bool:
        """ "the orange can and the green can", "the two red ones and the green one": two
        phrases that each name objects and nothing else, said to start a task or to answer
        which objects; each is a part of the request (one container, one intention)."""
        if not (self._object_only_or_one(left) and self._object_only_or_one(right)):
            return False
        if self._asked_other_than_objects():
            return False
        # a part the table has nothing for ("and the blue corn") is said back with the rest
        return self._on_table(left) and self._on_table(right)

    def _part_absent(self, left: str, right: str) -> tuple[str, str] | None:
        """ "The green ball and the pink block", "a peach and a banana": two object phrases,
        one of which nothing on the table fits: (that one, the other), else None."""
        # ("I want the banana and the red cherries": the first may carry the verb)
        request = self._is_command(left) and self._lp(left, self.vocab).dest.empty
        if not ((request or self._object_only_or_one(left)) and self._object_only_or_one(right)):
            return None
        if self._asked_other_than_objects():
            return None
        there = [self._fits_some(t) for t in (left, right)]
        if there[0] == there[1]:
            return None
        return (right, left) if there[0] else (left, right)

    def _asked_other_than_objects(self) -> bool:
        """Under discussion, the question last asked is not about the objects (an answer
        there names no set of objects)."""
        return isinstance(self.state, Discussing) and not (
            self._asked and about_object(self._asked[0])
        )

    def _fits_some(self, text: str) -> bool:
        """Something on the table fits the objects ``text`` names (of the kind discussed)."""
        return self._assess_objects(text)[1].key != "mm_none"

    def _assess_objects(self, text: str) -> tuple[Parse, Assessment]:
        """``text`` read as objects of the kind discussed (no destination), and how the table
        answers them."""
        said = self._lp(text, self.vocab)
        return said, self._assess_said(said)

    def _assess_said(self, said: Parse) -> Assessment:
        pending = self._pending
        discussed = isinstance(self.state, Discussing) and pending is not None
        base = replace(pending.desire, qty=None) if discussed and pending else Desire("sort")
        desire, _ = replenish(
            base, replace(said, dest=Mention()), self._asked, self.vocab.containers
        )
        return assess_sort(self.belief, desire)

    def _place_of_objects(self, left: str, m: Markers, named: bool) -> str | None:
        """ "put the jam on the left and the ink into the box": a place after the first
        object, said where the second part names where both go, is where that object is when
        it tells apart the objects of its kind (the jam on the left, of two jams), not where
        it goes; ``left`` without its verb, or None (also when the second part's destination
        is not ``named``)."""
        p = self._lp(left, self.vocab)
        d = p.dest
        if (
            not named
            or d.location is None
            or d.name
            or d.names
            or d.by_contents
            or p.obj.location is not None
        ):
            return None
        found = self._sort_verb(left, m, anywhere=True)  # ("could you put …": said later)
        if found is None:
            return None
        rest = found[1]
        said, placed = self._assess_objects(rest)
        if said.obj.location != d.location or placed.key.startswith("mm_"):
            return None
        unplaced = self._assess_said(replace(said, obj=replace(said.obj, location=None)))
        return rest if unplaced.key == "mm_many" else None

    def _missing_withdrawn(self, phrases: list[str], rest: str) -> str | Reply | None:
        """The answer to "there is no pink block" while other parts of the request wait or are
        ready ("the green ball and the pink block", "put A and B in the box"):

        - withdrawing the missing part (``phrases`` that name it: "forget the block", "never
          mind the banana", "no block then") drops it; what else the answer says (``rest``)
          is the request, else the part that waits is, else the parts ready are proposed
          again;
        - naming the part that waits again ("just the green ball") means that part alone.

        Returns the text to read as the request (the state and plan updated), a proposal of
        the parts ready, or None when the answer is read as usual (a substitute: "the blue
        one then")."""
        plan, pending = self.plan, self._pending
        parts = bool(plan.queue or plan.ready)
        at_none = isinstance(self.state, Discussing) and self._last_key == "mm_none"
        if pending is None or not parts or not at_none:
            return None
        withdrawn = list(phrases)
        if withdrawn and not all(self._names_discussed(w, pending.desire.obj) for w in withdrawn):
            return None  # it withdraws something else: read as usual
        waiting = plan.beside if plan.queue[:1] == (plan.beside,) else None
        said = self._lp(rest, self.vocab) if rest else None
        if (
            said is not None
            and waiting is not None
            and not said.obj.empty
            and self._refers_to(said.obj, self._lp(waiting, self.vocab).obj)
        ):
            withdrawn, rest = [*withdrawn, ""], waiting  # that part alone
        if not withdrawn:
            return None
        self.state = Idle()
        if rest and said is not None and has_content(said):
            self.plan = Plan(plan.ready, plan.queue[1:] if rest == waiting else plan.queue)
            return rest
        if plan.queue:
            self.plan = Plan(plan.ready, plan.queue[1:])
            return plan.queue[0]
        *before, (_, last) = plan.ready
        self.plan = Plan(tuple(before), ())
        return self._reply_for(last, [], Pending(last.desire, None))

    def _names_discussed(self, words: str, spec: Mention) -> bool:
        """ "the block", "the banana": a phrase that names the thing discussed (the pink
        block nothing fits) by its kind or its unknown word, with no colour or size of its
        own that differs."""
        said = self._lp(words, self.vocab).obj
        kinds = said.named
        theirs = spec.named
        unknown = said.unknown_name is not None and said.unknown_name == spec.unknown_name
        if not (kinds & theirs or unknown):
            return False
        return all(getattr(said, a) in (None, getattr(spec, a)) for a in ("color", "size"))

    def _refers_to(self, said: Mention, waiting: Mention) -> bool:
        """ "just the cherries" for "the red cherries": the things the waiting part names are
        among those the answer names, and the answer names nothing of another kind."""
        pool = self.belief.on_platform()
        theirs = {t.id for t in sum_expobj(pool, without_location(waiting), self.belief.things)}
        found = sum_expobj(pool, without_location(said), self.belief.things)
        kinds = waiting.named
        return bool(theirs) and theirs <= {t.id for t in found} and {t.name for t in found} <= kinds

    def _on_table(self, text: str) -> bool:
        """Something on the table fits the objects ``text`` names (of the kind discussed),
        and the phrase says how many of them, or only one fits."""
        said, outcome = self._assess_objects(text)
        # how many of it is said, or only one fits ("a red one" of three: said back)
        counted = said.qty is not None or said.plural or len(outcome.fitting) == 1
        return outcome.key != "mm_none" and counted

    def _object_only_or_one(self, text: str) -> bool:
        """An object phrase with no verb ("the green can"), or one that says only what the
        object is like ("the two red ones", "the green one") while objects are discussed."""
        if self._object_only(text):
            return True
        p = self._lp(text, self.vocab)
        said = p.obj
        like = bool(said.color or said.size or said.location)
        return (
            isinstance(self.state, Discussing)
            and like
            and (p.dest.empty or p.dest == said)
            and p.interrogative is None
            and fragment(p)
        )

    def _object_only(self, text: str) -> bool:
        """A phrase that names objects and nothing else: no verb, no place to put them, no
        question ("the small red apple at the front")."""
        p = self._lp(text, self.vocab)
        bare = p.obj == p.dest
        names = bool(p.obj.name or p.obj.names or p.obj.unknown_name)
        return (
            names
            and (p.dest.empty or bare)
            and p.interrogative is None
            and not any(t.pos == "VERB" for t in p.sentence.tokens)
        )

    def _after_then(self, text: str, piece: str, m: Markers) -> bool:
        """``piece`` follows a "then" marker in ``text`` ("…, and also B", "…, then B")."""
        at = text.find(piece)
        before = text[:at].rstrip(" ,，;；")
        return at > 0 and any(e == len(before) for _, e in then_markers(text, m))

    def _after_and(self, text: str, piece: str, m: Markers) -> bool:
        """``piece`` follows an "and" said after a clause break in ``text`` ("…, and B")."""
        at = text.find(piece)
        before = text[:at].rstrip(" ,，;；")
        return at > 0 and any(e == len(before) for _, e in m.find(text, m.ands))

    def _shares_destination(self, left: str, gapped: str, m: Markers, piece: str = "") -> bool:
        """ "put the lemon and the banana in the box": a command with a verb and an object but
        no destination, joined to one that says where; both go there."""
        if not self._is_command(gapped, whole=True):
            return False
        a = self._lp(left, self.vocab)
        if self._sort_verb(left, m) is None:
            first = re.split(r"[,;，；]", gapped, maxsplit=1)[0]
            # 把大青苹果和橙子放进盒子 (no verb before 和): two tasks when one phrase has a
            # colour, size or place of its own (one mention would give it to both, and drop
            # the orange), or when the whole was read as one of them ("the red dumbbell and
            # the red headband, basket please"); 把柠檬和罐子都放… stays one task of two kinds
            b = self._lp(gapped, self.vocab).obj
            own = (a.obj.color, a.obj.size, a.obj.place_key) != (b.color, b.size, b.place_key)
            # a number of its own (苹果同一只梨, 两只鸭子和两只小熊: one number would count
            # both), said in its own clause ("A and B, both into X": both is the two of them)
            own = own or any(self._counted(c) for c in (left, first))
            # 鸭子和梨，两个都放进盒子: where nouns say no number, a count of the two together
            # gives each its own (one), so they are two tasks
            own = own or (bool(m.one_each) and bool(m.find(gapped, m.together_after)))
            # 大三文鱼跟大手卷 with one big salmon and one big hand roll: the same look said
            # of each, each picking out one thing, is one of each, not "how many?" of both
            same_looks = bool(a.obj.color or a.obj.size) and not (m.spaced or own)
            own = own or (same_looks and self._each_singles_out(left, first))
            one = not piece or self._both_named(piece, left, gapped)
            # ("the yellow one and the red one, both into the blue one": told apart by colour
            # or place, with no name, they are still two things)
            # (where words are spaced: 把红的和绿的放到… stays one request, said back)
            # (unspaced, it is two things where each phrase on its own picks out one thing:
            # 白的跟黄的，都搁红的里头 with one white thing and one yellow one)
            looks = bool(a.obj.color or a.obj.size or a.obj.place_key)
            attrs = looks and (m.spaced or self._each_singles_out(left, first))
            told = bool(a.obj.name or a.obj.names) or attrs
            if not told or (not own and one):
                return False
        # (a bare phrase, "the yellow one", could answer either slot: said with no verb before
        # a command while nothing is asked, it is one of the things)
        bare = (
            a.dest == a.obj
            and self._sort_verb(left, m) is None
            and not isinstance(self.state, Discussing)
        )
        return (a.dest.empty or bare) and not a.obj.empty and a.interrogative is None

    def _each_singles_out(self, *phrases: str) -> bool:
        """Each of ``phrases``, read as the objects alone, picks out exactly one thing on the
        table (前头最右边那个白的, 第二排那个红的): no number is left open by either."""
        for text in phrases:
            said = self._lp(text, self.vocab)
            if said.obj.empty or said.qty not in (None, 1, "all"):
                return False
            found = match_objects(self.belief, said.obj, 1)
            if found.value != 1.0 or len(found.selected) != 1:
                return False
        return True

    def _counted(self, text: str) -> bool:
        """``text`` says a number of things with a numeral (两只鸭子, "two pears"; not the
        one of "the lemon")."""
        p = self._lp(text, self.vocab)
        return isinstance(p.qty, int) and any(t.pos == "NUM" for t in p.sentence.tokens)

    def _each(self, left: str, gapped: str, m: Markers) -> str:
        """ "A和B都放…": a word of each said after the second object (都) is of the first
        one too, when the first says no number of its own; ``left`` with it said."""
        said = m.find(gapped, m.each_after)
        if not said or self._lp(gapped, self.vocab).qty != "all":
            return left
        if self._lp(left, self.vocab).qty is not None:
            return left  # 一个苹果和梨都…: its own number stands
        s, e = said[0]
        return f"{left} {gapped[s:e]}" if m.spaced else left + gapped[s:e]

    def _shared_parts(self, left: str, gapped: str, m: Markers) -> tuple[str, str]:
        """The two tasks of "put A and B in X": A with what is said of each (都), and B; a
        count of the two together keeps each one's own number ("both": the clam and the
        cockle), or, where nouns say none, gives each one (鸭子和梨，两个都…: 鸭子一个, 梨一个)."""
        together = self._counted_together(gapped, m)
        first = self._each(left, together, m)
        if together != gapped and m.one_each and self._lp(first, self.vocab).qty is None:
            first += m.one_each[0]
        return first, together

    def _counted_together(self, gapped: str, m: Markers) -> str:
        """ "the brown clam and the cockle, both into the bowl": "both" said after the second
        of two joined objects counts the two; the second one, said in the singular, keeps
        its own number (one cockle), so the count is left out of its part."""
        said = m.find(gapped, m.together_after)
        if not said:
            return gapped
        s, e = said[0]
        if m.one_each:
            # 鸭子和梨，两个都放进盒子: where nouns say no number, the count of the two is one
            # of each (the second one's here; the first is given its own)
            return gapped[:s].rstrip(" ,，") + "，" + m.one_each[0] + gapped[e:].lstrip(" ,，")
        parse = self._lp(gapped, self.vocab)
        if parse.qty != 2 or parse.plural is not False:
            return gapped
        return gapped[:s].rstrip(" ,") + ", " + gapped[e:].lstrip(" ,")

    def _added_sentence(self, text: str, m: Markers) -> str:
        """ "Stethoscope into the yellow box. The splint too.": a sentence that names only an
        object and closes with an ``also_after`` word, said after a whole command, is one
        more object of that command; it is joined to it as ", and the splint too" (read as
        such), not folded into the first sentence and lost."""
        if not m.spaced or not m.also_after:
            return text
        for cut in SENTENCE_BREAK.finditer(text):
            head, rest = text[: cut.start()], text[cut.end() :].strip()
            said = rest.rstrip(" .!")
            ends = [e for _, e in m.find(said, m.also_after)]
            if not ends or ends[-1] != len(said):
                continue
            if self._is_command(head, whole=True) and self._object_only(said):
                return f"{head}, and {rest}"
        return text

    def _run_on(self, text: str, m: Markers) -> str:
        """ "put the blue glove in the tray put the yellow sponge in the bucket", "the mug in
        the bin the pen in the tray": commands run on with no punctuation (speech-to-text),
        told apart where the words so far make a whole command (an object and where it goes)
        ending on a noun, and the rest makes one too, opening with an article, a number, a verb
        or an interjection ("okay now …"); a clause break is put there. Where an "and" or "then"
        joins them, or any punctuation is typed, the text stays as it is (those are read as
        they are)."""
        if PUNCTUATION.search(text):
            return text
        if not m.spaced:
            return self._run_on_unspaced(text, m)
        words = text.split()
        for k in range(2, len(words) - 1):
            left, right = " ".join(words[:k]), " ".join(words[k:])
            ends, starts = self.language.analyse(left).tokens, self.language.analyse(right).tokens
            if not ends or not starts or ends[-1].pos != "NOUN":
                continue
            if starts[0].pos not in ("DET", "VERB", "NUM", "INTJ"):
                continue  # "to the front | tray but …", "on the far | right into …": one phrase
            if self._cut_is_two_commands(left, right, m):
                return f"{left}, {self._run_on(right, m)}"
        return text

    def _run_on_unspaced(self, text: str, m: Markers) -> str:
        """ "红本子放盒子里蓝本子放篮子里", "把A放进盒子里把B放进篮子": :meth:`_run_on` for a
        language written without spaces (voice input leaves no punctuation). A clause break
        goes between words (the scene's names kept whole) where both sides make a whole
        command and the left one ends on a noun; of several such places the last, so that
        what ends the first command ("盒子里") stays with it. Only where two verbs are said:
        one command has one."""
        tokens = self._lp(text, self.vocab).sentence.tokens
        if sum(t.pos == "VERB" for t in tokens) < 2:
            return text
        for k in range(len(tokens) - 2, 1, -1):
            if tokens[k - 1].pos != "NOUN":
                continue
            left = "".join(t.text for t in tokens[:k])
            right = "".join(t.text for t in tokens[k:])
            if self._cut_is_two_commands(left, right, m):
                return f"{self._run_on_unspaced(left, m)}，{right}"
        return text

    def _cut_is_two_commands(self, left: str, right: str, m: Markers) -> bool:
        """Run-on text cut into ``left`` and ``right`` is two commands: each side a whole
        command, and no "and" or "then" opening the right one (those are read as they are)."""
        if m.opens_with(right, m.ands) or m.opens_with(right, m.then):
            return False
        return self._is_command(left, whole=True) and self._is_command(right, whole=True)

    def _command_of_its_own(self, text: str) -> bool:
        """A whole command that a fragment before it cannot be part of: a sorting verb, or a
        destination that names a container on the table ("the bottles to the basket"), not
        a place said of the object (桌上得一条蛋卷: the one on the table)."""
        if not self._is_command(text, whole=True):
            return False
        p = self._lp(text, self.vocab)
        return p.sort_cue or bool(p.dest.named & self.vocab.containers)

    def _remark_after(self, before: str, piece: str, m: Markers) -> bool:
        """``piece``, said after the command ``before``, is a remark the language reads out of
        the two together (…，阿拉等伊收钞票 "we're waiting for her to take the money": someone
        else's doing): it names nothing of the scene and adds nothing to ``before``."""
        said = self._lp(piece, self.vocab)
        if self._of_scene(said):
            return False
        joined = self._lp(before + (", " if m.spaced else "，") + piece, self.vocab)
        alone = self._lp(before, self.vocab)
        return (joined.obj, joined.dest, joined.qty, joined.unknown) == (
            alone.obj,
            alone.dest,
            alone.qty,
            alone.unknown,
        )

    def _sort_verb(self, text: str, m: Markers, anywhere: bool = False) -> tuple[str, str] | None:
        """A piece's sorting verb and the words after it: the one the piece starts with
        ("put", "把"), or with ``anywhere`` the first said in it ("could you put …"; in a
        language written with spaces only), if any."""
        if m.spaced:
            words = text.split()
            for i, w in enumerate(words if anywhere else words[:1]):
                if self._lp(w, self.vocab).sort_cue:
                    return w, " ".join(words[i + 1 :])
            return None
        if anywhere:
            return None
        for head in (text[:1], text[:2]):
            if head and self._lp(head, self.vocab).sort_cue:
                return head, text[len(head) :]
        return None

    def _gapped(self, left: str, right: str, m: Markers) -> str:
        """ "put A in X and B in Y": the second clause shares the first one's verb."""
        found = self._sort_verb(left, m)
        if found is None or self._sort_verb(right, m) is not None:
            return right
        verb = found[0]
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

    def _juxtaposed(self, piece: str) -> tuple[int, int] | None:
        """Where two descriptions of things are said side by side with no "and" (绿的蓝的都要,
        绿试管蓝试管都放左边): a colour or a size right after a thing's name or 的 that
        contradicts the one said before it, each side describing a thing of the same kind, is
        a second thing, not a colour that replaces the first (the green tube was kept and the
        blue one lost)."""
        tokens = self.language.analyse(piece).tokens
        at, starts, ends = 0, [], []
        for t in tokens:
            found = piece.find(t.text, at)
            starts.append(found if found >= 0 else at)
            at = found + len(t.text) if found >= 0 else at
            ends.append(at)
        for j in range(1, len(tokens)):
            after = tokens[j - 1].pos == "NOUN" or tokens[j - 1].lemma == "的"
            if tokens[j].pos != "ADJ" or not after or piece[ends[j - 1] : starts[j]].strip():
                continue  # (a pause between them is a repair: 小口琴……红色那个)
            cut = ends[j - 1]
            left = self._lp(piece[:cut], self.vocab)
            # the second description ends with its clause (黄的大球儿，不对，红的: the red is
            # a repair's, no colour of the 大 after 黄的)
            clause = re.split(r"[,，;；。!！?？、]|—+|…+|\.{3,}", piece[cut:], maxsplit=1)[0]
            a, b = left.obj, self._lp(clause, self.vocab).obj
            if a.empty or b.empty or not left.dest.empty or self._landmark_of(piece, b):
                continue
            if a.named and b.named and not a.named & b.named:
                continue
            colors = a.color is not None and b.color is not None and a.color != b.color
            sizes = a.size is not None and b.size is not None and a.size != b.size
            if colors or sizes:
                return cut, cut
        return None

    def _landmark_of(self, piece: str, said: Mention) -> bool:
        """``said`` describes the landmark ``piece`` tells its thing by (小的黑计算器，挨着大的
        那个: the big one is where the small one stands, no second thing)."""
        near = self._lp(piece, self.vocab).obj.near
        if near is None:
            return False
        what = near.what
        return (what.color, what.size) == (said.color, said.size) and (
            not said.named or said.named == what.named
        )

    def _after_thing(self, before: str) -> bool:
        """``before`` ends with the name of a thing (一个苹果|同一个梨), not a verb or a marker
        (放进|同一个盒子)."""
        tokens = self.language.analyse(before).tokens
        if not tokens or tokens[-1].pos != "NOUN":
            return False
        return bool(self._lp(tokens[-1].text, self.vocab).obj.named)

    def _narrowed(self, piece: str, m: Markers) -> list[str] | None:
        """ "The cookies and the chocolate, but only the small cookies", 饼干和巧克力，不过只要
        小的饼干: a restriction (marker ``restrict``) that names one kind of two joined by
        "and" narrows that part alone; the two parts, the restriction said with its own.
        None when it names no kind, or both parts or neither (it narrows all that was said)."""
        said = [s for s, _ in m.find(piece, m.restrict) if s > 0]
        if not said:
            return None
        body, narrowing = piece[: said[-1]].strip(" ,，"), piece[said[-1] :]
        kinds = self._lp(narrowing, self.vocab).obj.named
        joined = joined_by_and(body, m, self._after_thing)
        if not kinds or joined is None:
            return None
        left, right = body[: joined[0]].strip(" ,，"), body[joined[1] :].strip(" ,，")
        parts = [left, self._gapped(left, right, m)]
        hits = [i for i, p in enumerate(parts) if self._lp(p, self.vocab).obj.named & kinds]
        if len(hits) != 1:
            return None
        parts[hits[0]] += (", " if m.spaced else "，") + narrowing
        return parts

    def _told_apart(self, left: str, right: str) -> bool:
        """Two phrases that each name one kind of object, of different kinds, and describe
        them differently (a colour, size or place said of one and not the other)."""
        a, b = (self._lp(t, self.vocab).obj for t in (left, right))
        if not (a.name and b.name) or a.named == b.named or len(a.named | b.named) < 2:
            return False
        return (a.color, a.size, a.place_key) != (b.color, b.size, b.place_key)

    def _one_absent(self, left: str, right: str) -> bool:
        """ "a peach and a banana" with no banana here: the absent one is said back (there is
        no banana) as for one thing, rather than the sentence as not understood."""
        a, b = (self._lp(t, self.vocab).obj for t in (left, right))
        return bool(a.unknown_name) != bool(b.unknown_name) and bool(
            a.name or a.names or b.name or b.names
        )

    def _two_objects(self, left: str, right: str, m: Markers) -> bool:
        """ "the red one and the green one": two object phrases joined, no verb after "and"."""
        a, b = self._lp(left, self.vocab), self._lp(right, self.vocab)
        if self._sort_verb(right, m) is not None and not b.dest.empty:
            return False  # "grab X and put it into Y": one command, two verbs
        if b.obj.empty or a.obj.empty:
            return False
        named = any(p.obj.name or p.obj.names for p in (a, b))
        if "all" in (a.qty, b.qty) and named:
            # (红的跟黄的，都搁碗里 names no kind: one phrase would keep the red and drop the
            # yellow, so it is two objects, said back, as without 都)
            return False
        return (b.obj.name, b.obj.color, b.obj.size) != (a.obj.name, a.obj.color, a.obj.size)

    def _each_answers(self, left: str, right: str) -> Reply | None:
        """ "Which ones?" -> "the big red one and the small green one on the left": two object
        phrases that together answer the question about the objects are each one task of the
        desire discussed (its noun and destination), confirmed together. One that does not
        fit on its own yet is discussed, the other waiting; None when neither fits or both
        name the same objects."""
        pending = self._pending
        if not isinstance(self.state, Discussing) or pending is None:
            return None
        if pending.desire.topic != "sort" or not self._asked or not about_object(self._asked[0]):
            return None
        outcomes: list[Assessment] = []
        for text in (left, right):
            p = self._lp(text, self.vocab)
            bare = p.dest.empty or p.dest == p.obj
            if not fragment(p) or p.obj.empty or not bare or p.interrogative is not None:
                return None
            qty = p.qty if p.qty is not None else ("all" if p.plural else 1)
            part = replace(p, dest=Mention(), qty=qty)
            base = replace(pending.desire, qty=None)
            desire, _ = replenish(base, part, self._asked, self.vocab.containers)
            outcomes.append(assess_sort(self.belief, desire))
        ready = [o for o in outcomes if o.kind == "complete"]
        if not ready or ({t.id for t in ready[0].objects} & {t.id for t in outcomes[1].objects}):
            return None
        later = outcomes[1] if ready[0] is outcomes[0] else outcomes[0]
        self.plan = Plan(((self._intention(ready[0]), ready[0]),), ())
        return self._reply_for(later, [], Pending(later.desire, pending.retrieved))


#: where a clause said first ends: a pause, or "and" / "then" joining the next one
_CLAUSE_END = re.compile(r"\s*[,;]\s*(?:and\s+|then\s+)?|\s+(?:and|then)\s+", re.IGNORECASE)


def _without_kinds(desire: Desire, withdrawn: set[str]) -> Desire | None:
    """A desire about several kinds of thing with some of them taken back (西瓜和石榴, then
    西瓜就算了): the desire about the others, its number asked anew unless it was all of them;
    None when it names none of those kinds or only those."""
    spec = desire.obj
    rest = spec.named - withdrawn
    if not spec.named & withdrawn or not rest:
        return None
    name = spec.name if spec.name in rest else min(rest)
    obj = replace(spec, name=name, names=frozenset(rest), word=None)
    return replace(desire, obj=obj, qty=desire.qty if desire.qty == "all" else None)


def _gaps(spans: list[tuple[int, int]], end: int) -> list[tuple[int, int]]:
    """The stretches of a text of length ``end`` between the ``spans``."""
    out, at = [], 0
    for s, e in spans:
        out.append((at, s))
        at = e
    out.append((at, end))
    return out
