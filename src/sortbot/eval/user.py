"""The simulated user of ``sortbot eval`` (contracts §3) and the scoring of one episode."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, Protocol

from sortbot.dialogue.reply import Reply
from sortbot.eval.episodes import Episode, Expect
from sortbot.reasoning.intention import Intention

MAX_ROBOT_TURNS = 12
YES = {"en": "yes", "zh": "是的"}
NO = {"en": "no", "zh": "不对"}


class Mechanism(Protocol):
    """What the harness talks to: the proposed session or a baseline."""

    def greet(self) -> Reply: ...

    def step(self, utterance: str) -> Reply: ...


@dataclass(frozen=True)
class Result:
    episode: Episode
    correct: bool
    robot_turns: int
    reason: str
    transcript: tuple[dict[str, Any], ...]

    @property
    def repeats(self) -> int:
        """Robot sentences said verbatim more than twice in this episode (each extra time)."""
        return verbatim_repeats(str(t.get("text", "")) for t in self.transcript)

    def to_json(self, mechanism: str) -> dict[str, Any]:
        return {
            "id": self.episode.id,
            "mechanism": mechanism,
            "dataset": self.episode.dataset,
            "lang": self.episode.lang,
            "correct": self.correct,
            "robot_turns": self.robot_turns,
            "reason": self.reason,
            "repeats": self.repeats,
            "transcript": list(self.transcript),
        }


#: A sentence may be said twice (asked, then asked again after a "no"); more is a loop.
REPEAT_ALLOWANCE = 2


def verbatim_repeats(texts: Iterable[str]) -> int:
    """How many times a sentence was said beyond the allowance of two, over all sentences.

    >>> verbatim_repeats(["Which one?", "Which one?", "Which one?", "Okay."])
    1
    """
    said: dict[str, int] = {}
    for text in texts:
        said[text] = said.get(text, 0) + 1
    return sum(max(0, n - REPEAT_ALLOWANCE) for n in said.values())


def satisfies(intention: Intention | None, expect: Expect) -> bool:
    """Does an intention do what ``expect`` asks (contracts §3)?"""
    if intention is None or expect.act != "sort":
        return False
    objs = intention.objects
    return (
        len(set(objs)) == len(objs) == expect.count
        and set(objs) <= expect.from_ids
        and intention.to == expect.to
    )


def answer_matches(answer: dict[str, Any] | None, expect: Expect) -> bool:
    if answer is None or expect.act != "inform":
        return False
    if expect.objects is not None:
        got = answer.get("objects")
        return isinstance(got, list) and set(got) == expect.objects
    return answer.get("count") == expect.count


def play(episode: Episode, robot: Mechanism, tick: Callable[[], None] | None = None) -> Result:
    """Run one episode with the simulated user's rules (contracts §3)."""
    transcript: list[dict[str, Any]] = []
    lang = episode.lang if episode.lang in YES else "en"

    def turn(reply: Reply, said: str | None) -> Reply:
        entry = {"user": said, **reply.to_json()}
        transcript.append(entry)
        return reply

    greeting = robot.greet()
    turn(greeting, None)
    reply = turn(robot.step(episode.say), episode.say)
    robot_turns = 1
    while True:
        act = reply.act
        if act == "execute":
            ok = satisfies(reply.intention, episode.expect)
            return Result(
                episode,
                ok,
                robot_turns,
                "executed" if ok else "executed the wrong thing",
                tuple(transcript),
            )
        if act == "inform":
            ok = answer_matches(reply.answer, episode.expect)
            return Result(
                episode, ok, robot_turns, "answered" if ok else "wrong answer", tuple(transcript)
            )
        if act == "fail":
            return Result(episode, False, robot_turns, "robot failed", tuple(transcript))
        if robot_turns >= MAX_ROBOT_TURNS:
            return Result(episode, False, robot_turns, "too many turns", tuple(transcript))
        if act in ("ask", "mismatch"):
            slot = next((s for s in reply.slots if s in episode.answers), None)
            if slot is None:
                asked = ", ".join(reply.slots) or "nothing"
                return Result(
                    episode, False, robot_turns, f"no answer for {asked}", tuple(transcript)
                )
            said = episode.answers[slot]
        elif act == "confirm":
            said = YES[lang] if satisfies(reply.intention, episode.expect) else NO[lang]
        else:  # greet again: repeat the desire
            said = episode.say
        reply = turn(robot.step(said), said)
        robot_turns += 1
        if tick:
            tick()
