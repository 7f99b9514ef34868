"""What polite, talkative users wrap a request in (issue 9 §1, heldout28: older users who
hedge, give reasons and ask before they ask): none of it is part of the request.

- A courtesy condition ("if it isn't too much bother", "if I may ask", "if you'd be so good"):
  a clause opened by a ``hedge`` marker that names nothing of the scene. A condition that
  does ("if it's red, …") stays, and is said back as before.
- A remark beside the request ("My son is mending the garden gate, so …", "It's for the
  drainpipe.", "The lid's gone dry."): a statement with a subject of its own, no sorting word,
  no question and nothing of the scene, or one that says what is done as a rule ("It always
  goes in a basket."). Its words are not taken for things the user wants.
- A question before the request that points back at what it asked about ("Do you see the
  pink tape? Could you put it in the bin on the left?"): the request is what the user wants,
  and the question's things are its object.
"""

from __future__ import annotations

import re
from dataclasses import replace

from sortbot.dialogue.core import SessionCore
from sortbot.dialogue.discourse import DASH, Markers
from sortbot.language.base import Parse, Token
from sortbot.reasoning.slots import about_destination

#: Where a sentence ends (kept with the sentence before it).
_SENTENCE_END = re.compile(r"(?<=[.!?;。！？；])\s*")
#: The marks that end a sentence.
_ENDS = ".!?;。！？；"
#: Where a clause ends after a hedge: a pause or the end of a sentence.
_CLAUSE_END = re.compile(r"\s*(?:\u2014|\u2013|--+|\s-\s|[,，;；.。!！?？])")
#: A pause left over where an aside was cut out ("X — , Y", "X , .").
_DANGLING = re.compile(r"\s*[,，\u2014\u2013]\s*([,，.。!！?？\u2014\u2013])")
#: A question's end.
_QUESTION_END = re.compile(r"[?？]")
#: A clause with the pause or the sentence end that closes it.
_CLAUSE = re.compile(r"[^,;.!?\u2026]+[,;.!?\u2026\s]*")


