"""What one parse says, read without the session: the pure rules a turn applies to a parse
or a desire (a question's number, a row as the objects' place, an answer to "which basket?",
a fragment, an off-topic question, what to ask after a "no")."""

from __future__ import annotations

from dataclasses import replace

from sortbot.language.base import Mention, Parse
from sortbot.reasoning.desire import Desire, ObjectSpec
from sortbot.reasoning.interaction import Assessment
from sortbot.reasoning.slots import SORT_SLOTS, Slot

#: The attribute of the object a complaint about a slot questioned.
QUESTIONED: dict[str, str] = {"Obj_color": "color", "Obj_size": "size"}


def rejection_slots(outcome: Assessment) -> tuple[Slot, ...]:
    """After a "no": ask about what the robot inferred first, then everything else."""
    d = outcome.desire
    inferred: list[Slot] = []
    if d.any_choice or (d.obj.location is None and len(outcome.fitting) > len(outcome.objects)):
        inferred.append("Obj_location")
    if d.dest.location is None:
        inferred.append("Des_location")
    rest = [s for s in SORT_SLOTS if s not in inferred]
    return (*inferred, *rest)


def where_number(desire: Desire, parse: Parse) -> Desire:
    """ "Where is the tomato?" asks for one, "where are the tomatoes?" for all of them: the
    number of the phrase said last decides, unless a quantity was said."""
    if parse.qty is not None or parse.plural is None:
        return desire
    if parse.plural:
        return replace(desire, qty="all")
    return desire if desire.qty is not None else replace(desire, qty=1)


def row_is_the_objects(desire: Desire) -> Desire:
    """ "How many are there in the front row?": a row names no container; it is where the
    objects asked about stand."""
    place = desire.location
    if place is None or place.row is None or place.name or place.names or place.word:
        return desire
    obj = desire.obj
    if obj.row is not None:
        return replace(desire, location=None)
    return replace(desire, obj=replace(obj, row=place.row, row_rank=place.row_rank), location=None)


def answer_place(desire: Desire, parse: Parse) -> Desire:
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


def off_topic(parse: Parse) -> bool:
    """A question about something that is not on the platform ("what's the weather like?")."""
    if not (parse.obj.empty and parse.dest.empty) or parse.ask_location is not None:
        return False
    unknown = set(parse.unknown)
    return any(
        t.pos == "NOUN" and (t.text in unknown or t.lemma in unknown) for t in parse.sentence.tokens
    )


def one_for(parse: Parse, before: ObjectSpec) -> Parse:
    """ "the big apple and the small ones": an object said without a noun in the next command
    is of the kind the one before named."""
    obj = parse.obj
    if obj.empty or obj.name or obj.names or obj.unknown_name or not before.name:
        return parse
    named = replace(obj, name=before.name, names=before.names, word=before.word)
    # a bare phrase ("the green one") was read as either side: with a noun it is the object
    dest = Mention() if parse.dest == obj else parse.dest
    return replace(parse, obj=named, dest=dest)


def same_destination(parse: Parse, before: Desire, same: bool = False) -> Parse:
    """ "put A in X and also B", "…, then B": a later command that names an object and no
    place to put it goes where the one before went. So does one that says ``same`` of a
    container of that kind and tells it apart no other way ("put A in the front box, and B
    too, same box")."""
    bare = parse.obj == parse.dest
    if parse.obj.empty or before.dest.empty:
        return parse
    if same and not bare and _same_kind(parse.dest, before.dest):
        return replace(parse, dest=before.dest, sort_cue=True)
    if not (parse.dest.empty or bare):
        return parse
    return replace(parse, dest=before.dest, sort_cue=True)


def _same_kind(said: Mention, before: Mention) -> bool:
    """``said`` names the kind of container ``before`` is, nothing that tells one apart."""
    told = (said.color, said.size, said.location, said.rank, said.row, said.near)
    names = said.names or frozenset({said.name} if said.name else ())
    return all(x is None for x in told) and bool(names) and names <= (before.names or {before.name})


def replaced_destination(parse: Parse, said: Mention, before: Desire) -> Parse:
    """ "The cup and the bowl into the bin" - "no bin? the basket then": a later part that
    names the container the table lacks which the part before named (``said``; or said
    nothing, taking this part's place: 杯子和碗都放桶里) and the user replaced goes where that
    part went; another missing container is discussed in its turn. So does one that names
    the container said for the part before (or for both: "the ink and the stapler in the
    green box" - "no green box? the red box"), once the user settled where that part goes."""
    if before.dest.empty or parse.dest.empty:
        return parse
    missing = parse.dest.unknown_name
    if missing is None:
        same = said.empty or said == parse.dest
    else:
        unnamed = not (parse.dest.name or parse.dest.names)
        same = unnamed and (said.empty or missing == said.unknown_name)
    return replace(parse, dest=before.dest) if same else parse


def fragment(parse: Parse) -> bool:
    """A phrase with no verb: it answers what was just asked rather than starting a command."""
    return not any(t.pos == "VERB" for t in parse.sentence.tokens)


def only_number(parse: Parse) -> bool:
    """A number and nothing it is of (两个都要, "both of them"): the answer to "which one?" of
    a question, even with a verb in it."""
    said = parse.obj
    return (
        parse.qty is not None
        and not (said.name or said.names or said.unknown_name)
        and (parse.dest.empty or parse.dest == said)
    )


def has_content(parse: Parse) -> bool:
    return not (parse.obj.empty and parse.dest.empty) or parse.qty is not None
