"""How one utterance is read before a turn acts on it: a question echoed back before the
request, an exclusion read apart ("everything except the big one"), and container words that
name another kind than the nearest one in the scene."""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import replace

from sortbot.dialogue.asides import Asides
from sortbot.dialogue.discourse import (
    PUNCTUATION,
    SENTENCE_BREAK,
    Exclusion,
    Markers,
    after_tagged_remark,
    exclusion_markers,
    exclusion_readings,
    left_out_after,
    markers,
    repair_points,
    split_exclusion,
)
from sortbot.dialogue.remainder import Remainder
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.rules import has_content
from sortbot.dialogue.state import Discussing
from sortbot.language.base import Location, Mention, Parse, Relation
from sortbot.reasoning.belief import Thing
from sortbot.reasoning.interaction import assess_sort, without_location
from sortbot.reasoning.matching import excluding, landmark_things, sum_expobj
from sortbot.reasoning.slots import about_destination


class Reading(Asides, Remainder):
    """Reading an utterance into the parse a turn acts on."""

    def _without_remark(self, text: str, m: Markers) -> str:
        """ "Oh, they're green, aren't they. Where are the guavas, then?": a remark closed by a
        question tag asks the robot nothing; when a question or a request that names what it
        is about follows it, or an answer to what the robot just asked or complained of, that
        is what the user wants ("the pear's green, isn't it. Put it in the box": "it" needs
        the remark, which stays)."""
        found = after_tagged_remark(text, m)
        if found is None:
            return text
        after = self._lp(found[1], self.vocab)
        names = not after.obj.empty or after.ask_location is not None
        # (or what follows answers what the robot just said it cannot do: "Black? Oh, it's
        # blue, is it — the blue tray, then")
        answers = self._pending is not None and self._last_act in ("ask", "mismatch")
        asks = after.interrogative is not None or after.sort_cue
        return found[1] if (names and asks) or (answers and has_content(after)) else text

    def _goal_said_first(self, text: str, m: Markers) -> str:
        """ "The white tray, please— put the big cheese on it": a container said first, then
        a request whose destination points back at it ("on it", "in there"); the container
        is that destination. The text with the container said in the pointer's place."""
        found = m.find(text, m.pointed_goal)
        brk = _FIRST_PAUSE.search(text)
        if not found or brk is None or brk.end() > found[-1][0]:
            return text
        head, rest = text[: brk.start()].strip(), text[brk.end() :]
        said = self._lp(head, self.vocab)
        names = said.obj.named or said.dest.named
        if said.sort_cue or said.interrogative is not None or said.unknown:
            return text
        if not names or not names <= self.vocab.containers:
            return text
        after = self._lp(rest, self.vocab)
        if after.obj.empty or not after.dest.empty or after.interrogative is not None:
            return text
        s, e = found[-1]
        if " " in text[s:e]:
            start = s + text[s:e].rfind(" ") + 1  # "on it": the container said for "it"
        else:
            start, head = s, f"{m.goal_into} {head}".strip()  # "there": "into the tray"
        return f"{text[brk.end() : start]}{head}{text[e:]}".strip()

    def _landmark_said_before(self, text: str, m: Markers) -> str:
        """ "The leftmost toothbrush and the white one next to it": a landmark that points
        back ("next to it", ``pointed_landmark``) said in the second of two joined things is
        the first of them. The text with that thing said in the pointer's place, so that each
        part reads on its own ("… the white one next to the leftmost toothbrush")."""
        found = m.find(text, m.pointed_landmark)
        if not found:
            return text
        s, e = found[0]
        ands = [a for a in m.find(text[:s], m.ands) if a[0] > 0]
        if not ands:
            return text
        a_start, a_end = ands[-1]
        clause = max((b.end() for b in PUNCTUATION.finditer(text, 0, a_start)), default=0)
        head = text[clause:a_start].strip(" ,，")
        words = head.split() if m.spaced else list(head)
        named = None
        for k in range(len(words)):  # the longest end of it that names things, no verb
            said = (" " if m.spaced else "").join(words[k:])
            p = self._lp(said, self.vocab)
            if not p.sort_cue and p.obj.named and p.dest.empty and p.interrogative is None:
                named = said
                break
        between = self._lp(text[a_end:s], self.vocab)
        alone = between.dest.empty or between.dest == between.obj  # (a fragment: either)
        if named is None or between.obj.empty or not alone:
            return text
        said = text[s:e].lower()
        ends = [said.rfind(p) for p in m.pointers if said.endswith(p)]
        if not ends:
            return text
        out = text[: s + max(ends)] + named + text[e:]
        whole = self._lp(out, self.vocab).obj
        if len(whole.named) > 1 and whole.near is not None:
            return text  # read as one phrase of both kinds, told by one of them: no gain
        return out

    def _without_echoed_absence(self, text: str) -> str:
        """An echo of the robot's complaint said before the answer is no request: what follows
        it is. Typed with punctuation the clauses are cut at it ("hm, no yellow one. the white
        basket then": a first clause that only denies what the robot just said the table
        lacks); typed by speech-to-text with none, at the end of the phrase the utterance opens
        with ("no yellow net hmm the blue one then"). A denial of anything else stays ("not the
        blue one. the rest", "not the red one …")."""
        if PUNCTUATION.search(text):
            text = self._echo_at_pause(text)  # (what follows may be run on with no pause)
        if PUNCTUATION.search(text) or not markers(self.language.code).spaced:
            return text
        return self._echo_at_phrase_end(text)

    def _echo_cuts(self, text: str) -> Iterator[tuple[str, str, Parse]]:
        """Where an opening echo may end, first to last: each clause break typed (``_ECHO_END``)
        or, with no punctuation at all, each word boundary after the second word; the words
        before the cut (read) and those after it."""
        if PUNCTUATION.search(text):
            cuts = [(c.start(), c.end()) for c in _ECHO_END.finditer(text)]
        else:
            text = " ".join(text.split())
            cuts = [(c.start(), c.end()) for c in re.finditer(" ", text)][1:]
        for start, end in cuts:
            head, rest = text[:start], text[end:].strip()
            yield head, rest, self._lp(head, self.vocab)

    def _echo_at_pause(self, text: str) -> str:
        """ "There is no yellow basket" - "hm, no yellow one. the white basket then": the first
        clause that says anything, when it only denies what the complaint was about (every
        attribute it says is one the complaint named), echoes it."""
        pending = self._pending
        if pending is None or self._last_act != "mismatch":
            return text
        first = next(
            (
                (rest, said)
                for _, rest, said in self._echo_cuts(text)
                if said.exclude is not None or not (said.obj.empty and said.dest.empty)
            ),
            None,
        )  # the first clause that says anything ("hm, no yellow one": the filler says nothing)
        if first is None:
            return text
        rest, said = first
        denied = said.exclude
        if denied is None or not said.obj.empty or not said.dest.empty or not rest:
            return text
        if denied.location is not None or denied.row is not None or denied.near is not None:
            return text
        if not self._echoes_complaint(denied) or not has_content(self._lp(rest, self.vocab)):
            return text
        return rest

    def _echoes_complaint(self, denied: Mention) -> bool:
        """Every attribute ``denied`` says is one the robot's last complaint named ("no
        yellow one" after "There is no yellow basket")."""
        pending = self._pending
        if pending is None or self._last_act != "mismatch":
            return False
        d = pending.desire
        complained = d.dest if all(about_destination(s) for s in self._asked) else d.obj
        return _says_of(denied, complained)

    def _without_echo(self, text: str) -> str:
        """ "no plums? fine, a lemon then", "没有红的？那就拿绿的": a question that echoes the
        robot's words and is followed by more is no request: what follows is. A request put as
        a question ("could you put the soap in the far box? the one at the back") is no echo:
        what follows it adds to it."""
        text = self._restated(text)
        text = self._without_mused(text)
        for mark in ("?", "？"):
            head, sep, rest = text.partition(mark)
            if not sep or not rest.strip(" ,，.。!！"):
                continue
            said = self._lp(head + mark, self.vocab)
            after = self._lp(rest, self.vocab)
            if said.sort_cue and not said.obj.empty and said.affirm is None:
                continue
            # "three? two then", "both? just the one then": the number echoed, then the one meant
            # (also as one thing pointed at, "both? then that one")
            one = after.plural is False and not has_content(after)
            recount = (
                said.qty is not None
                and (after.qty is not None or one)
                and not has_content(replace(said, qty=None))
            )
            # ("is there no green one? then it must be the blue tape": a question that only
            # asks again what the robot just said the table lacks asks nothing new)
            denied = said.exclude
            again = said.obj.empty and denied is not None and self._echoes_complaint(denied)
            again = again and denied is not None and denied.location is None
            asks = said.interrogative is not None and not again
            if not asks and (recount or not (after.obj.empty and after.dest.empty)):
                if _asks_what_it_is(said, after):
                    return text  # "do you have a rattle? put it in the basket": the rattle
                return rest.strip(" ,，")
        return text

    def _without_mused(self, text: str) -> str:
        """ "Oh, um, which box... the box at the front, please", "哪个托盘……前面那个": asked, a
        user who says the robot's question over to themselves, trailing off, and then answers
        it means the answer. The words before the pause ask with a question word about the
        very thing the robot asked about (each attribute they say is the pending desire's), and
        what follows says something and asks nothing."""
        pending = self._pending
        brk = _TRAIL.search(text)
        if pending is None or self._last_act not in ("ask", "mismatch") or brk is None:
            return text
        head, rest = text[: brk.start()], text[brk.end() :].strip(" ,，")
        said, after = self._lp(head, self.vocab), self._lp(rest, self.vocab)
        if said.interrogative is None or said.sort_cue or after.interrogative is not None:
            return text
        echoed = [m for m in (said.obj, said.dest) if not m.empty]
        asked = (pending.desire.obj, pending.desire.dest)
        if not echoed or not all(any(_says_of(m, a) for a in asked) for m in echoed):
            return text
        return rest if has_content(after) else text

    def _count_concluded(self, text: str) -> str:
        """ "哦，有一个已经在篮子里了，那就三个", "桌上就两包，那两包", "there's only one, so one":
        asked how many, a user who reasons aloud about the numbers says the count meant last,
        as a clause that is a bare count ("leave one for the display" is more than a count).
        Every clause before it says a count too (what is there, what was miscounted) or
        nothing of the scene; a clause that names something else (a colour, where it goes)
        keeps the whole answer."""
        if "Obj_qty" not in self._asked:
            return text
        clauses = [c for c in _CLAUSE_BREAK.split(text) if c.strip()]
        if len(clauses) < 2:
            return text
        last = self._lp(clauses[-1].strip(), self.vocab)
        bare = last.obj.empty and last.dest.empty and not (last.sort_cue or last.unknown)
        if last.qty is None or not bare or last.interrogative is not None:
            return text
        for clause in clauses[:-1]:
            said = self._lp(clause.strip(), self.vocab)
            if said.qty is None and has_content(said):
                return text
        return clauses[-1].strip()

    def _choice_concluded(self, text: str) -> str:
        """ "hmm, two only; then the one on the left side", "four wheels, no middle, fair
        enough. the second from the right": asked which of several things, a user who first
        says back how many there are (the number the robot found) picks in the clause that
        ends the answer. That count is the robot's own, said back, not a number wanted; every
        clause before the pick says it or nothing of the scene ("no middle", "fair enough")."""
        s = self.state
        asked = self._asked
        if not isinstance(s, Discussing) or not asked or "Obj_qty" in asked:
            return text
        if any(about_destination(slot) for slot in asked):
            return text
        clauses = [c for c in _CLAUSE_BREAK.split(text) if c.strip()]
        if len(clauses) < 2:
            return text
        last = self._lp(clauses[-1].strip(), self.vocab)
        picks = not last.obj.empty and (last.dest.empty or last.dest == last.obj)
        if not picks or last.qty is not None or last.interrogative is not None or last.unknown:
            return text
        found = s.offered or assess_sort(self.belief, s.pending.desire).fitting
        names = {t.name for t in found}
        counted = False
        for clause in clauses[:-1]:
            said = self._lp(clause.strip(), self.vocab)
            of_them = said.obj.empty or (
                said.obj == Mention(name=said.obj.name, names=said.obj.names, word=said.obj.word)
                and said.obj.names <= names
            )
            if said.qty == len(found) and of_them and (said.dest.empty or said.dest == said.obj):
                counted = True
            elif has_content(said):
                return text
        return clauses[-1].strip() if counted else text

    def _restated(self, text: str) -> str:
        """ "Car in the blue bucket! no sweetie, ... the small red car in the blue bucket.": a
        sentence that opens with an editing term and denies ("no", "no wait", "sorry, I mean")
        and says a whole request again (a thing by its name and where it goes) replaces the
        request said in the sentence before it (a parent restating a child's words). A
        question before it is kept (what follows may answer it)."""
        m = markers(self.language.code)
        if not m.spaced or not m.repair:
            return text
        ends = [e.end() for e in SENTENCE_BREAK.finditer(text)]
        for cut in ends:
            head, rest = text[:cut], text[cut:].strip()
            if not rest or not m.opens_with(rest, m.repair):
                continue
            before, after = self._lp(head, self.vocab), self._lp(rest, self.vocab)
            if before.obj.empty or before.interrogative is not None or "?" in head[-2:]:
                continue
            denies = after.affirm is False or after.correction
            named = bool(after.obj.name or after.obj.names) and not after.dest.empty
            if denies and named and after.interrogative is None:
                return rest
        return text

    def _echo_at_phrase_end(self, text: str) -> str:
        """ "no yellow net hmm the blue one then", "no red mushroom then the white one": the
        echo typed with no punctuation is a phrase the utterance opens with a denying
        determiner ("no yellow net"), that asks for nothing and ends on its noun; when the
        words after it ask for an object, they are the request. The shortest such opening is
        the echo. (With punctuation the commas tell the clauses apart: "not the big roll, the
        small one" is a contrast, read by the language.)"""
        for head, rest, said in self._echo_cuts(text):
            if said.exclude is None or has_content(said) or said.interrogative is not None:
                continue
            tokens = self.language.analyse(head).tokens
            if not tokens or tokens[0].pos != "DET":
                return text  # "not the red one ...": a contrast, no echo of the complaint
            if tokens[-1].pos not in ("NOUN", "PRON"):
                # "no green oh right the white one then": the complaint's colour alone, when
                # a phrase of its own follows (not "no yellow" of "no yellow net")
                after = self._lp(rest, self.vocab)
                nxt = self.language.analyse(rest).tokens[:1]
                alone = not nxt or nxt[0].pos not in ("NOUN", "PRON")
                if alone and not after.obj.empty and self._echoes_complaint(said.exclude):
                    return rest
                continue  # "no yellow" of "no yellow net": the phrase goes on
            after = self._lp(rest, self.vocab)
            if not after.obj.empty and after.exclude is None:
                return rest
            return text
        return text

    def _self_repaired(self, text: str, m: Markers) -> str:
        """A self-repair inside the utterance (issue 9 §1, corrections replace): what the user
        broke off is withdrawn and the repair said in its place.

        - A repair that is a clause of its own (a question or a verb: "how many baskets— no,
          sorry, how many plums are there?", "put the fig— sorry, move the pear") restarts
          the sentence: from where its first word was said before ("how many"), else from
          the start of the sentence.
        - After a ``narrow`` word ("the pear and the fig... no, no, just the fig", "a green
          plum and— well, just a green one") the list being said is withdrawn: its "and" and
          what followed it go, and the repair restates the phrase before them (the language
          layer folds a phrase said after an editing term into the one before it).

        Other repairs (of one phrase: "the bucket— er, the basket") are the language layer's."""
        text = self._restarted(text, m)
        for _ in range(len(text)):
            for point in repair_points(text, m):
                head, rest = text[: point.cut], text[point.at :]
                begun = max((b.end() for b in _SENTENCE_END.finditer(head)), default=0)
                withdrawn = head[begun:]
                if not self._says_something(withdrawn):
                    continue  # "ok, no, where is the pear?": nothing to withdraw
                if point.narrow:
                    ands = m.find(withdrawn, m.ands)
                    if ands:
                        keep = text[: begun + ands[-1][0]].rstrip(" ,")
                        term = point.term or m.repair_said
                        text = f"{keep}, {term}, {rest}"
                        break
                if self._opens_clause(rest, m):
                    first = rest.split()[0].lower()
                    again = [w.start() for w in re.finditer(r"\S+", withdrawn.lower())
                             if w.group().strip(",.!?") == first]  # fmt: skip
                    text = text[: begun + (again[-1] if again else 0)] + rest
                    break
            else:
                return text
        return text

    def _restarted(self, text: str, m: Markers) -> str:
        """ "put the brown basket um put the lemon in the brown basket" -> "put the lemon in
        the brown basket": dictated with no punctuation, an editing term ("um", "sorry", "I
        mean") followed by a clause that opens with the verb said before it restarts the
        sentence from where that verb was first said."""
        if not m.spaced or PUNCTUATION.search(text):
            return text
        low = text.lower()
        for word in re.finditer(r"\S+", low):
            if word.start() == 0:
                continue
            term = next((t for t in m.repair if low.startswith(t, word.start())), None)
            end = word.start() + len(term) if term else -1
            if term is None or re.match(r"[\w']", low[end : end + 1]):
                continue
            rest = text[end:].strip()
            first = rest.split()[0].lower() if rest else ""
            said = [
                w.start() for w in re.finditer(r"\S+", low[: word.start()]) if w.group() == first
            ]
            if said and self._opens_clause(rest, m) and self._says_something(text[: word.start()]):
                return text[: said[-1]] + rest
        return text

    def _says_something(self, text: str) -> bool:
        """Some word of ``text`` names or asks (not only "ok", "yes", "hm")."""
        tokens = self.language.analyse(text).tokens
        return any(t.pos in ("NOUN", "VERB", "ADJ", "NUM", "PRON") for t in tokens)

    def _opens_clause(self, text: str, m: Markers) -> bool:
        """``text`` is a clause of its own: a question, or it starts with a verb, and it names
        what it is about ("the plantain, um, put it in the basket" goes on with what was said:
        "it" is the plantain; so is "the bowl" in "the bowl, um, put the plum into it")."""
        said = self._lp(text, self.vocab)
        if said.obj.empty and said.ask_location is None:
            return False
        if said.sort_cue and said.dest.empty and m.says(text, m.pointed_goal):
            return False
        tokens = self.language.analyse(text).tokens
        if tokens and tokens[0].pos == "VERB":
            return True
        return said.interrogative is not None and not said.sort_cue

    def _self_asked(self, text: str, m: Markers) -> tuple[Parse | None, str] | None:
        """ "Where should the white mask go... the red box? yes, put it there", "where do I
        want it? the box", 白口罩放哪儿？红盒子: the user asks where something goes and
        answers it in the same breath - no question to the robot. Returns the request the
        question makes (its objects, no destination yet; None when it names none: "where do I
        want it?" is about the objects under discussion) and the answer; None when the
        utterance is no such question (nothing that says where follows it, or it asks where
        something is or was put)."""
        found = m.find(text, m.where_goes)
        cut = _QUESTION_END.search(text, found[0][1]) if found else None
        if cut is None:
            return None
        head, rest = text[: cut.start()], text[cut.end() :].strip(" ,，.。")
        if not rest or m.says(head, m.where_did_you_put):
            return None
        said, after = self._lp(head, self.vocab), self._lp(rest, self.vocab)
        if said.interrogative != "where" or after.interrogative is not None:
            return None
        names = after.dest.named
        if not (names and names <= self.vocab.containers) and not after.dest.placed:
            return None  # the answer names no container, nor a place to put it
        if said.obj.empty or said.obj.named & self.vocab.containers:
            return None, rest
        request = replace(said, interrogative=None, sort_cue=True, dest=Mention())
        return request, rest

    def _if_absent(self, text: str, m: Markers) -> str | Reply:
        """ "If there are no pears, the apple will do", "take a lemon if you have no limes",
        如果没有梨，就拿苹果: the condition is checked against the table. When nothing it
        names is there, what it governs is the request; otherwise the text stays as it is
        (the robot says what is there, and does nothing)."""
        found = m.matches(text, m.if_absent)
        if not found:
            return text
        start, end, _ = found[0]
        rest = text[end:]
        cut = _CONDITION_END.search(rest)
        if cut is not None:
            named, main = rest[: cut.start()], text[:start] + rest[cut.end() :]
        elif start > 0:
            named, main = rest, text[:start]  # the request first: "…, if you have no limes"
        else:
            return text
        said = self._lp(named, self.vocab)
        spec = said.obj if not said.obj.empty else said.dest
        if spec.empty or not main.strip(" ,，.。"):
            return text
        pool = self.belief.on_platform()
        if spec.name in self.vocab.containers:
            pool = self.belief.containers
        there = sum_expobj(pool, without_location(spec), self.belief.things)
        if there:  # the condition does not hold: nothing it governs is done
            seen = self.book.say(
                "condition_false", be=self.render.be_list(there), seen=self.render.things(there)
            )
            return Reply(seen, "ask", ("interrogative", "Obj_name"))
        return main.strip(" ,，")

    def _parse(self, text: str, m: Markers) -> Parse:
        """The language layer's parse, with an exclusion read apart ("except the big one") and
        the objects said as what is left ("the others", "all but two") resolved."""
        return self._kept_back(self._rest_resolved(self._parse_said(text, m), text, m))

    def _parse_said(self, text: str, m: Markers) -> Parse:
        """The language layer's parse, with an exclusion read apart ("except the big one")."""
        ex = self._exclusion(text, m)
        if ex is None:
            return self._strict_containers(self._placed_or_beside(self._lp(text, self.vocab)))
        main = self._strict_containers(self._placed_or_beside(self._lp(ex.main, self.vocab)))
        counted = self._all_but(main, self._lp(ex.excluded, self.vocab))
        if counted is not None:
            return counted
        specs = [self._left_out(part, main, text, m) for part in _each_left_out(ex.excluded, m)]
        if len(specs) > 1 and all(not s.empty for s in specs):
            # "except the kneepad and the puck", "but the yellow and blue ones": each one
            first, *more = specs
            spec = replace(first, besides=tuple(more))
        else:
            spec = self._left_out(ex.excluded, main, text, m)
        if spec.empty:
            return replace(main, unknown=(*main.unknown, ex.excluded))
        parts = (replace(spec, besides=()), *spec.besides)  # (剪刀跟针插都不要动: each)
        rest = main.obj.named - frozenset().union(*(part.named for part in parts))
        whole = all(self._whole_kind(part, main.obj, ex.main) for part in parts)
        if not exclusion_markers(text, m) and whole and rest:
            # 把花瓶和杯子都放进盒子，花瓶不要了: a kind the request named, taken back, is no
            # "all but the vases"; of a request that named only other kinds (把杯子放进盒子，
            # 花瓶不要了) it leaves out nothing, and the number stays what was said
            if rest == main.obj.named:
                return main
            name = main.obj.name if main.obj.name in rest else min(rest)
            obj = replace(main.obj, name=name, names=frozenset(rest), word=None)
            return replace(main, obj=obj)
        containers = bool(spec.names) and spec.names <= self.vocab.containers
        if main.qty is None and spec.name not in self.vocab.containers and not containers:
            main = replace(main, qty="all")  # "everything but the red ones" (not "anywhere
            # but the left basket": that leaves out a destination)
        return replace(main, exclude=spec)

    def _all_but(self, main: Parse, left_out: Parse) -> Parse | None:
        """ "Toggles, all but one, into the bowl", "all the kazoos except two", and "all but
        one" as the answer to how many: a bare number left out of all of a kind is the number
        kept back (``Parse.keep``, read as a count by ``_kept_back``). None when the left-out
        part says more than a number, or a number of its own was said."""
        n = left_out.qty
        if not isinstance(n, int) or not (left_out.obj.empty and left_out.dest.empty):
            return None
        if not all(t.pos == "NUM" for t in left_out.sentence.tokens):
            return None  # ("碗里那只不算": that one in the bowl, a thing, not a number)
        return replace(main, keep=n) if main.qty in (None, "all") else None

    def _whole_kind(self, spec: Mention, said: Mention, main: str) -> bool:
        """``spec`` is a kind of thing and nothing else (花瓶), said of a request that names
        kinds of its own, not a category ("the fruit", 东西) that an exclusion narrows."""
        if not spec.named or replace(spec, word=None) != Mention(name=spec.name, names=spec.names):
            return False
        if not said.named or spec.named >= said.named:
            return False
        lang = self.language.code
        words = {t.lemma for t in self.language.analyse(main).tokens}
        return not any(self.lexicon.lookup(w, lang, "categories") for w in words)

    def _left_out(self, excluded: str, main: Parse, text: str, m: Markers) -> Mention:
        """What one excluded phrase leaves out (empty when it says nothing): a phrase with no
        name is of the destination's kind where it can only be about a container."""
        left_out = self._lp(excluded, self.vocab)
        spec = left_out.obj if not left_out.obj.empty else left_out.dest
        if spec.empty:
            return spec
        lies_in = self._lies_in(excluded, left_out, main, m)
        if lies_in is not None:  # ("not the one in the basket": one of the main kind)
            obj = (
                left_out.obj
                if left_out.obj.named
                else replace(left_out.obj, name=main.obj.name, names=main.obj.names)
            )
            return replace(obj, within=lies_in)
        asked_dest = bool(self._asked) and all(about_destination(s) for s in self._asked)
        dest = main.dest
        anywhere = dest.name is None and bool(dest.names) and dest.names <= self.vocab.containers
        nameless = not (spec.name or spec.names)
        if nameless and (anywhere or (asked_dest and main.obj.empty)):
            # 放哪儿都行，除了左边的 / "where?" - 除了左边的都行, "anywhere but the left one":
            # one of the containers
            spec = replace(spec, name=dest.name, names=dest.names or self.vocab.containers)
        elif nameless and _last_said(text, excluded, main, m) == "dest":
            # "into any basket except the green one": the one is a basket, when it leaves some
            # of those baskets out and some in ("all the plums in the box except the one on
            # the far right", with one box, is about the plums)
            as_dest = replace(spec, name=main.dest.name, names=main.dest.names)
            named = main.dest.named
            peers = tuple(c for c in self.belief.containers if c.name in named)
            kept = excluding(peers, as_dest, self.belief.things)
            if 0 < len(kept) < len(peers):
                spec = as_dest
        return spec

    def _lies_in(self, excluded: str, left_out: Parse, main: Parse, m: Markers) -> Mention | None:
        """The container an excluded thing is said with ("not the crumpet in the basket", "not
        the one in the basket") when such a thing lies in such a container: where it lies,
        not where anything goes. With nothing of the kind in it ("everything except the
        banana in the basket") the container stays the destination."""
        obj, dest = left_out.obj, left_out.dest
        if dest.empty or dest == obj or not dest.named <= self.vocab.containers:
            return None
        tokens = self.language.analyse(excluded).tokens
        said = [k for k, t in enumerate(tokens) if t.lemma in self.vocab.containers]
        if len(said) != 1:
            return None  # ("the one in the basket, into the tray": where it goes too)
        k = said[0] - 1
        while k >= 0 and tokens[k].pos in ("DET", "ADJ", "NUM"):
            k -= 1  # ("in the left basket")
        if k < 0 or tokens[k].text.lower() not in m.held_in:
            return None  # ("but one into the bowl": where they go)
        if any(t.pos == "VERB" for t in tokens[:k]):
            return None  # ("except the orange one goes on the tray")
        kind = obj.named or main.obj.named
        if not kind or kind & self.vocab.containers:
            return None
        holders = sum_expobj(self.belief.containers, without_location(dest), self.belief.things)
        inside = tuple(t for c in holders for t in self.belief.inside(c.id))
        # (such a one lies there: "apart from the blue one in the bucket", with only a green
        # one in it, says where the others go)
        said_of = obj if obj.named else replace(obj, name=min(kind), names=kind)
        return dest if sum_expobj(inside, without_location(said_of), self.belief.things) else None

    def _puts(self, said: str) -> bool:
        """``said`` sorts a thing to a place (放去右边的盒子给她留着): a marker after it says
        what the thing is put there for, it leaves nothing out."""
        parse = self._lp(said, self.vocab)
        return parse.sort_cue and not parse.dest.empty

    def _exclusion(self, text: str, m: Markers) -> Exclusion | None:
        """The reading of an exclusion whose left-out part is one phrase with no destination
        and whose main part keeps the destination, the longest such first."""
        if not exclusion_markers(text, m):
            # 中间那个不要: what is left out is said before the marker (or nothing is)
            ex = split_exclusion(text, m) if m.says(text, m.except_after) else None
            return None if ex is None or self._puts(ex.excluded) else ex
        text = self._without_restated(text, m)
        verbs = frozenset(
            t.text.lower() for t in self.language.analyse(text).tokens if t.pos == "VERB"
        )
        start = exclusion_markers(text, m)[0][0]
        before = self._lp(text[:start], self.vocab) if m.spaced and start else None
        # (a row said as the objects, "the back row, except the spatula", names several, as
        # a word for several kinds does, "green stuff, not the big dinosaur")
        several = (
            before is not None
            and not before.obj.empty
            and (
                before.plural is True
                or (before.obj.row is not None and not before.obj.named)
                or len(before.obj.named) > 1
            )
        )
        # ("I'm all right, thank you — but how many paint pots are there?": a question after
        # the marker leaves nothing out, it is what the user asks)
        readings = [
            ex
            for ex in exclusion_readings(text, m, verbs, several)
            if self._lp(ex.excluded, self.vocab).interrogative is None
        ]
        said: list[Exclusion] = []
        for ex in readings:
            main, left_out = self._lp(ex.main, self.vocab), self._lp(ex.excluded, self.vocab)
            if self._lies_in(ex.excluded, left_out, main, m) is not None:
                return ex  # "the madeleines, not the one in the basket": where it lies
            no_dest = left_out.dest.empty or left_out.dest == left_out.obj
            if no_dest and not left_out.obj.empty and not main.dest.empty:
                return ex
            if no_dest and not left_out.obj.empty:
                said.append(ex)
        # no destination said: the longest left-out part that says something ("the dates
        # except the one on the left" leaves out the left one, not "the one" of the left dates)
        return said[0] if said else readings[-1] if readings else None

    def _without_restated(self, text: str, m: Markers) -> str:
        """``text`` without a clause that leaves out again what its exclusion left out (除了黑色
        的以外，螺帽都放到桶里，黑色的先留着: the black ones, said twice; 黑的那粒我留着自己钉,
        with what for); a clause that leaves out something else stays."""
        again = left_out_after(text, m, kept_for=True)
        first = split_exclusion(again.main, m) if again is not None else None
        if again is None or first is None or not exclusion_markers(again.main, m):
            return text
        said, restated = (
            self._lp(first.excluded, self.vocab).obj,
            self._lp(again.excluded, self.vocab).obj,
        )
        if restated.empty or not restated.named <= (said.named or restated.named):
            return text
        attributes = ("color", "size", "location", "rank", "row")
        if any(getattr(restated, a) not in (None, getattr(said, a)) for a in attributes):
            return text
        return again.main

    def _placed_or_beside(self, parse: Parse) -> Parse:
        """A side said of a kind right before a demonstrative (苹果左边那个, 修正液右手边那个) is
        where the one stands to that thing where one such thing is on the table, and its
        place among them where several are (the left apple)."""
        obj = own_place_or_landmark(parse.obj, self.belief.things)
        return parse if obj is parse.obj else replace(parse, obj=obj)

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
        targets = m.named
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