class Asides(SessionCore):
    """Reading the courtesy, remarks and lead-in questions out of an utterance."""

    def _without_hedges(self, text: str, m: Markers) -> str:
        """ "If it isn't too much bother, I'd like all the screws in the left bin" -> "I'd
        like all the screws in the left bin": a courtesy condition is no condition."""
        longer = [(s, e) for s, e in m.find(text, m.unhandled) if text[s:e].lower() not in m.hedges]
        for s, e in reversed(m.find(text, m.hedges)):
            if any(ls <= s and e <= le for ls, le in longer):
                continue  # "only if it fits": a condition however little it names
            brk = _CLAUSE_END.search(text, e)
            end = brk.start() if brk else len(text)
            said = self._lp(text[e:end].strip(" ,，"), self.vocab)
            if said.sort_cue and said.affirm is None and m.opens_with(text[e:end], m.addressee):
                # "I'd be grateful if you'd put the red tape …": the condition is the request
                framed = self._lp(text[:s], self.vocab)
                if not (framed.sort_cue or self._of_scene(framed)):
                    text = text[e:].lstrip()
                    continue
                if self._of_scene(said):
                    continue
                # ("Purple pansies, please, if you've a moment to spare": the request is said
                # before it, and the condition names nothing of it: a courtesy)
            if self._of_scene(said) or not text[e:end].strip():
                continue
            head, tail = text[:s].rstrip(), text[end:]
            if not head:  # (the clause opened the utterance: its pause goes too)
                tail = tail.lstrip(" ,，;；\u2014\u2013-")
            elif head[-1:] in ",，" and (not tail.strip() or tail.lstrip()[:1] in ".!?。！？"):
                head = head[:-1]  # "…, please, if you would." -> "…, please."
            text = f"{head} {tail.lstrip()}".strip() if m.spaced else head + tail.lstrip()
        return text

    def _of_scene(self, said: Parse) -> bool:
        """``said`` names something of the scene: a thing, a container, a colour, a place, or a
        word that is one of its things' names ("… use the bowl", read as no slot)."""
        return _names_something(said) or any(
            t.lemma in self.vocab.names for t in said.sentence.tokens
        )

    def _without_asides(self, text: str, m: Markers) -> str:
        """ "It's only rice, it isn't heavy. Put the sack in the basket" -> "Put the sack in
        the basket": a remark beside a request is dropped, when something else is said."""
        pieces = self._pieces(text, m)
        if len(pieces) < 2:
            return text
        asides = [p for p in pieces if self._is_aside(p, m)]
        if not asides or len(asides) == len(pieces):
            return text
        rest = text
        for aside in asides:  # (what is kept keeps its own pauses: "the red — no, the pink one")
            rest = _cut(rest, aside)
        rest = _DANGLING.sub(r"\1", re.sub(r"\s+", " ", rest)).strip(" ,，\u2014\u2013-")
        if not m.spaced:
            rest = rest.replace(" ", "")
        joins = m.find(rest, m.aside_joins)
        if joins and joins[0][0] == 0:  # "…, so would you kindly take …": the "so" goes too
            rest = rest[joins[0][1] :].lstrip(" ,，")
        said = self._lp(rest, self.vocab)
        # ("hang on, I'm soldering. second fuse from the right, front bin": a request said
        # without a verb, an object and where it goes, is one too; so is a thing said alone,
        # "The loupe, please, dear. I've finished with it now.": the robot asks where)
        whole = self._is_command(rest, whole=True) or not said.obj.empty
        return rest if said.sort_cue or whole or said.interrogative is not None else text

    def _without_story(self, text: str, m: Markers) -> str:
        """ "I need blue thread for a school uniform. Where are the blue spools?", "The
        grandchildren keep cutting paper with my good scissors, so put the scissors in the
        white box": statements told before a request or a question that says all it needs on
        its own (its object by what it is) are the story
        around it, no part of it: their words (thread, cutting paper) are not what the user
        wants. A request that points back at the story ("… Put it away") keeps it."""
        pieces = self._pieces(text, m) if m.spaced else []
        if len(pieces) < 2:
            return text
        last = pieces[-1]
        joins = m.find(last, m.aside_joins)
        if joins and joins[0][0] == 0:  # "…, so put the scissors …": the "so" goes too
            last = last[joins[0][1] :].lstrip(" ,，")
        if not all(self._is_statement(p, m) for p in pieces[:-1]):
            return text
        if self._says_all(last):
            return last
        return self._told_then_requested(pieces[:-1], last) or text

    def _told_then_requested(self, told: list[str], last: str) -> str | None:
        """ "The middle red button has a chip in it. Pop that one into the right basket" ->
        "The middle red button. Pop that one into the right basket": statements, then a
        request whose object only points back ("that one", "it") at the thing the last
        statement that names one is about; the rest of the story (a chip in it) is no part
        of it. The thing's phrase is the longest run of that statement's words that names
        the same things and nothing else."""
        then = self._lp(last, self.vocab)
        if not then.sort_cue or then.interrogative is not None or not then.obj.empty:
            return None
        for piece in reversed(told):
            about = self._lp(piece, self.vocab).obj
            if about.name or about.names:
                break
        else:
            return None
        words = piece.rstrip(" .!;,").split()
        runs = sorted(
            (words[a:b] for a in range(len(words)) for b in range(a + 1, len(words) + 1)),
            key=len,
            reverse=True,
        )
        for run in runs:
            said = self._lp(" ".join(run), self.vocab)
            plain = said.interrogative is None and not said.sort_cue and said.dest.empty
            if plain and said.obj == about:
                return f"{' '.join(run).rstrip(' ,')}. {last}"
        return None

    def _says_all(self, piece: str) -> bool:
        """``piece`` is a request that says its object by what it is ("put the scissors
        away", "so blue spools into the bin") or a question about what it names."""
        said = self._lp(piece, self.vocab)
        if said.interrogative is not None:
            return not said.obj.empty or said.ask_location is not None
        return self._is_command(piece) and not said.obj.empty and said.affirm is None

    def _is_statement(self, piece: str, m: Markers) -> bool:
        """``piece`` states something: a verb after a subject of its own (not the robot), no
        question, no answer, denied or not ("I don't know where anything is"). Said of someone else ("my grandson dropped something in the
        bowl") it is never a request; said of the speaker ("I need blue thread") it is one
        only when it says what and where ("I'd like the red ones in the box")."""
        if _QUESTION_END.search(piece):
            return False
        said = self._lp(piece, self.vocab)
        if said.correction or said.affirm is True:
            return False  # ("sorry, I mean the big one", "yes, I'd like that": answers)
        tokens = said.sentence.tokens
        verb = next((k for k, t in enumerate(tokens) if t.pos == "VERB"), None)
        if verb is None or verb == 0:
            return False
        subject = tokens[:verb]
        if any(t.text.lower() in m.addressee for t in subject):
            return False
        if said.interrogative is not None:
            # ("so now I don't know where anything is": a question word after the subject
            # and its verb asks nothing; "where are they" opens with it)
            opening = self._lp(" ".join(t.text for t in subject), self.vocab)
            if opening.interrogative is not None:
                return False
        if any(t.pos == "NOUN" for t in subject):
            return True
        return not self._is_command(piece, whole=True)

    def _pieces(self, text: str, m: Markers) -> list[str]:
        """The sentences of ``text``, the parts a dash sets off in them ("The yellow flapjack,
        please — I've been eyeing it since breakfast"), and the clauses a join or the speaker
        as subject starts after a pause ("…, so could you …", "…, dear, I've finished")."""
        out: list[str] = []
        for sentence in (p for s in _SENTENCE_END.split(text) for p in DASH.split(s)):
            at = 0
            opens = m.find(sentence, m.aside_joins) + m.find(sentence, m.aside_subjects)
            opens += m.find(sentence, m.own)  # "…, my eyes.", "…, my customer wants …"
            opens += self._commands_after_pauses(sentence, m)  # "…, put the spools in …"
            for s, _ in sorted(set(opens)):
                before = sentence[:s].rstrip()
                if before[-1:] in ",，\u2014\u2013-" and before[at:].strip(" ,，\u2014\u2013-"):
                    out.append(sentence[at:s].strip())
                    at = s
            out.append(sentence[at:].strip())
        return [p for p in out if p]

    def _commands_after_pauses(self, sentence: str, m: Markers) -> list[tuple[int, int]]:
        """Where a command opens after a comma ("The two big spools have my good silk on
        them, put them …"): the clause after it opens with a sorting verb. Not after a
        condition or what is to stay ("If the basket is empty, put …", "the black jar can
        stay, put …"): those are part of the request."""
        out = []
        for pause in re.finditer(r",\s*", sentence):
            before = sentence[: pause.start()]
            if m.find(before, m.unhandled) or m.find(before, m.stays):
                continue
            said = self._lp(sentence[pause.end() :], self.vocab)
            tokens = said.sentence.tokens
            if said.sort_cue and tokens and tokens[0].pos == "VERB":
                out.append((pause.end(), pause.end()))
        return out

    def _is_aside(self, piece: str, m: Markers) -> bool:
        """A statement of something beside the task: a subject of its own (not "you") before
        its verb, no sorting word, no question, and nothing of the scene."""
        said = self._lp(piece, self.vocab)
        if _QUESTION_END.search(piece):
            return False
        tokens = said.sentence.tokens
        if m.says(piece, m.habitual) and tokens and tokens[0].pos in ("PRON", "NOUN", "DET"):
            # "It always goes in a basket.": what is done as a rule, told by a subject of its
            # own (not "always put the red ones left", an instruction)
            return tokens[0].text.lower() not in m.addressee
        if self._only_own(said, m):
            return True  # "Oh, my eyes, my eyes.": the user's own, nothing of the table
        if m.opens_with(piece, m.believed) and not said.sort_cue:
            return True  # "I could have sworn it was silver.": what the user thought before
        if said.sort_cue and self._wanted_by_another(piece, said, m):
            return True  # "…, my customer wants a navy hem.": a want told, not passed on
        if self._of_scene(said):
            return False
        verb = next((k for k, t in enumerate(tokens) if t.pos == "VERB"), None)
        if said.sort_cue:
            # ("My tomatoes won't be needing them", "I don't like to get up", "the sun's in my
            # eyes": a verb like a sorting one, said of something the table lacks or denied of
            # the speaker, with nothing of the scene, tells; "I need them" still asks)
            return verb is not None and verb > 0 and self._tells_of_itself(tokens[:verb], said, m)
        if said.any_choice or verb is None or verb == 0:
            return False
        subject = tokens[:verb]
        # ("you're very patient", "I'm sorry I'm so slow": what someone is, said of them)
        being = tokens[verb].lemma == "be" and all(t.pos == "PRON" for t in subject)
        if any(t.text.lower() in m.addressee for t in subject) and not being:
            return False  # "you can leave it": about the robot
        if any(t.pos == "NOUN" for t in subject):
            return True  # "My knee isn't what it was": its "not" denies nothing of the task
        # ("That's not right.", "sorry, I mean …" answer; "I'm sorry" says what the user is)
        answers = said.affirm is not None or (said.correction and not being)
        return not answers and any(t.pos == "PRON" for t in subject)

    @staticmethod
    def _tells_of_itself(subject: tuple[Token, ...], said: Parse, m: Markers) -> bool:
        """A statement with a subject of its own that no request has: a thing (the scene has
        none of it: "my tomatoes"), or the speaker or another person with the verb denied
        ("I don't like to get up"). Never one about the robot ("you can't …")."""
        if not subject or any(t.text.lower() in m.addressee for t in subject):
            return False
        lacked = {said.obj.unknown_name, said.dest.unknown_name, *said.unknown} - {None}
        if any(t.pos == "NOUN" and t.lemma in lacked for t in subject):
            return True
        denied = any(t.lemma in m.denials for t in said.sentence.tokens[len(subject) :])
        return denied and any(t.pos == "PRON" for t in subject)

    def _wanted_by_another(self, piece: str, said: Parse, m: Markers) -> bool:
        """``piece`` tells what someone of the speaker's wants ("my customer wants a navy
        hem", "our neighbour needs a new lid"): it opens with the speaker's own and a word the
        scene names nothing by, and what is wanted is a thing the table has none of."""
        words = piece.lower().split()
        own = m.opens_with(piece, m.own) and len(words) > 1 and words[1] not in self.vocab.names
        return own and said.obj.unknown_name is not None and not said.obj.names

    def _only_own(self, said: Parse, m: Markers) -> bool:
        """Every noun ``said`` has is one of the speaker's own ("my eyes", "my glasses") of a
        kind the table has none of, and it asks and requests nothing else."""
        tokens = said.sentence.tokens
        nouns = [k for k, t in enumerate(tokens) if t.pos == "NOUN"]
        if not nouns or said.sort_cue or said.interrogative is not None or not said.dest.empty:
            return False
        return all(
            k > 0
            and tokens[k - 1].text.lower() in m.own
            and tokens[k].lemma not in self.vocab.names
            for k in nouns
        )

    def _without_reasons(self, text: str, m: Markers) -> str:
        """ "the right-hand one, the left one's for the ice" -> "the right-hand one", "three?
        oh right, one's already in the other bucket. two then" -> "three? oh right, two then":
        an answer given with a reason. A clause that states something (a subject, then a verb
        of ``reason_verbs``: "the tray's full", "there's only one") beside clauses that answer
        what was asked on their own is no part of the answer; its things (the other bucket,
        the ice) are not what the user wants. A statement the answer needs stays ("the box is
        on the right, that one")."""
        asked = self._asked
        if not m.spaced or not m.reason_verbs:
            return text
        clauses = [c.group() for c in _CLAUSE.finditer(text)]
        if asked:
            kept = [c for c in clauses if not self._states_reason(c, m)]
        else:
            kept = [
                c
                for c in clauses
                if not (self._states_purpose(c, m) or self._echoed(c, "".join(clauses)))
            ]
        if not kept or len(kept) == len(clauses):
            return text
        rest = "".join(kept).strip()
        said = self._lp(rest, self.vocab)
        if not asked:  # a request said with the reason ("…; the left one is for fabric")
            answers = said.sort_cue and not (said.obj.empty or said.dest.empty)
        elif asked[0] == "Obj_qty":
            answers = said.qty is not None
        elif about_destination(asked[0]):
            answers = not (said.dest.empty and said.obj.empty)
        else:
            answers = not said.obj.empty
        return rest if answers else text

    def _states_reason(self, clause: str, m: Markers) -> bool:
        """``clause`` is a statement: no question, a subject that is not the robot, then a
        verb of ``reason_verbs`` ("one's already in the other bucket", "I'm doing three
        things at once")."""
        said = self._lp(clause, self.vocab)
        if _QUESTION_END.search(clause) and (said.interrogative is not None or said.sort_cue):
            # ("oh, the other one's in the basket? just the one then": a statement said with a
            # rise, the user's own surprise, is a reason too; a question asks)
            return False
        tokens = said.sentence.tokens
        verb = next((k for k, t in enumerate(tokens) if t.pos == "VERB"), None)
        if verb is None or verb == 0 or tokens[verb].lemma not in m.reason_verbs:
            return False
        subject = tokens[:verb]
        if any(t.text.lower() in m.addressee for t in subject):
            return False
        if " ".join(t.text.lower() for t in subject) in m.answer_subjects:
            # "the red one, it's at the front": more about the answer itself, unless it says
            # nothing of the scene ("…, it's the light in here")
            return not self._of_scene(self._lp(clause, self.vocab))
        return any(t.pos in ("PRON", "NOUN", "NUM") for t in subject)

    def _echoed(self, clause: str, text: str) -> bool:
        """``clause`` only says again values the rest of ``text`` said ("The red ribbon goes
        in the white box; red and white, …"): its words are all modifiers ("red", "white")
        and joins, each said before of the request's things, a comment on them, no more
        things wanted."""
        words = self._lp(clause, self.vocab).sentence.tokens
        if not words or not all(t.pos in ("ADJ", "CONJ") for t in words):
            return False
        at = text.find(clause)
        rest = text[:at] + " " + text[at + len(clause) :]
        said = {t.lemma for t in self._lp(rest, self.vocab).sentence.tokens}
        values = [t.lemma for t in words if t.pos == "ADJ"]
        return bool(values) and all(v in said for v in values)

    def _states_purpose(self, clause: str, m: Markers) -> bool:
        """``clause`` says what something is for, and that is nothing of the scene ("the left
        one is for fabric", "grey is for funerals", "that's the basket for grey and brown
        threads"): a subject, a verb of ``reason_verbs``, then (after what it is) a ``purposes``
        word and a phrase whose nouns are no names of the table's things. ("The box is for the apples" names
        them: a request said as a rule, it stays.)"""
        if _QUESTION_END.search(clause):
            return False
        tokens = self._lp(clause, self.vocab).sentence.tokens
        verb = next((k for k, t in enumerate(tokens) if t.pos == "VERB"), None)
        if verb is None or verb == 0 or tokens[verb].lemma not in m.reason_verbs:
            return False
        if any(t.text.lower() in m.addressee for t in tokens[:verb]):
            return False
        at = next(
            (k for k in range(verb + 1, len(tokens)) if tokens[k].text.lower() in m.purposes), None
        )
        if at is None:
            return False
        nouns = [t.lemma for t in tokens[at + 1 :] if t.pos == "NOUN"]
        return bool(nouns) and not any(n in self.vocab.names for n in nouns)

    def _asked_then_requested(self, text: str, m: Markers) -> str:
        """ "Do you see the second screw from the right? I'd like that one in the tray" ->
        "the second screw from the right. I'd like that one in the tray": a question about
        things, then a request that names none of its own (it points back at them). Where
        words are spaced: the question's object phrase is the longest end of it that names the
        same things and asks nothing; where they are not, the longest run of its words that
        does ("桌上黄鸭梨有几个？得，全搁右边篮子里": 黄鸭梨, then the request)."""
        q = _QUESTION_END.search(text)
        if q is None or not text[q.end() :].strip():
            return text
        head, rest = text[: q.start()], text[q.end() :].strip()
        asked, then = self._lp(head + text[q.start()], self.vocab), self._lp(rest, self.vocab)
        if asked.sort_cue or asked.obj.empty or not asked.dest.empty:
            return text  # ("Is there a …?" has no question word: the mark says it)
        if not m.spaced and asked.interrogative is None:
            return text  # 红的？桶是蓝的，放左边那个: an echo of the robot's words asks nothing
        if not then.sort_cue or then.interrogative is not None or then.obj.named:
            return text
        if then.affirm is False:
            return text  # "Where is the honey? I can't find it": no request ("Okay, move them" is)
        for phrase in self._asked_phrases(head, m):
            said = self._lp(phrase, self.vocab)
            if said.interrogative is None and not said.sort_cue and said.obj == asked.obj:
                return f"{phrase}. {rest}" if m.spaced else f"{phrase}，{rest}"
        return text

    def _asked_phrases(self, head: str, m: Markers) -> list[str]:
        """The phrases of a question its object may be, longest first: the ends of it where
        words are spaced ("the second screw from the right" of "do you see …"), else every run
        of its words (the question word may come last: 黄鸭梨 of 桌上黄鸭梨有几个)."""
        if m.spaced:
            words = head.split()
            return [" ".join(words[k:]) for k in range(1, len(words))]
        cuts, at = [0], 0
        for token in self.language.analyse(head).tokens:
            found = head.find(token.text, at)
            if found < 0:
                return []
            at = found + len(token.text)
            cuts.append(at)
        runs = [head[a:b] for i, a in enumerate(cuts) for b in cuts[i + 1 :] if (a, b) != (0, at)]
        return sorted((r for r in runs if r.strip()), key=len, reverse=True)


def _cut(text: str, aside: str) -> str:
    """``text`` without ``aside``; a sentence the aside ended still ends where it was ("I
    had it at breakfast, I'm sure. Where is …" -> "I had it at breakfast, . Where is …", the
    pause then dropped), so the sentences around it stay apart."""
    at = text.find(aside)
    if at < 0:
        return text
    before = text[:at].rstrip(" ,，\u2014\u2013-")
    ends = aside[-1:] in _ENDS and bool(before) and before[-1] not in _ENDS
    mark = aside[-1] if ends else ""
    return f"{text[:at]}{mark} {text[at + len(aside) :]}"


def _names_something(said: Parse) -> bool:
    """The parse says something of the scene: a thing, a container, a colour, a place (a
    word the scene has no thing for, "the garden gate", is not of the scene)."""
    obj, dest = (replace(x, unknown_name=None) for x in (said.obj, said.dest))
    return not (obj.empty and dest.empty) or said.ask_location is not None
