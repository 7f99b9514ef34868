"""A conversation with the robot: one utterance in, one :class:`Reply` out (Algorithm 1).

The session holds the dialogue state (the pending desire, what was just asked, the intention
awaiting confirmation) and nothing global: two sessions in one process never interfere. Its
parts live beside it: :mod:`.core` (state and views), :mod:`.reading`, :mod:`.other`,
:mod:`.commands`, :mod:`.memory`, :mod:`.reuse`, :mod:`.turns`, :mod:`.confirmation` and the
pure :mod:`.rules`; this module reads one turn and hands it to them.
"""

from __future__ import annotations

from dataclasses import replace

from sortbot.dialogue.again import Again
from sortbot.dialogue.commands import Commands
from sortbot.dialogue.confirmation import Confirmation
from sortbot.dialogue.discourse import Markers, markers
from sortbot.dialogue.doubts import Doubts
from sortbot.dialogue.frames import suggestion_opened, wish_granted
from sortbot.dialogue.leaving import Leaving
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.rules import has_content
from sortbot.dialogue.state import AwaitingWorld, Confirming, Discussing, Idle, Plan
from sortbot.language.text import prepare
from sortbot.reasoning.slots import about_destination

__all__ = ["MAX_UTTERANCE", "Session"]

#: Longest utterance the session reads (longer input is cut, not refused).
MAX_UTTERANCE = 2000