#: A pause the speaker trails off at ("which box... the box at the front", "哪个……前面那个").
_TRAIL = re.compile(r"\.{3}|\u2026+")


#: The place among its kind a side of a landmark is read as (左边: left_of -> left).
_OWN_PLACE: dict[Relation, Location] = {
    "left_of": "left",
    "right_of": "right",
    "front_of": "front",
    "behind": "back",
}


def own_place_or_landmark(spec: Mention, things: tuple[Thing, ...]) -> Mention:
    """``spec`` with a landmark that may be its own place (``Landmark.own_place``) decided:
    a landmark where its words pick out one thing on the table or none (a missing one is said
    back), the place among the things they pick where they pick several."""
    near = spec.near
    if near is None or not near.own_place:
        return spec
    anchors, _ = landmark_things(things, near)
    if len(anchors) <= 1 or near.relation not in _OWN_PLACE:
        return replace(spec, near=replace(near, own_place=False))
    what = near.what
    return replace(
        spec,
        name=what.name,
        names=what.names,
        word=what.word,
        color=spec.color or what.color,
        size=spec.size or what.size,
        unknown_name=spec.unknown_name or what.unknown_name,
        location=_OWN_PLACE[near.relation],
        near=None,
    )


def _says_of(said: Mention, of: Mention) -> bool:
    """Every attribute ``said`` tells (name, colour, size) is the one ``of`` has, and it tells
    one."""
    told = [(a, b) for a, b in ((said.name, of.name), (said.color, of.color),
            (said.size, of.size)) if a is not None]  # fmt: skip
    return bool(told) and all(a == b for a, b in told)


