"""What the robot says after acting, checked against the world, in the session's language.

Every sentence comes from the phrasebook (``told_*``, ``reason_*``); a failure whose kind has no
wording of its own is told by control's or planning's own message (a drive fault names the
joint and the node).
"""

from __future__ import annotations

from collections.abc import Mapping

from sortbot.control.outcome import NOT_ATTEMPTED, Outcome, OutcomeKind
from sortbot.dialogue.render import Renderer
from sortbot.reasoning.belief import Belief

#: The phrasebook key that words each kind of failure (None: the failure's own message). Keyed
#: by the typed kinds, so a key no part of the robot emits (say "slipped") fails type checking;
#: a test checks that every kind has an entry.
REASONS: Mapping[OutcomeKind, str | None] = {
    "unreachable": "reason_unreachable",
    "no_ik": "reason_no_ik",
    "collision": "reason_collision",
    "slipped_grasp": "reason_slipped",
    "misplaced": "reason_misplaced",
    "invalid": None,
    "not_ready": None,
    "fault": None,
    "estop": None,
    "tracking": None,
    "timeout": None,
    "communication": None,
    "not_attempted": None,
}


def reason(kind: OutcomeKind | None, message: str, render: Renderer) -> str:
    """Why an object was not placed, in words for the user."""
    key = REASONS.get(kind) if kind is not None else None
    return render.book.say(key) if key is not None else message


def tell(outcome: Outcome, belief: Belief, render: Renderer, from_world: Mapping[int, int]) -> str:
    """``done: two small green apples are in the right basket`` or what went wrong.

    ``belief`` is the dialogue's view of the look the intention was made on; ``from_world``
    maps the world's ids back to that look's perceived ids.
    """
    book = render.book
    placed = [belief.get(from_world[t]) for t in outcome.placed if t in from_world]
    to = outcome.intention.to
    dest = belief.get(from_world[to]) if to in from_world else None
    parts: list[str] = []
    if placed and outcome.intention.act == "return":
        parts.append(
            book.say(
                "told_returned",
                objects=render.things(placed),
                be=render.be(len(placed)),
                they_were=book.say("they_were" if len(placed) > 1 else "it_was"),
            )
        )
    elif placed and dest is not None:
        parts.append(
            book.say(
                "told_placed",
                objects=render.things(placed),
                be=render.be(len(placed)),
                container=render.container(dest, belief),
            )
        )
    for o in outcome.objects:
        if o.placed or o.kind == NOT_ATTEMPTED:
            continue
        thing = belief.get(from_world[o.object_id]) if o.object_id in from_world else None
        label = render.things([thing]) if thing is not None else str(o.object_id)
        parts.append(
            book.say("told_reason", object=label, reason=reason(o.kind, o.message, render))
        )
    if outcome.disturbed:
        parts.append(book.say("told_disturbed", count=len(outcome.disturbed)))
    head = "told_done" if outcome.ok else "told_failed"
    return book.say(head, parts=book.say("told_sep").join(parts))