class Session(Confirmation, Again, Commands, Leaving, Doubts):
    """One conversation about one scene.

    With ``retain_after_execution``, a confirmed sorting desire is learned only once
    :meth:`report_outcome` says the executed intention succeeded (the whole loop checks the
    world first); otherwise it is learned when the user confirms.
    """

    # -- turns ----------------------------------------------------------------------------------
    def greet(self) -> Reply:
        return Reply(self.book.say("greet"), "greet")

    def step(self, utterance: str) -> Reply:
        """One user turn."""
        reply = self._step(utterance)
        if reply.act in ("execute", "inform"):
            self._said = {}  # the task is done: what comes next is a new one
        else:
            if self._said.get(reply.text, 0) >= 2:
                reply = self._unstuck()
            self._said[reply.text] = self._said.get(reply.text, 0) + 1
        self._last_act = reply.act
        return reply

    def _unstuck(self) -> Reply:
        """A sentence already said twice in this task is not said a third time (issue 9): the
        robot starts the task over; when that too was said twice, it says plainly that it
        cannot work the request out and leaves it, nothing moved."""
        self.state = Idle()
        stuck = self.book.say("stuck")
        if self._said.get(stuck, 0) < 2:
            return Reply(stuck, "ask", ("interrogative", "Obj_name"))
        self._drop_plan()
        self._said = {}
        return Reply(self.book.say("stuck_give_up"), "fail")

    def _step(self, utterance: str) -> Reply:
        self._parses = {}
        self._answered_before, self._answered = self._answered, None
        prepared = prepare(utterance, MAX_UTTERANCE)
        if prepared.junk:
            # "{{7*7}}", "-2": no number to act on, and nothing else is read around it
            text = self._said_back(prepared.junk) + self.book.say("can_do")
            return Reply(text, "ask", self._asked or ("interrogative", "Obj_name"))
        # a regional word stands for its standard one in the markers too (除脱 = 除了, 覅 = 不要)
        text = self.language.standard(prepared.text, self.vocab)
        if not text:
            return self._repeat_or_greet()
        if isinstance(self.state, AwaitingWorld):
            self.state = Idle()  # the world never reported: nothing is learned from it
        m = markers(self.language.code)
        text = self._doubt_settled(text, m)  # "the canister — or is it blue? no, it's green —"
        text = self._self_repaired(text, m)  # "how many pears— no, sorry, how many figs?"
        held = self._if_absent(text, m)
        if isinstance(held, Reply):
            return held
        text = m.restricted(held)  # "…, but only the red ones": no exclusion
        text = self._without_hedges(text, m)  # "…, if it isn't too much bother"
        text = wish_granted(suggestion_opened(text, m), m)  # 要不…吧, 要是能…就好了
        text = self._without_asides(text, m)  # "It's for the drainpipe."
        text = self._without_story(text, m)  # "I need blue thread. Where are the blue spools?"
        text = self._without_reasons(text, m)  # "the right one, the left one's for the ice"
        text = self._asked_then_requested(text, m)  # "Do you see X? Put it in Y"
        text = self.language.without_story(text, self.vocab)  # "我等一下要去喝老爸茶"
        word = m.unhandled_word(text)
        if word is not None and not self._lp(text).any_choice:  # "the left or the right, any"
            # "or", "unless": a word that changes the meaning is said back, and nothing moves
            return self._cannot_act_on(word, text)
        text = self._without_echo(self._without_remark(self._without_echoed_absence(text), m))
        text = self._count_concluded(text)  # "有一个已经在篮子里了，那就三个"
        text = self._choice_concluded(text)  # "four wheels, no middle. the second from the right"
        text = self._goal_said_first(text, m)  # "the tray— put the cheese on it"
        text = self._landmark_said_before(text, m)  # "A and the white one next to it"
        text = self._leave_said_first(text, m)  # "leave the white mug, put the rest away"
        text = self._leave_said_after(text, m)  # "…. The black ones can stay where they are."
        stays = m.find(text, m.stays) if m.spaced else []
        if stays:  # "I want the big one to stay, put …": leaving said as neither rule reads it
            return self._cannot_act_on(text[stays[0][0] : stays[0][1]], text)
        answered = self._answered_at_once(text, m)
        if isinstance(answered, Reply):
            return answered
        text = answered
        memory = self._memory_turn(text, m) or self._one_more(text, m) or self._moved_again(text, m)
        if memory is not None:
            return memory
        # a part taken back: "forget the block, just the green ball", 算了，不要积木了
        withdrawal = self._withdrawal(text, m)
        if isinstance(withdrawal, Reply):
            return withdrawal
        if withdrawal is not None:
            text = withdrawal  # what is left of the request (its other parts stay planned)
        elif not isinstance(self.state, Confirming):
            split = self._commands(text, m)
            if isinstance(split, Reply):
                return split
            pieces = split.commands
            if len(pieces) > 1:
                text, self.plan = pieces[0], Plan((), pieces[1:], split.beside, current=pieces[0])
            elif not isinstance(self.state, Discussing):
                self._drop_plan()  # a new request: an old plan is gone
        parse = self._parse(text, m)
        parse = self._opposite(parse, text, m) or self._other(parse, text, m)
        parse = self._parts_counted(parse, text)
        # ("the yellow one and …" said while nothing is asked: a thing, not an answer)
        bare = (
            parse.dest == parse.obj
            and not parse.sort_cue
            and not isinstance(self.state, Discussing)
        )
        if self.plan.queue and (parse.dest.empty or bare) and not parse.obj.empty:
            # "A and B into X", "A, B and C into X": where the next part that says it goes
            for piece in self.plan.queue:
                later = self._lp(piece, self.vocab)
                # ("… and the red one": a bare phrase after "and" is one more object)
                if not later.dest.empty and later.dest != later.obj:
                    parse = replace(parse, dest=later.dest, sort_cue=True)
                    break
        task = isinstance(self.state, Confirming) or (
            isinstance(self.state, Discussing) and self.state.pending.desire.topic == "sort"
        )
        if task and m.says(text, m.cancel) and not has_content(parse):
            # "how many pears?" -> "none of them", "forget it": the task is called off
            self.state = Idle()
            self._drop_plan()
            return Reply(self.book.say("cancelled"), "ask", ("interrogative", "Obj_name"))
        if isinstance(self.state, Confirming):
            return self._on_confirmation(parse, self.state)
        return self._on_utterance(parse)

    def _answered_at_once(self, text: str, m: Markers) -> str | Reply:
        """ "Where should the mask go... the red box?": the question is the request (started
        now), what follows answers where and is read as this turn's text; a Reply when the
        objects the question names must be discussed first."""
        found = self._self_asked(text, m)
        if found is None:
            return text
        request, rest = found
        if request is not None:
            started = self._on_utterance(request)
            asked = self._asked
            if started.act != "ask" or not asked or not all(about_destination(s) for s in asked):
                return started
        return rest

    def _repeat_or_greet(self) -> Reply:
        return Reply(self.book.say("ask_task"), "ask", ("interrogative", "Obj_name"))