def _asks_what_it_is(question: Parse, request: Parse) -> bool:
    """ "Any croissants left out? put the leftmost one in the basket", "do you have a rattle?
    put it in the right basket": a question whether the table has a thing, then a request
    whose object names no thing ("it", "the leftmost one"): that object is the thing asked
    about, so the question is read with the request. A question that denies ("no plums?")
    echoes the robot's complaint: what follows it is another thing."""
    asked, obj = question.obj, request.obj
    names_thing = bool(asked.named or asked.unknown_name)
    names_none = not (obj.named or obj.unknown_name or obj.word)
    denies = question.exclude is not None or question.affirm is not None
    return names_thing and names_none and not denies and not question.sort_cue


def _each_left_out(excluded: str, m: Markers) -> list[str]:
    """The phrases an "and" joins in what an exclusion leaves out ("the kneepad and the
    puck"), or the one phrase."""
    parts, at = [], 0
    for s, e in m.find(excluded, m.ands):
        parts.append(excluded[at:s])
        at = e
    parts.append(excluded[at:])
    said = [p.strip(" ,，") for p in parts]
    return said if all(said) else [excluded]


def _last_said(text: str, excluded: str, main: Parse, markers: Markers) -> str | None:
    """Which of the main part's phrases was named last before the excluded one ("obj" or
    "dest"): a nameless excluded phrase ("the green one") is one of those. The marker is no
    part of what is between them (", not the back one": its comma is no clause break)."""
    before = text.lower()[: max(text.lower().find(excluded.lower()), 0)]
    marks = [s for s, _ in exclusion_markers(before, markers)]
    if marks and before[marks[-1]] in ",，":
        before = before[: marks[-1]]
    at = {
        role: before.rfind(m.word.lower())
        for role, m in (("obj", main.obj), ("dest", main.dest))
        if m.word
    }
    found = {role: i for role, i in at.items() if i >= 0}
    if not found:
        return None
    last = max(found, key=lambda r: found[r])
    m = main.obj if last == "obj" else main.dest
    between = before[found[last] + len(m.word or "") :]
    # only right before the marker ("any basket except the green one"); after a clause break
    # (把红苹果都放进盒子，但是不要最右边那个) the one left out is of the objects
    return last if not _CLAUSE_BREAK.search(between) and len(between.split()) <= 2 else None


#: Where a question the user answers at once ends ("where should it go... the box?"):
#: a question mark, a trailing pause, a comma
_QUESTION_END = re.compile(r"[?？]|\.\.\.+|…|[,，;；]")
#: Where an echoed clause ends (a sentence's end, a comma).
_ECHO_END = re.compile(r"[.!;,]\s*")
#: The first pause of an utterance (a dash, a comma, a colon, a sentence's end).
_FIRST_PAUSE = re.compile(r"\s*(?:\u2014|\u2013|--+|\s-\s|[,:;.!])\s*")
_SENTENCE_END = re.compile(r"[.!?;。！？；](?!\.)\s*")
_CLAUSE_BREAK = re.compile(r"[,，;；。.!！?？]")
#: Where a condition's phrase ends: a clause break or "then" (如果没有梨，就…)
_CONDITION_END = re.compile(r"[,，;；。.!！]|\bthen\b")
