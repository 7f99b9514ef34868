"""Slot extraction: an analysed English utterance -> :class:`~sortbot.language.base.Parse`.

Dialogue acts and topic cues come from :mod:`sortbot.language.en.cues`, noun phrases from
:mod:`sortbot.language.en.chunks`; here each chunk gets a role from its preposition and head:

- a chunk after a directional preposition ("into", "to", "on", ...) in a command is the
  destination; so is a chunk without preposition headed by a container name;
- in a question, a chunk after a place preposition headed by a container, the platform, or
  nothing ("on the left") is the place asked about (``ask_location``);
- other chunks with a head are the object; a headless chunk ("the left one", "left") said on
  its own, with no verb to govern it, may answer either slot: it goes to ``obj`` *and*
  ``dest`` (the reasoning knows which one it asked for).

Before roles are given, a self-repair ("the small potato on the right, sorry, on the left",
"the red, no, the green ones", "the bucket, I mean the bowl") folds the phrase after the marker
into the phrase before it: what the later phrase says wins for the slots it restates, the rest
of the earlier phrase stands; a later phrase with a noun of its own replaces the earlier one.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from itertools import pairwise
from typing import Literal, NamedTuple

from sortbot.language.base import Mention, Parse, Quantity, Sentence, Vocabulary
from sortbot.language.en.chunks import Chunk
from sortbot.language.en.cues import Cues
from sortbot.language.en.names import NameResolver, Resolution
from sortbot.language.en.resources import EnglishWords
from sortbot.language.en.tagging import Word

Role = Literal["thing", "container", "platform", "unknown", "other", "pronoun", "none"]


class Resolved(NamedTuple):
    """What a chunk's head refers to: its role, the name resolution, and the user's word."""

    role: Role
    res: Resolution | None
    said: str | None


_STRONG_DIRECTIONS = frozenset(
    {
        "into",
        "onto",
        "to",
        "toward",
        "towards",
        "in to",
        "over to",
        "on to",
        "inside",
        "inside of",
        "down into",
        "over into",
    }
)


# -- roles -----------------------------------------------------------------------------------


def assign(
    sentence: Sentence,
    ws: tuple[Word, ...],
    cues: Cues,
    chunks: list[Chunk],
    vocab: Vocabulary,
    names: NameResolver,
    words: EnglishWords,
) -> Parse:
    """Give every chunk a role and build the Parse."""
    asking = cues.asking and not cues.sort_cue
    has_put_verb = any(w.pos == "VERB" and w.lemma in words.put_verbs for w in ws)
    chunks = _combined_places(chunks, words, cues.repairs)
    chunks = _with_in_it(chunks)
    if not asking:
        chunks = _sides_taken_from(chunks)
    chunks = _measured(chunks, vocab, words, names)
    if not asking:
        chunks = _said_to_be(chunks)
    # (a motion verb's bare place describes its object: "move the cucumber on the right")
    put_at = next(
        (
            k
            for k, w in enumerate(ws)
            if w.pos == "VERB" and w.lemma in words.put_verbs and w.lemma not in words.motion_verbs
        ),
        None,
    )
    # "put the white sock on the left somewhere": an open destination said after the place
    # ("somewhere", "anywhere") leaves that place to the object
    norms = tuple(w.norm for w in ws)
    asides = {k for m in words.qualifiers_anywhere.find(norms) for k in range(m.start, m.end)}
    open_at = max(
        (k for k, w in enumerate(ws) if w.norm in words.open_places and k not in asides),
        default=None,
    )  # ("right away" is said of the time, not the place)
    if put_at is not None and put_at + 1 < len(ws) and ws[put_at + 1].norm in words.open_places:
        open_at = len(ws)  # "put away the film on the left": the verb's own open destination
    pauses = frozenset(k for k, w in enumerate(ws) if w.punct)
    chunks = _attach_places(chunks, vocab, names, put_at, open_at, pauses)
    resolved = [_resolve(c, vocab, names) for c in chunks]
    chunks, resolved, withdrawn = _other_than_withdrawn(chunks, resolved, cues.repairs)
    chunks, resolved = _one_anaphora(chunks, resolved, vocab)
    chunks, resolved = _self_repairs(
        chunks, resolved, cues.repairs, _negated_at(ws, cues), words.place_nouns
    )
    chunks, resolved = _other_appositions(chunks, resolved, words.everything_words)
    chunks, resolved = _vessel_appositions(chunks, resolved, ws, vocab)
    chunks, resolved = _goal_said_first(chunks, resolved, ws)
    chunks, resolved = _contents(chunks, resolved, ws)
    chunks, resolved = _conjoined(chunks, resolved, ws)
    keep = _not_negated(chunks, ws, cues.negations, words)
    # "the small bracket, not the one (sitting) in the tray, …": the container said with the
    # rejected phrase is where the rejected one is, not where the kept one is taken from
    held = _held_by_rejected(chunks, resolved, keep, ws)
    keep -= set(held.values())
    held_in = {
        id(chunks[k]): _mention(chunks[j], resolved[j].res, resolved[j][2]) for k, j in held.items()
    }
    # "not the green one, the big one": a rejected attribute (no noun) is withdrawn; said
    # alone ("not the red ones", "don't take the big one") a rejected thing is what the
    # answer leaves out, never what it asks for; said after the thing it contrasts with
    # ("the blue capacitor, not the big one"), it is left out of that thing's kind
    alone = not keep
    rejected = [
        (c, r.res)
        for k, (c, r) in enumerate(zip(chunks, resolved, strict=True))
        if k not in keep
        and not _bare_pronoun(c)
        and not _pointer_replaced(chunks, keep, ws, k)
        and (c.head is None or alone or _contrasted(chunks, resolved, keep, k))
        and (not c.prep_kinds or (alone and r.role == "container"))
        and (c.head is None or r.role in ("thing", "container"))
    ]
    chunks, resolved = _antecedent_of_denied(chunks, resolved, keep, ws, cues.negations, words)
    chunks = [c for k, c in enumerate(chunks) if k in keep]
    resolved = [r for k, r in enumerate(resolved) if k in keep]
    # "everything" is no noun to say back ("nine everythings"): the category's word is used
    said = {
        id(c): r[2] if r[2] not in words.everything_words else None
        for c, r in zip(chunks, resolved, strict=True)
    }
    roles = _Roles()
    later_dest = _later_destinations(chunks, resolved, _unfinished_goal(ws, chunks, words))
    stated = _stated_places(ws)
    for k, c in enumerate(chunks):
        role, res, _ = resolved[k]
        if asking:
            _question_role(roles, c, res, role)
        else:
            _command_role(
                roles,
                c,
                res,
                role,
                _Context(
                    cues.sort_cue,
                    has_put_verb or _placed_by_subject(ws, c, words),
                    later_dest[k],
                    words,
                    stated,
                ),
            )
    obj, dest, place, loose = roles.obj, roles.dest, roles.place, roles.loose
    there = _pointed_goal(ws, words) if not asking and dest is None else None
    said_there = [c for c in loose if there is not None and c.one and c.start > there]
    if said_there and said_there[0].content_besides_pronoun:
        # "put the lemon in there, the orange one" (no orange lemon): the one said after
        # "there" is the container pointed at
        dest = (said_there[0], None)
        loose = [c for c in loose if c is not said_there[0]]
    obj_chunk, obj_res = obj if obj else (None, None)
    both = False
    for c in loose:
        if dest is not None and _describes_goal(dest[0], c) and _after_goal(obj_chunk, dest[0], c):
            # "sorry, yellow basket, left side": no thing named, a bare side said right
            # after the container is where that container is; so is one said right after
            # the container that follows the thing ("the taillight in the black box, left")
            dest = (_with_place(dest[0], c), dest[1])
            continue
        if (
            obj_chunk is None
            and c.verb is None
            and dest is None
            and not cues.sort_cue
            and not asking
        ):
            if c.modifiers_only:
                both = True  # a bare answer: "the left one", "left"
            obj_chunk, obj_res = c, None
        elif obj_chunk is None:
            obj_chunk, obj_res = c, None
        else:
            obj_chunk = _merge(obj_chunk, c)
    on_table = place is not None and place[1] is not None and place[1].kind == "platform"
    if (
        not asking
        and (obj_chunk is not None or cues.sort_cue)
        and not (
            on_table and not any(w.pos == "VERB" for k, w in enumerate(ws) if k not in cues.used)
        )
    ):
        # a command: its places are the object's and the destination's ("the one on the
        # table", said without a verb, still tells where the thing is: not in a container)
        place = None
    obj_m = _mention(obj_chunk, obj_res, said.get(id(obj_chunk)))
    if roles.within is not None and not obj_m.empty:
        within = roles.within
        obj_m = replace(obj_m, within=_mention(within[0], within[1], said.get(id(within[0]))))
    dest_m = _mention(dest[0], dest[1], said.get(id(dest[0]))) if dest else Mention()
    if both and obj_chunk is not None:
        dest_m = obj_m
    qty = _qty(obj_chunk, obj_res, both or asking, _articles_dropped(dest))
    ask_m = _mention(place[0], place[1], said.get(id(place[0]))) if place else None
    if asking and (ask_m is None or ask_m.empty):
        # ("what's in that one?": a place phrase that names nothing points, as "in it" does)
        pointer = _container_pointer(ws)
        if pointer:
            ask_m = Mention(word=pointer)  # "what's in there?": a container not yet named
    sort_cue = cues.sort_cue or (
        not asking
        and dest is not None
        and "dir" in dest[0].prep_kinds
        and (obj is not None or not obj_m.empty or qty is not None)
    )
    correction = cues.correction or (
        cues.affirm is False and (not obj_m.empty or not dest_m.empty or qty is not None)
    )
    return Parse(
        sentence=sentence,
        sort_cue=sort_cue,
        interrogative=cues.interrogative if not cues.sort_cue else None,
        obj=obj_m,
        qty=qty,
        dest=dest_m,
        ask_location=ask_m,
        affirm=cues.affirm,
        any_choice=cues.any_choice,
        correction=correction,
        unknown=(),
        exclude=_rejected(rejected, held_in) if len(rejected) == 1 else withdrawn,
        plural=_where_number(_number(obj_chunk), ws, cues, words),
        indefinite=_indefinite(obj_chunk, qty),
    )


def _with_in_it(chunks: list[Chunk]) -> list[Chunk]:
    """ "the thimble with the dent in it", "the basket with the thimble in it": a pointer
    said right after a "with" phrase is the thing that phrase describes, no destination (the
    dent is in the thimble); it goes, and "with the thimble" tells the basket as before."""
    return [
        c
        for k, c in enumerate(chunks)
        if not (
            k > 0
            and chunks[k - 1].prep == "with"
            and c.start == chunks[k - 1].end
            and c.prep in _IN
            and _bare_pronoun(c)
        )
    ]


def _combined_places(
    chunks: list[Chunk], words: EnglishWords, repairs: tuple[tuple[int, int], ...] = ()
) -> list[Chunk]:
    """Places that combine, read before roles are given (issue 9 §1 "location that combines"):

    - a phrase headed by "row"/"column" names a row: "the front row", "the row at the back",
      "the second row" (counted from the front), "the left column";
    - an ordinal takes its direction from the "from the ..." after it: "the second (apple)
      from the left";
    - "X of the Y" with a headless X is one phrase: "the middle one of the red apples", "the
      smaller of the green ones";
    - a phrase that only names a row or a rank describes the phrase next to it: "the apple in
      the front row", "the front row, second from the right".

    Nothing combines across a self-repair marker ("second from the left— no, third": the
    rank said after it restates the one before, see :func:`_restate`).
    """
    out: list[Chunk] = []
    for c in _rows(chunks, words):
        prev = out[-1] if out else None
        if prev is not None and any(prev.end <= s and e <= c.start for s, e in repairs):
            out.append(c)
            continue
        counted = prev is not None and prev.rank is not None and prev.location is None
        if counted and "source" in c.prep_kinds and c.head is None and c.location is not None:
            side = _OPPOSITE.get(c.location, c.location) if out[-1].last else c.location
            out[-1] = replace(out[-1], end=c.end, location=side)  # "second from the left"
            continue
        if prev is not None and "of" in c.prep_kinds and (prev.head is None or prev.one):
            out[-1] = _partitive(prev, c)
            continue
        if prev is not None and "of" in c.prep_kinds and _placed_among(prev, c):
            # "the soda in the middle of the red ones": the place is judged among the ones
            # the of-phrase describes
            out[-1] = replace(
                prev,
                end=c.end,
                color=prev.color or c.color,
                size=prev.size or c.size,
                group=prev.group | _said_of(c),
            )
            continue
        if prev is not None and len(out) == 1 and _fronted_group(prev, c):
            # "Of the two silver bangles, the smaller bangle": the group said first narrows
            # the phrase after it as "the smaller of the two silver bangles" does
            out[-1] = replace(_partitive(c, prev), start=prev.start, plural=c.plural)
            continue
        if prev is not None and prev.row is not None and _only_place(prev) and _bare_side(c):
            out[-1] = _with_place(prev, c)  # "the second row, on the left": a side in the row
            continue
        describes = _only_place(c) and (c.row is not None or "dir" not in c.prep_kinds)
        if prev is not None and describes and c.row is not None and _bare_side(prev):
            out[-1] = _with_place(prev, c)  # "(the apple) on the left in the front row"
            continue
        if prev is not None and describes and ("dir" not in prev.prep_kinds or _only_place(prev)):
            if prev.row is not None and c.prep is None:
                # "In the front row, the third from the right": a row said first, then the
                # rank in it: the "in" of the row makes no destination of the two
                prev = replace(prev, prep=None, prep_kinds=frozenset())
            out[-1] = _with_place(prev, c)
            continue
        if prev is not None and _only_place(prev) and not c.prep_kinds & {"dir", "source"}:
            # "In the front row, the third from the right goes ...": a row said first
            # narrows the phrase after it and lends it no "in" (it is no destination)
            fronted = prev.row is not None and c.prep is None
            out[-1] = _with_place(
                replace(
                    c,
                    start=prev.start,
                    prep=c.prep if fronted else prev.prep or c.prep,
                    prep_kinds=c.prep_kinds if fronted else prev.prep_kinds or c.prep_kinds,
                ),
                prev,
            )
            continue
        out.append(c)
    return out


def _placed_among(thing: Chunk, of: Chunk) -> bool:
    """``thing`` names a thing and its place; ``of`` is "of the red ones": the group, by a
    colour or size and no place or noun of its own."""
    return (
        thing.head is not None
        and thing.placed
        and of.one
        and of.plural
        and of.head is None
        and (of.color is not None or of.size is not None)
        and not of.placed
        and of.qty is None
    )


def _rows(chunks: list[Chunk], words: EnglishWords) -> list[Chunk]:
    """The phrases headed by "row"/"column" as rows ("the front row", "the second row",
    counted from the front); a side to count from said right after a row given by its rank
    alone is the side it is counted from ("the second row from the back")."""
    out: list[Chunk] = []
    counted: Chunk | None = None  # the last row, when said by its rank alone
    for c in _numbered_rows(chunks, words):
        if c.head is not None and (
            c.head.norm in words.row_words or (c.head_lemma or "") in words.row_words
        ):
            side_said = c.location is not None
            c = _as_row(c)
            counted = None if side_said or c.row_rank is None else c
        elif out and out[-1] is counted and _counted_from(c):
            side = _OPPOSITE.get(c.location or "", c.location) if counted.last else c.location
            out[-1] = counted = replace(counted, end=c.end, row=side)
            continue
        out.append(c)
    return out


def _numbered_rows(chunks: list[Chunk], words: EnglishWords) -> list[Chunk]:
    """ "row two", "the row 2", "column three": a number right after a row's noun is the
    row's rank (the second row), not how many things."""
    out: list[Chunk] = []
    for c in chunks:
        prev = out[-1] if out else None
        numbered = (
            prev is not None
            and prev.head is not None
            and (prev.head.norm in words.row_words or (prev.head_lemma or "") in words.row_words)
            and prev.rank is None
            and prev.end == c.start
            and isinstance(c.qty, int)
            and not c.prep_kinds
            and c.head is None
            and not c.pronoun
            and all(v is None for v in (c.color, c.size, c.location, c.rank, c.row))
        )
        if prev is not None and numbered and isinstance(c.qty, int):
            out[-1] = replace(prev, end=c.end, rank=c.qty)
            continue
        out.append(c)
    return out


def _counted_from(c: Chunk) -> bool:
    """ "from the back", "from the left": a side to count from, and nothing else."""
    return (
        "source" in c.prep_kinds
        and c.head is None
        and not c.pronoun
        and c.location in _OPPOSITE
        and c.also is None
        and c.rank is None
        and c.row is None
        and c.color is None
        and c.size is None
    )


def _sides_taken_from(chunks: list[Chunk]) -> list[Chunk]:
    """ "Red gouda from the right", "take it from left side", "from the right, the second
    one": a side said with "from" and no noun (no container to take from) is where the thing
    is, never where it goes; it is read as a side said on its own ("the red gouda, right"),
    so that a rank said with it or after it counts from that side; the front or the back,
    with no rank, is the row there. (A side right after a rank, "second from the left", was
    joined to it before.)"""
    out: list[Chunk] = []
    for c in chunks:
        if _side_from(c) and c.location in _ROW_SIDES and c.rank is None:
            # "some brown ones from the front": what stands in the front row
            c = replace(c, prep=None, prep_kinds=frozenset(), location=None, row=c.location)
        elif _side_from(c):
            c = replace(c, prep=None, prep_kinds=frozenset())
        out.append(c)
    return out


_ROW_SIDES = frozenset({"front", "back"})


def _side_from(c: Chunk) -> bool:
    """ "from the right", "from the right the second one": "from", a side, no noun."""
    return (
        "source" in c.prep_kinds
        and c.head is None
        and c.location in _OPPOSITE
        and c.row is None
        and not c.holds
        and (not c.pronoun or (c.one and c.rank is not None))
    )


def _measured(
    chunks: list[Chunk], vocab: Vocabulary, words: EnglishWords, names: NameResolver
) -> list[Chunk]:
    """ "Both rolls of tape", "a bar of soap", "two pairs of scissors": a measure noun counts
    the thing its of-phrase names; the thing is the phrase's noun, the measure gives the
    number (and "the"/"a"). Not when the scene has a thing of the measure's own name ("a ball
    of yarn" beside balls). What a thing comes packed in measures it too ("the small bag of
    flour", "three bags of flour", "a jar of honey"): a container word the scene lacks, before
    "of" and a thing the scene has, said where no destination is ("in the bag of the robot"
    is none). Said again beside the thing ("flour, the big bag") it is that thing, as "the big
    one" would be."""
    out: list[Chunk] = []
    for c in chunks:
        prev = out[-1] if out else None
        measure = prev.head_lemma if prev is not None and prev.head is not None else None
        if prev is not None and measure is not None and _restated_measure(prev, c, vocab, words):
            out.append(replace(c, head=None, head_lemma=None, pronoun=True, one=True))
            continue
        packed = (
            prev is not None
            and measure is not None
            and not prev.prep_kinds & {"dir", "place"}
            and c.head_lemma in vocab.names
            and c.head_lemma not in vocab.containers
            and names.is_container_word(measure)
        )
        if (
            prev is None
            or not (measure in words.measure_nouns or packed)
            or "of" not in c.prep_kinds
            or c.head is None
            or prev.end != c.start
            or measure in vocab.names
        ):
            out.append(c)
            continue
        out[-1] = replace(
            c,
            start=prev.start,
            prep=prev.prep,
            prep_kinds=prev.prep_kinds,
            verb=prev.verb,
            article=prev.article or c.article,
            qty=prev.qty if prev.qty is not None else c.qty,
            plural=prev.plural,
            color=c.color or prev.color,
            size=c.size or prev.size,
            location=c.location or prev.location,
            location_after_head=c.location_after_head if c.location else prev.location_after_head,
            rank=prev.rank if prev.rank is not None else c.rank,
            other=prev.other or c.other,
        )
    return out


def _restated_measure(prev: Chunk, c: Chunk, vocab: Vocabulary, words: EnglishWords) -> bool:
    """ "flour, the big bag", "the scissors, the small pair": a measure noun the scene lacks,
    with a size or colour and no preposition, said right after a thing the scene has, restates
    that thing."""
    return (
        c.head_lemma in words.measure_nouns
        and c.head_lemma not in vocab.names
        and not c.prep_kinds
        and (c.size is not None or c.color is not None)
        and prev.head_lemma in vocab.names
        and prev.head_lemma not in vocab.containers
    )


def _said_to_be(chunks: list[Chunk]) -> list[Chunk]:
    """ "the big one is on the right": a place said with "is" describes the phrase before it
    (where that thing is), never where to put it."""
    out: list[Chunk] = []
    for c in chunks:
        prev = out[-1] if out else None
        bare = c.head is None and not c.pronoun and c.color is None and c.size is None
        if (
            prev is not None
            and c.after_be
            and bare
            and c.placed
            and (prev.head is not None or prev.pronoun)
            and not prev.placed
        ):
            out[-1] = replace(_with_place(prev, c), location_after_head=True)
            continue
        out.append(c)
    return out


_OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front"}


def _bare_side(c: Chunk) -> bool:
    """A direction with no noun, not said as where to put something ("on the left", "left")."""
    return (
        c.head is None
        and not c.pronoun
        and c.location is not None
        and c.row is None
        and c.color is None
        and c.size is None
        and c.prep not in _STRONG_DIRECTIONS
    )


def _as_row(c: Chunk) -> Chunk:
    counted = "back" if c.last else "front"  # rows count from the front; the last from the back
    side = c.location or (counted if c.rank is not None else None)
    return replace(
        c,
        head=None,
        head_lemma=None,
        compound=(),
        plural=False,
        location=None,
        also=None,
        rank=None,
        row=side,
        row_rank=c.rank if side is not None else None,
    )


def _only_place(c: Chunk) -> bool:
    """A phrase that says nothing but a row or a rank (with its direction)."""
    return (
        c.head is None
        and not c.pronoun
        and c.color is None
        and c.size is None
        and c.qty is None
        and (c.row is not None or c.rank is not None)
    )


def _place_of(roles: _Roles, c: Chunk) -> bool:
    """ "the bucket of right side", "the box of the left end": a place said with "of" right
    after a phrase that says no place is where that thing is, as with "on" (a learner's
    preposition; "the middle one of the red apples" has a noun, so it is no place)."""
    if c.head is not None or c.one or c.pronoun or c.location is None:
        return False
    dest, obj = roles.dest, roles.obj
    if dest is not None and dest[0].end == c.start and dest[0].location is None:
        roles.dest = (_with_place(dest[0], c), dest[1])
        return True
    if obj is not None and obj[0].end == c.start and obj[0].location is None:
        roles.obj = (_with_place(obj[0], c), obj[1])
        return True
    return False


def _place_destination(
    roles: _Roles, c: Chunk, res: Resolution | None, role: Role, platform_ok: bool
) -> None:
    """A place phrase that is no object's place: the destination, or the place of the one
    already said."""
    if roles.dest is None and role != "other" and (role != "platform" or platform_ok):
        roles.dest = (c, res)
    elif role == "none" and roles.dest is not None and _sets_off_place(roles.dest[0], c):
        roles.dest = (_with_place(roles.dest[0], c), roles.dest[1])


def _sets_off_place(dest: Chunk, c: Chunk) -> bool:
    """A place said right after the destination, set off by a pause ("in the black box, on
    the left", "black box, on left"): where that container is, when it says no place of its
    own (before, the place was dropped and the robot asked which box until it gave up)."""
    return (
        dest.location is None
        and dest.row is None
        and not c.one
        and c.head is None
        and c.location is not None
        and 0 <= c.start - dest.end <= 1
    )


def _with_place(target: Chunk, place: Chunk) -> Chunk:
    """``target`` with the row, rank and direction ``place`` adds (what target says wins)."""
    keep_own = target.location is not None
    apart = target.rank is None and place.rank is not None and bool(target.color or target.size)
    return replace(
        target,
        rank_apart=target.rank_apart or apart,
        start=min(target.start, place.start),
        end=max(target.end, place.end),
        row=target.row or place.row,
        row_rank=target.row_rank if target.row else place.row_rank,
        rank=target.rank if target.rank is not None else place.rank,
        location=target.location if keep_own else place.location,
        also=target.also if keep_own else place.also,
    )


def _partitive(a: Chunk, of: Chunk) -> Chunk:
    """ "the middle one of the red apples": the head and attributes of the of-phrase, with
    what the first phrase picks (its place, rank, size) on top. "The front row of apples" is
    every apple in that row."""
    whole_row = a.row is not None and a.rank is None and a.location is None and a.qty is None
    return replace(
        of,
        start=a.start,
        prep=a.prep,
        prep_kinds=a.prep_kinds,
        verb=a.verb,
        article=a.article,
        qty="all" if whole_row and a.article == "the" else a.qty,
        color=a.color or of.color,
        size=a.size or of.size,
        location=a.location or of.location,
        also=a.also if a.location else of.also,
        rank=a.rank if a.rank is not None else of.rank,
        row=a.row or of.row,
        row_rank=a.row_rank if a.row else of.row_rank,
        # "the closer of the two", "the biggest of the apples": a headless singular picks one
        plural=False if (a.one or a.head is None) and not (a.plural or whole_row) else of.plural,
        head=of.head if of.head is not None else a.head,
        head_lemma=of.head_lemma if of.head is not None else a.head_lemma,
        pronoun=of.pronoun and of.head is None,
        one=a.one and of.head is None,  # "the middle one of the front row": still one
        other=a.other or of.other,
        group=of.group | _said_of(of),
    )


def _fronted_group(of: Chunk, c: Chunk) -> bool:
    """ "Of the two silver bangles, the smaller bangle (please)": an utterance that opens with
    an of-phrase naming a group, then a phrase of no preposition that picks from it, headless
    ("the smaller one") or with the group's own noun."""
    if of.prep is None or "of" not in of.prep_kinds or of.head is None or of.pronoun:
        return False
    if c.prep is not None or c.prep_kinds:
        return False
    if c.head is None or c.one:
        return c.one or c.size is not None or c.rank is not None or c.location is not None
    return (c.head_lemma or c.head.norm) == (of.head_lemma or of.head.norm)


def _said_of(c: Chunk) -> frozenset[Literal["color", "size"]]:
    """The attributes a phrase says (its colour, its size)."""
    said: set[Literal["color", "size"]] = set()
    if c.color is not None:
        said.add("color")
    if c.size is not None:
        said.add("size")
    return frozenset(said)


Found = tuple[Chunk, Resolution | None]


@dataclass
class _Roles:
    """The role passes' result so far (local to one :func:`assign`)."""

    obj: Found | None = None
    dest: Found | None = None
    place: Found | None = None
    loose: list[Chunk] = field(default_factory=list)
    within: Found | None = None  # the container the object is in ("from the bowl")


@dataclass(frozen=True)
class _Context:
    """What a command chunk's role depends on besides the chunk itself."""

    sort_cue: bool
    has_put_verb: bool
    later_dest: bool  # a destination phrase comes later in the utterance
    words: EnglishWords
    #: where a phrase starts right after "is"/"are" ("that one's | in the basket")
    stated: frozenset[int] = frozenset()


_IS = frozenset({"is", "are", "was", "were", "am"})


def _stated_places(ws: tuple[Word, ...]) -> frozenset[int]:
    """Where a phrase starts right after a finite "be" ("it is | in the box"; not "it should
    be | in the box", which says where it goes)."""
    return frozenset(k + 1 for k, w in enumerate(ws) if w.lemma == "be" and w.norm in _IS)


def _later_destinations(
    chunks: list[Chunk], resolved: list[Resolved], unfinished: bool = False
) -> list[bool]:
    """For each chunk: does a destination phrase (a directional preposition before a container
    or a pronoun) come after it? With ``unfinished`` one was begun after them all."""
    out = [False] * len(chunks)
    seen = unfinished
    for k in range(len(chunks) - 1, -1, -1):
        out[k] = seen
        if "dir" in chunks[k].prep_kinds and resolved[k].role in ("container", "pronoun"):
            seen = True
    return out


def _unfinished_goal(ws: tuple[Word, ...], chunks: list[Chunk], words: EnglishWords) -> bool:
    """ "Put the padlock on the far right in the": the utterance breaks off after a directional
    preposition and its article, after every phrase: a destination was begun, its noun never
    said (the place before it tells the object, as it would before "in the bucket")."""
    k = len(ws) - 1
    while k >= 0 and ws[k].punct:
        k -= 1
    end = k + 1
    while k >= 0 and ws[k].pos == "DET":
        k -= 1
    if k == end - 1 or k < 0 or any(c.end > k for c in chunks):
        return False
    norms = tuple(w.norm for w in ws)
    for start in range(max(0, k - 2), k + 1):
        m = words.directional.at(norms, start)
        if m is not None and m.end == k + 1:
            return True
    return False


def _question_role(roles: _Roles, c: Chunk, res: Resolution | None, role: Role) -> None:
    """Role pass for a question: the place asked about, the object asked about, the rest.

    A place asked about is the container the word names: another container word ("the jar"
    beside a basket) or a thing that holds things ("the fridge") is said back as not there,
    never taken for the nearest container or dropped."""
    held = role == "unknown" and c.prep in _INSIDE and c.head is not None
    side = role == "none" and not c.one and c.prep not in _INSIDE and c.location is not None
    if side and c.prep_kinds & {"place", "dir"} and not c.holds:
        # "what's on the left?", "how many cans are on the right?": where the things are,
        # not a container
        if roles.obj is None:
            roles.obj = (c, None)
            return
        if roles.obj[0].location is None:
            roles.obj = (_with_place(roles.obj[0], c), roles.obj[1])
            return
    if c.prep_kinds & {"place", "dir", "source"} and (
        role in ("container", "platform", "none") or held
    ):
        if res is not None and (res.approximate or held):
            lemma = c.head_lemma or (c.head.lemma if c.head is not None else "")
            res = Resolution("unknown", unknown=lemma)
        if roles.place is None:
            roles.place = (c, res)
        return
    if role in ("thing", "unknown", "pronoun", "container") and roles.obj is None:
        if res is not None and res.approximate:
            # "how many watering cans are there?" beside a basket: the things asked about
            # are the word's own, never the nearest container (which stands in for another
            # container word only as a destination)
            lemma = c.head_lemma or (c.head.lemma if c.head is not None else "")
            res = Resolution("unknown", unknown=" ".join((*c.compound, lemma)))
        roles.obj = (c, res)
    elif roles.obj is not None and _same_head(roles.obj[0], c):
        roles.obj = (_merge(roles.obj[0], c), roles.obj[1])
    elif role == "none" and c.content:
        roles.loose.append(c)


def _command_role(
    roles: _Roles, c: Chunk, res: Resolution | None, role: Role, ctx: _Context
) -> None:
    """Role pass for a command or an answer: the destination, the object, the rest."""
    prep = c.prep_kinds
    if _stated_where(roles, c, res, role, ctx) or _taken_from(roles, c, res, role, ctx):
        return
    fragment = not ctx.sort_cue and c.verb is None
    platform_ok = ctx.has_put_verb or c.prep in _STRONG_DIRECTIONS
    if fragment and "place" in prep and role in ("container", "platform") and roles.place is None:
        roles.place = (c, res)  # also the answer when the robot asked "where?"
        if role == "platform" and (not platform_ok or roles.dest is not None):
            return
    if role == "platform" and ctx.later_dest and roles.obj is not None:
        return  # "the kiwi on the table into the basket": where the kiwi is, not where it goes
    if c.row is not None and c.head is None and roles.obj is not None:
        roles.obj = (_merge(roles.obj[0], c), roles.obj[1])  # a row is never where things go
        return
    if "dir" in prep or ("place" in prep and role in ("container", "platform")):
        obj = roles.obj
        if (
            role == "none"
            and not c.one  # "in the right one" is a container
            and c.prep not in _STRONG_DIRECTIONS
            and obj is not None
            and obj[0].location is None
            and (ctx.later_dest or not ctx.has_put_verb)
            and c.location is not None
        ):
            roles.obj = (replace(obj[0], location=c.location), obj[1])
            return
        _place_destination(roles, c, res, role, platform_ok)
        return
    if c.prep == "with" and role in ("thing", "unknown") and roles.obj is None:
        roles.obj = (c, res)  # "into the bucket with the kiwi, please": the kiwi goes there
        return
    if "of" in prep and _place_of(roles, c):
        return
    if "source" in prep or "other" in prep or "of" in prep:
        return
    if roles.obj is not None and _same_head(roles.obj[0], c):
        roles.obj = (_merge(roles.obj[0], c), roles.obj[1])
    elif roles.dest is not None and _same_head(roles.dest[0], c):
        roles.dest = (_merge(roles.dest[0], c), roles.dest[1])
    elif (
        role == "container"
        and roles.dest is None
        and not (c.verb and roles.obj is None and _takes(c, ctx.words))
        and not (roles.obj is None and ctx.later_dest and not prep)
    ):
        roles.dest = (c, res)
    elif role == "container" and roles.obj is None and ctx.later_dest and not prep:
        # "put the glass on the tray": what goes onto the destination said later is the
        # object, whatever container it is (or the word's nearest container would be)
        lemma = c.head_lemma or (c.head.lemma if c.head is not None else "")
        exact = res is not None and not res.approximate
        roles.obj = (c, res if exact else Resolution("unknown", unknown=lemma))
    elif role in ("thing", "unknown", "pronoun", "container") and roles.obj is None:
        roles.obj = (c, res)
    elif role in ("thing", "unknown") and roles.obj is not None and _bare_pronoun(roles.obj[0]):
        roles.obj = (c, res)  # "it's the other mug I want", "put it in, the pear"
    elif role == "pronoun" and roles.obj is not None and c.qty is not None:
        if roles.obj[0].qty is None:  # "the red apples, all of them", "the limes, both of them"
            roles.obj = (replace(roles.obj[0], qty=c.qty), roles.obj[1])
    elif role == "none" and c.content:
        roles.loose.append(c)


def _placed_by_subject(ws: tuple[Word, ...], c: Chunk, words: EnglishWords) -> bool:
    """A placing verb or a state to end in said before ``c``, the thing its subject ("the big
    orange goes (somewhere) on the right", "… should go at the back", "… should be / end up
    on the left"): the place after it is where the thing goes, as after "put", not where it
    is."""
    if any(w.pos == "VERB" and w.lemma in words.placing_verbs for w in ws[: c.start]):
        return True
    norms = tuple(w.norm for w in ws)
    return any(m.start < c.start for m in words.outcome_phrases.find(norms))


def _stated_where(
    roles: _Roles, c: Chunk, res: Resolution | None, role: Role, ctx: _Context
) -> bool:
    """ "No yellow spool? right, that one's in the basket": a container said after "is" tells
    where a thing is, never where it goes (no put-verb said); it is where the object is taken
    from when the object is what is said to be there ("the yellow spool is in the basket")."""
    stated = c.start in ctx.stated and role == "container" and c.prep_kinds & {"place", "dir"}
    if not stated or ctx.has_put_verb:
        return False
    obj = roles.obj
    said_of = obj is not None and obj[0].head is not None and obj[0].end == c.start - 1
    if said_of and roles.within is None:
        roles.within = (c, res)
    return True


def _taken_from(roles: _Roles, c: Chunk, res: Resolution | None, role: Role, ctx: _Context) -> bool:
    """ "the kiwi in the bowl into the basket", "take the kiwi from the bowl": a container
    said after the object, with "from" or with "in" before the destination, is where the
    object is taken from (kept in ``roles.within``)."""
    inside = c.prep in ("in", "inside") and ctx.later_dest and roles.dest is None
    if role != "container" or roles.obj is None or not ("source" in c.prep_kinds or inside):
        return False
    if roles.within is None:
        roles.within = (c, res)
    return True


def _describes_goal(goal: Chunk, c: Chunk) -> bool:
    """``c`` is a bare side ("left", "left side"), said after ``goal`` with no preposition of
    its own, where ``goal`` says no place yet, or says that side ("the left box! Left!": said
    again)."""
    return (
        c.start >= goal.end
        and c.prep is None
        and _bare_side(c)
        and (goal.location is None or (goal.location == c.location and goal.also == c.also))
        and goal.rank is None
        and goal.row is None
    )


def _after_goal(thing: Chunk | None, goal: Chunk, c: Chunk) -> bool:
    """No thing is named, or the thing comes before the goal and ``c`` right after it (a
    pause between them at most)."""
    return thing is None or (thing.end <= goal.start and 0 <= c.start - goal.end <= 1)


def _bare_pronoun(c: Chunk) -> bool:
    """ "it", "them": a pronoun with nothing said about it."""
    return c.pronoun and not c.one and c.head is None and not c.content_besides_pronoun


def _takes(c: Chunk, words: EnglishWords) -> bool:
    """A container right after a take-verb is the object being taken ("grab the box")."""
    return c.verb is not None and c.verb.lemma not in words.put_verbs


#: words that say "some place, not named": where to put it is left open
def _attach_places(
    chunks: list[Chunk],
    vocab: Vocabulary,
    names: NameResolver,
    put_at: int | None,
    open_at: int | None = None,
    pauses: frozenset[int] = frozenset(),
) -> list[Chunk]:
    """ "the one on the right", "the apple at the back": a bare place right after a phrase
    describes it, unless a put-verb (``put_at``: the first one's index) said before the phrase
    needs it as the destination and none comes later ("the block at the front left, move it":
    the verb comes after, so the place is the block's). A phrase that restates the verb's
    object after a pause ("put tulip, the yellow one on the left") is a description of its
    own, said apart from the verb: its place is the thing's."""
    out: list[Chunk] = []
    for k, c in enumerate(chunks):
        prev = out[-1] if out else None
        has_put_verb = (
            put_at is not None
            and prev is not None
            and put_at < prev.start
            and not _restates_object(prev, out[:-1], put_at, pauses)
        )
        bare_place = (
            c.headless
            and not c.one  # "in the right one" names a thing (a container), not a place
            and c.location is not None
            and c.prep is not None
            and c.prep not in _STRONG_DIRECTIONS
            and c.prep_kinds & {"place", "dir"}
        )
        later_dest = any(
            "dir" in d.prep_kinds and (d.head is not None or d.pronoun) for d in chunks[k + 1 :]
        ) or (open_at is not None and open_at >= c.end)
        describes = (
            bare_place
            and prev is not None
            and prev.end == c.start
            and (prev.head is not None or prev.pronoun or isinstance(prev.qty, int))
        )  # (a count is things too: "the two on the left")
        if describes and prev is not None and prev.location is None:
            # "put the one on the left in …" describes; "put the green ones on the right" (no
            # destination after it) says where they go
            bare_one = prev.one and not prev.content_besides_pronoun
            if later_dest or not has_put_verb or bare_one or _is_place(prev, vocab, names):
                counted = c if c.rank is not None else prev  # "the second one on the right"
                out[-1] = replace(
                    _with_place(prev, c),
                    location=c.location,
                    also=c.also,
                    rank=counted.rank,
                    last=counted.last,
                    location_after_head=True,
                )
                continue
        elif (
            describes
            and prev is not None
            and (later_dest or not has_put_verb or _is_place(prev, vocab, names))
        ):
            if _crosses(prev, c):
                # "the plum at the front on the right": both directions together
                out[-1] = replace(prev, end=c.end, also=prev.location, location=c.location)
                continue
            # "the middle one at the back": one place slot; the first said is kept
            out[-1] = replace(prev, end=c.end)
            continue
        out.append(c)
    return out


def _restates_object(c: Chunk, before: list[Chunk], put_at: int, pauses: frozenset[int]) -> bool:
    """``c`` names a thing again after a pause, in a clause of no verb of its own, and the
    verb at ``put_at`` already had its object before that pause: "put tulip, the yellow one",
    "move the cup, the red one"."""
    if c.verb is not None or c.prep is not None or not (c.head is not None or c.pronoun):
        return False
    pause = max((k for k in pauses if put_at < k < c.start), default=None)
    return pause is not None and any(
        put_at < d.start and d.end <= pause and d.prep is None and (d.head or d.pronoun)
        for d in before
    )


_AXES = {"left": "y", "right": "y", "front": "x", "back": "x"}
#: the side a superlative of distance lies on: "the nearest one" is a front one, said again
_WITHIN = {"nearest": "front", "farthest": "back"}


def _crosses(a: Chunk, b: Chunk) -> bool:
    """Two single directions on different axes ("at the back" + "on the right")."""
    if a.also is not None or b.also is not None or a.rank is not None or b.rank is not None:
        return False
    x, y = _AXES.get(a.location or ""), _AXES.get(b.location or "")
    return x is not None and y is not None and x != y


def _same_head(a: Chunk, b: Chunk) -> bool:
    return a.head is not None and b.head is not None and a.head_lemma == b.head_lemma


def _one_anaphora(
    chunks: list[Chunk], resolved: list[Resolved], vocab: Vocabulary
) -> tuple[list[Chunk], list[Resolved]]:
    """ "one" stands for the last noun said before it: "wrong basket, the left one" is the left
    basket. After a directional preposition it can only stand for a container; "ones" (several)
    for a container only when no thing was named. A colour or
    size goes to a noun whose things can have it: in "the tomato on the left in the green
    basket, the big one", "big" can name a tomato, not one of two baskets of one size."""
    out_c, out_r = list(chunks), list(resolved)
    for k, c in enumerate(chunks):
        if not (c.one and c.head is None):
            continue
        found: list[int] = []
        for j in range(k - 1, -1, -1):
            a, (role, _, _) = out_c[j], out_r[j]
            if a.head is None or role in ("other", "platform", "pronoun", "none"):
                continue
            if "dir" in c.prep_kinds and role != "container":
                break
            found.append(j)
        if c.plural:
            # "put the pens in the red box, only the blue ones": several are no one container
            found = [j for j in found if out_r[j][0] != "container"] or found
        if "dir" not in c.prep_kinds and k + 1 < len(chunks) and "dir" in chunks[k + 1].prep_kinds:
            # "the green caddy, not the one in the basket, that one goes on the tray": a one
            # said with where it goes is a thing put there, never the container said before
            found = [j for j in found if out_r[j][0] != "container"] or found
        if not found:
            continue
        values = [v for v in (c.color, c.size) if v]
        fitting = [j for j in found if values and _can_carry(out_r[j].res, values, vocab)]
        if values and not fitting and vocab.described:
            # "it's in the bin. the red one then" with no red bin: "one" stands for no noun
            # said here whose things cannot be red (what was asked decides)
            continue
        a = out_c[(fitting or found)[0]]
        group = {}
        if a.prep_kinds & {"of", "source"}:
            # "of the red cups, put the left one …", "from the cups in the front row, the
            # middle one": the group said first is what the one is picked from
            group = {
                "color": c.color or a.color,
                "size": c.size or a.size,
                "row": c.row or a.row,
                "row_rank": c.row_rank if c.row else a.row_rank,
                "group": c.group | _said_of(a),
            }
        out_c[k] = replace(
            c,
            head=a.head,
            head_lemma=a.head_lemma,
            compound=a.compound,
            pronoun=False,
            one=False,
            afterthought=True,
            **group,  # type: ignore[arg-type]
        )
        out_r[k] = out_r[(fitting or found)[0]]
    return out_c, out_r


def _can_carry(res: Resolution | None, values: list[str], vocab: Vocabulary) -> bool:
    """Some thing the resolved noun names has every one of ``values`` (colour, size class)."""
    if res is None or res.kind not in ("name", "category"):
        return False
    return any(all(vocab.can_be(n, v) for v in values) for n in res.named)


def _other_appositions(
    chunks: list[Chunk], resolved: list[Resolved], anything: frozenset[str] = frozenset()
) -> tuple[list[Chunk], list[Resolved]]:
    """ "the other one, the brown basket": a bare "the other one" followed by a phrase with a
    noun is that phrase (which is then the other one). "Grey, the grey bucket": a bare
    attribute said again in the phrase after it is that phrase, said twice. So is a phrase
    whose noun names any thing ("the leftmost piece, the big orange coral", "the thing at the
    back, the lamp"): the thing the second phrase names, where the first one says it is."""
    out_c, out_r = list(chunks), list(resolved)
    k = 0
    while k + 1 < len(out_c):
        a, b = out_c[k], out_c[k + 1]
        bare = a.other and a.head is None and not a.content_besides_pronoun
        named = b.head is not None and b.verb is None and out_r[k + 1].role == "thing"
        if bare and b.head is not None and b.verb is None:
            out_c[k + 1] = replace(b, start=a.start, prep=b.prep or a.prep,
                                   prep_kinds=b.prep_kinds or a.prep_kinds, other=True)  # fmt: skip
            del out_c[k], out_r[k]
            continue
        if _said_again(a, b):
            del out_c[k], out_r[k]
            continue
        if a.head_lemma in anything and named and b.prep is None:
            qty = b.qty if b.qty is not None else a.qty
            placed = replace(_with_place(b, a), prep=a.prep, prep_kinds=a.prep_kinds, qty=qty)
            out_c[k + 1] = placed
            del out_c[k], out_r[k]
            continue
        k += 1
    return out_c, out_r


def _apart(a: Chunk, b: Chunk, ws: tuple[Word, ...]) -> bool:
    """``a`` is said before ``b`` with a pause between them and no verb of ``b``'s own."""
    return a.end <= b.start and any(w.punct for w in ws[a.end : b.start])


def _vessel_appositions(
    chunks: list[Chunk], resolved: list[Resolved], ws: tuple[Word, ...], vocab: Vocabulary
) -> tuple[list[Chunk], list[Resolved]]:
    """ "the white tub, the bait, put it on the tray": a vessel word the scene does not use,
    said on its own right before a phrase naming a loose thing, is what that thing comes in
    (as "the bait tub" is, see :func:`_resolve`): one thing, told twice, with the colour or
    size said of the vessel where the thing can have it (a colour no such thing has keeps
    the two apart: "the red tub, the bait", where no bait is red, is no bait)."""
    out_c, out_r = list(chunks), list(resolved)
    for k in range(len(out_c) - 1):
        a, b = out_c[k], out_c[k + 1]
        ra, rb = out_r[k], out_r[k + 1]
        unused = ra.res is not None and (ra.res.kind == "unknown" or ra.res.approximate)
        if not (ra.role == "container" and unused and rb.role == "thing" and rb.res is not None):
            continue
        if a.prep_kinds or b.prep_kinds or a.verb is not None or b.verb is not None:
            continue
        if a.placed or a.qty not in (None, 1) or not _apart(a, b, ws):
            continue
        said = [v for v in (a.color, a.size) if v is not None]
        if not all(any(vocab.can_be(n, v) for n in rb.res.named) for v in said):
            continue
        out_c[k + 1] = replace(
            b, start=a.start, color=b.color or a.color, size=b.size or a.size, article=a.article
        )
        del out_c[k], out_r[k]
        break
    return out_c, out_r


def _goal_said_first(
    chunks: list[Chunk], resolved: list[Resolved], ws: tuple[Word, ...]
) -> tuple[list[Chunk], list[Resolved]]:
    """ "the yellow bin, put the red cap in the yellow bin", "the green box — put the bait in
    it": a container said on its own before a command that puts a thing into it (again, or
    as "it") is the destination, said first; it is not a thing to move. What it says that
    the later phrase leaves out ("the left bin, … in the bin") is said of the destination."""
    if len(chunks) < 3:
        return chunks, resolved
    a, ra = chunks[0], resolved[0]
    if a.prep_kinds or a.verb is not None or ra.role != "container" or ra.res is None:
        return chunks, resolved
    for k in range(1, len(chunks)):
        b, rb = chunks[k], resolved[k]
        if "dir" not in b.prep_kinds or not _apart(a, b, ws):
            continue
        things = any(r.role == "thing" for r in resolved[1:k])
        again = rb.role == "container" and b.head_lemma == a.head_lemma
        said = {"color": a.color, "size": a.size, "location": a.location}
        fits = all(v is None or getattr(b, n) in (None, v) for n, v in said.items())
        if things and again and fits:
            told = _with_place(replace(b, color=b.color or a.color, size=b.size or a.size), a)
            rest = [told if j == k else c for j, c in enumerate(chunks)]
            return rest[1:], resolved[1:]
        if things and b.pronoun and not b.one and not b.plural:
            told = replace(a, start=b.start, end=b.end, prep=b.prep, prep_kinds=b.prep_kinds,
                           verb=b.verb)  # fmt: skip
            rest = [told if j == k else c for j, c in enumerate(chunks)]
            return rest[1:], [ra if j == k else r for j, r in enumerate(resolved)][1:]
        return chunks, resolved
    return chunks, resolved


def _said_again(a: Chunk, b: Chunk) -> bool:
    """``a`` is only a colour, size or place ("grey"), apart from ``b`` (a pause between),
    and ``b`` names a thing with each of them ("the grey bucket")."""
    said = {"color": a.color, "size": a.size, "location": a.location}
    return (
        a.modifiers_only
        and a.prep is None
        and not a.other
        and a.rank is None
        and b.head is not None
        and b.start > a.end
        # ("the rightmost one, in the right bin": a thing, then where it goes)
        and not (a.one and "dir" in b.prep_kinds)
        and any(said.values())
        and all(v is None or getattr(b, k) == v for k, v in said.items())
    )


_HOLDING = frozenset({"contain", "hold", "have"})  # "the box containing / that has the lemon"
_IN = frozenset({"in", "inside", "on"})


def _contents(
    chunks: list[Chunk], resolved: list[Resolved], ws: tuple[Word, ...]
) -> tuple[list[Chunk], list[Resolved]]:
    """A container told by what is in it: "the basket with the plum", "the box containing the
    lemon", "the one the egg is in"; or by what is not: "the bucket without the bottle". The
    object phrase becomes what the container holds (or lacks)."""
    out_c, out_r = list(chunks), list(resolved)
    k = 1
    while k < len(out_c):
        a, c, ra, rc = out_c[k - 1], out_c[k], out_r[k - 1], out_r[k]
        holder = ra.role == "container" or (ra.role == "none" and a.one)
        names = rc.res.named if rc.res else frozenset()
        # "into the bucket with the kiwi" brings the kiwi along when nothing else is the object
        other_object = any(
            r.role in ("thing", "pronoun", "unknown") for j, r in enumerate(out_r) if j != k
        )
        answer = not any(w.pos == "VERB" for w in ws) and "dir" not in a.prep_kinds
        with_ok = other_object or answer  # "the one with the plum" answers "which basket?"
        if holder and rc.role == "thing" and names and _holds(a, c, ws, with_ok):
            out_c[k - 1] = replace(a, end=c.end, holds=names)
            del out_c[k], out_r[k]
            continue
        if holder and rc.role == "thing" and names and c.prep == "without":
            out_c[k - 1] = replace(a, end=c.end, lacks=names)  # "the bucket without the bottle"
            del out_c[k], out_r[k]
            continue
        k += 1
    return out_c, out_r


def _conjoined(
    chunks: list[Chunk], resolved: list[Resolved], ws: tuple[Word, ...]
) -> tuple[list[Chunk], list[Resolved]]:
    """ "the lemon and the banana": two plain names joined by "and" are one phrase naming both
    (two objects when each is said in the singular)."""
    out_c, out_r = list(chunks), list(resolved)
    k = 1
    while k < len(out_c):
        a, c, ra, rc = out_c[k - 1], out_c[k], out_r[k - 1], out_r[k]
        between = [w.norm for w in ws[a.end : c.start] if not w.punct]
        plain = all(not x.content_besides_pronoun and not x.other and x.head for x in (a, c))
        if (
            between == ["and"]
            and ra.role == rc.role == "thing"
            and ra.res is not None
            and rc.res is not None
            and c.prep is None
            and plain
            and ra.res.name != rc.res.name
        ):
            res = replace(ra.res, names=ra.res.named | rc.res.named)
            singular = not a.plural and not c.plural
            merged = replace(a, end=c.end, qty=2 if singular else None, plural=True)
            out_c[k - 1], out_r[k - 1] = merged, Resolved("thing", res, None)
            del out_c[k], out_r[k]
            continue
        k += 1
    return out_c, out_r


def _holds(a: Chunk, c: Chunk, ws: tuple[Word, ...], with_ok: bool) -> bool:
    """``c`` says what is in ``a``: "with c", "containing c", "c is in"."""
    if c.prep == "with" or (c.prep == "as" and a.one):
        return with_ok  # "the basket with the plum", "the same one as the plum"
    between = ws[a.end : c.start]
    if c.prep is None and any(w.lemma in _HOLDING for w in between):
        return True
    after = ws[c.end : c.end + 3]
    return (
        c.prep is None
        and len(after) >= 2
        and after[0].lemma == "be"
        and after[1].norm in _IN
        and (len(after) == 2 or after[2].punct)
    )


def _negated_at(ws: tuple[Word, ...], cues: Cues) -> frozenset[int]:
    """Where a phrase starts right after a negation ("not green": the index of "green")."""
    return frozenset(n + 1 for n in cues.negations if n + 1 < len(ws) and not ws[n + 1].punct)


def _around_repair(chunks: list[Chunk], start: int, end: int) -> tuple[list[int], int] | None:
    """The phrases said before a self-repair marker at ``start``..``end`` (their indices, the
    last the one repaired) and the index of the phrase right after it; None unless both are
    there and next to each other."""
    before = [k for k, c in enumerate(chunks) if c.end <= start]
    after = [k for k, c in enumerate(chunks) if c.start >= end]
    if not before or not after or after[0] != before[-1] + 1:
        return None
    return before, after[0]


def _other_than_withdrawn(
    chunks: list[Chunk], resolved: list[Resolved], repairs: tuple[tuple[int, int], ...]
) -> tuple[list[Chunk], list[Resolved], Mention | None]:
    """ "the pink pacifier— no wait, the other one": a bare "the other one" said as the
    repair of a thing is another thing of that kind, not the one withdrawn; what the withdrawn
    phrase said of it (its colour, size, place) goes with it and is left out (the Mention
    returned, None when no such repair was said)."""
    out_c, out_r = list(chunks), list(resolved)
    left_out: list[Mention] = []
    for start, end in repairs:
        around = _around_repair(out_c, start, end)
        if around is None:
            continue
        before, j = around
        k = before[-1]
        a, b, (role, res, said) = out_c[k], out_c[j], out_r[k]
        bare = b.other and b.headless and not b.content_besides_pronoun and b.prep is None
        if not bare or a.head is None or role != "thing" or a.prep is not None:
            continue
        left_out.append(_mention(a, res, said))
        unplaced = replace(a, location=None, also=None, rank=None, row=None, row_rank=None)
        out_c[k] = replace(unplaced, end=b.end, color=None, size=None, other=True)
        del out_c[j], out_r[j]
    return out_c, out_r, left_out[0] if len(left_out) == 1 else None


def _self_repairs(
    chunks: list[Chunk],
    resolved: list[Resolved],
    repairs: tuple[tuple[int, int], ...],
    negated: frozenset[int] = frozenset(),
    place_nouns: frozenset[str] = frozenset(),
) -> tuple[list[Chunk], list[Resolved]]:
    """Fold each phrase said right after a self-repair marker into the phrase before it,
    unless that phrase was negated ("not green, sorry, the big one": the second replaces it).
    "the other end" (side) there is the side opposite the one withdrawn ("the far left— no,
    the other end"); a bare place said right after it says that side again ("…, the far
    right") and is folded in too."""
    out_c, out_r = list(chunks), list(resolved)
    for start, end in repairs:
        around = _around_repair(out_c, start, end)
        if around is None:
            continue
        before, j = around
        k = before[-1]
        a, b = out_c[k], out_c[j]
        if a.start in negated:
            continue
        if j + 1 < len(out_c) and b.article is None and _said_twice(a, out_c[j + 1]):
            # "the tray, no basket, the tray": the phrase said again after the repair is
            # what is meant; "no" denies the bare noun between, it repairs nothing
            del out_c[j : j + 2], out_r[j : j + 2]
            continue
        if _other_end(b, place_nouns) and a.location in _OPPOSITE:
            b = replace(b, head=None, head_lemma=None, other=False,
                        location=_OPPOSITE[a.location or ""], rank=a.rank)  # fmt: skip
            out_r[j] = Resolved("none", None, None)
            nxt = j + 1
            if nxt < len(out_c) and _bare_place(out_c[nxt]) and out_c[nxt].start <= b.end + 1:
                b = replace(b, end=out_c[nxt].end)  # "…, the far right": the same side
                del out_c[nxt], out_r[nxt]
            out_c[j] = b
        if _only_count(b) and out_r[k].role != "thing":
            # "two red cups into the bin... actually make that three": a number counts the
            # things, never where they go
            things = [i for i in before if out_r[i].role == "thing"]
            if things and out_c[things[-1]].start not in negated:
                k = things[-1]
                a = out_c[k]
        restated = _restate(a, out_r[k], b, out_r[j])
        role = out_r[j].role
        if restated is None and role in ("thing", "container") and out_r[k].role != role:
            # "the lime into the left bucket, actually make that the lemon": the thing said
            # after the destination restates the thing, the last phrase of its own role
            same = [i for i in before if out_r[i].role == role and out_c[i].start not in negated]
            if same and b.prep is None:
                k = same[-1]
                restated = _restate(out_c[k], out_r[k], b, out_r[j])
        if restated is None:
            continue
        out_c[k], out_r[k] = restated
        del out_c[j], out_r[j]
    return out_c, out_r


def _said_twice(a: Chunk, c: Chunk) -> bool:
    """``c`` says ``a``'s noun again, with nothing of its own ("the tray", after "the tray")."""
    return (
        a.head_lemma is not None
        and c.head_lemma == a.head_lemma
        and c.prep in (None, a.prep)
        and (c.color, c.size, c.location, c.qty) == (a.color, a.size, a.location, a.qty)
    )


def _only_count(c: Chunk) -> bool:
    """A phrase that says a number and nothing else ("three", "just one")."""
    return (
        c.qty is not None
        and c.head is None
        and not c.pronoun
        and c.prep is None
        and c.color is None
        and c.size is None
        and not c.placed
    )


def _other_end(c: Chunk, place_nouns: frozenset[str]) -> bool:
    """ "the other end", "the other side": a place opposite one said before, no thing."""
    return c.other and c.head_lemma in place_nouns and not c.placed and c.color is None


def _bare_place(c: Chunk) -> bool:
    """A place said alone, with no noun, count or preposition ("the far right")."""
    return c.headless and not c.one and c.prep is None and c.qty is None and c.placed


def _restate(
    a: Chunk,
    ra: Resolved,
    b: Chunk,
    rb: Resolved,
) -> tuple[Chunk, Resolved] | None:
    """``b`` said again in place of ``a``, or ``None`` when ``b`` is no restatement of it."""
    said = (
        b.color
        or b.size
        or b.location
        or b.qty is not None
        or b.head is not None
        or b.rank is not None
        or b.row is not None
    )
    bare_pronoun = b.pronoun and not b.one and b.head is None
    if not said or bare_pronoun:
        return None  # "put the apples, sorry, them": nothing restated
    if b.verb is not None and (a.verb is None or a.verb.lemma != b.verb.lemma):
        return None  # a new clause governed by another verb
    placed = bool(b.prep_kinds & {"dir", "place"})
    if b.head is not None and rb.role == "other" and b.prep is not None and not placed:
        return None  # "three tarts, um, for the party": what they are for, no thing
    if b.head is not None and a.head is not None and b.head_lemma != a.head_lemma:
        if b.prep is not None and placed != bool(a.prep_kinds & {"dir", "place"}):
            return None  # "the apple, sorry, into the box": another role, no restatement
        if {ra[0], rb[0]} == {"thing", "container"}:
            return None  # "the apple, I mean the box": an object, then where it goes
        keep = b if b.prep is not None else replace(b, prep=a.prep, prep_kinds=a.prep_kinds)
        return replace(keep, start=a.start, verb=a.verb), rb  # a new noun: the phrase anew
    if b.head is not None and a.head is None and placed and not a.prep_kinds & {"dir", "place"}:
        return None
    if b.head is not None and not (b.pronoun or b.afterthought) and a.head is not None:
        # "the torch on the left, no wait, the black torch": a whole noun phrase said again
        # is the phrase anew; what the withdrawn one said of the thing (its place) goes with
        # it. A phrase without its noun ("…, sorry, on the left", "the red, no, the green
        # ones", "or rather the green one": its noun taken from the phrase before) restates
        # only what it says.
        keep = b if b.prep is not None else replace(b, prep=a.prep, prep_kinds=a.prep_kinds)
        return replace(keep, start=a.start, verb=a.verb), rb
    color, size = b.color or a.color, b.size or a.size
    if _says_again_only_part(a, b):
        # "the small white chalk, no, the white one": what the repair says again unchanged
        # cannot be what it repairs; the modifier it leaves out is withdrawn
        color, size = b.color, b.size
    merged = replace(
        a,
        end=b.end,
        head=b.head or a.head,
        head_lemma=b.head_lemma if b.head is not None else a.head_lemma,
        compound=b.compound if b.head is not None else a.compound,
        pronoun=a.pronoun and b.head is None,
        one=a.one and b.head is None,
        color=color,
        size=size,
        location=a.location,
        location_after_head=a.location_after_head,
        qty=b.qty if b.qty is not None else a.qty,
        article=a.article or b.article,
        plural=b.plural if b.head is not None or b.one else a.plural,
        other=a.other or b.other,
    )
    merged = _place_restated(merged, a, b)
    return merged, (rb if b.head is not None and a.head is None else ra)


def _says_again_only_part(a: Chunk, b: Chunk) -> bool:
    """The repair ``b`` says again some of the colour and size ``a`` said, each as it was,
    and changes neither ("the small white chalk, no, the white one"), nor anything else of
    the thing (a number, a place)."""
    same = (b.color is not None and b.color == a.color) or (b.size is not None and b.size == a.size)
    changed = b.color not in (None, a.color) or b.size not in (None, a.size)
    fewer = (a.color is not None and b.color is None) or (a.size is not None and b.size is None)
    other = b.qty is not None or b.placed or (b.head is not None and b.head_lemma != a.head_lemma)
    return same and fewer and not changed and not other


def _place_restated(merged: Chunk, a: Chunk, b: Chunk) -> Chunk:
    """``merged`` with the place of ``a`` said again by ``b``: a direction said replaces
    the direction, a rank the rank ("second from the left— no, third": counted from the
    side said before), a row the row; what ``b`` does not say stays ``a``'s."""
    out = merged
    if b.location is not None:
        out = replace(
            out, location=b.location, location_after_head=b.location_after_head,
            also=b.also if b.rank is not None or b.also is not None else a.also,
        )  # fmt: skip
    if b.rank is not None:
        out = replace(out, rank=b.rank, last=b.last)
    if b.row is not None:
        out = replace(out, row=b.row, row_rank=b.row_rank)
    return out


def _not_negated(
    chunks: list[Chunk], ws: tuple[Word, ...], negations: tuple[int, ...], words: EnglishWords
) -> set[int]:
    """Indices of the chunks to keep: what the user rejects ("not the red ones, the green
    ones", "not the red ones" alone) is left out (the first phrase after a negation in the
    same clause); a denied command ("don't put the lemon in the box", "never move …") is
    left out whole, up to the end of its clause."""
    negated: set[int] = set()
    for n in negations:
        if ws[n].pos == "INTJ" and n + 1 < len(ws) and ws[n + 1].pos == "DET":
            # "no the blue net" (speech typed without its comma): "no" answers what was said,
            # it denies no phrase ("no" before "the" is never the determiner "no")
            continue
        end = _denied_clause(ws, n, words)
        for k, c in enumerate(chunks):
            if c.start > n and not any(ws[j].punct for j in range(n, c.start)):
                negated.add(k)
                if end is None:
                    break
                negated.update(j for j, d in enumerate(chunks) if n < d.start < end)
                break
    return {k for k in range(len(chunks)) if k not in negated}


_DEMONSTRATIVES = frozenset({"that", "this", "those", "these"})


def _pointer_replaced(chunks: list[Chunk], keep: set[int], ws: tuple[Word, ...], k: int) -> bool:
    """The rejected chunk ``k`` only points back ("the big diaper, no, not that one, the small
    one"): with a phrase said before it and one after it, it withdraws the one before, which
    the one after replaces; it leaves nothing else out."""
    c = chunks[k]
    said = (c.color, c.size, c.location, c.rank, c.row)
    if any(v is not None for v in said) or ws[c.start].norm not in _DEMONSTRATIVES:
        return False
    if any(ws[i].pos == "NOUN" for i in range(c.start, c.end)):
        return False  # ("not that basket": a noun of its own; "one" takes one said before)
    return any(j in keep for j in range(k)) and any(j in keep for j in range(k + 1, len(chunks)))


def _held_by_rejected(
    chunks: list[Chunk], resolved: list[Resolved], keep: set[int], ws: tuple[Word, ...]
) -> dict[int, int]:
    """Each rejected phrase followed, in the same stretch of speech, by a container it is in
    ("not the one sitting in the tray, …", "the crumpet on the counter, not the crumpet in the
    basket"): the rejected chunk's index -> the container's. Where the thing kept goes is
    said elsewhere or asked, never the container the rejected one lies in."""
    out: dict[int, int] = {}
    for k in range(len(chunks) - 1):
        j = k + 1
        if k in keep or j not in keep or resolved[j].role != "container":
            continue
        c, d = chunks[k], chunks[j]
        if d.prep not in ("in", "inside", "on") or any(
            ws[i].punct or ws[i].pos == "CONJ" for i in range(c.end, d.start)
        ):
            continue
        if resolved[k].role in ("thing", "pronoun", "unknown", "none"):
            out[k] = j
    return out


def _rejected(
    rejected: list[tuple[Chunk, Resolution | None]], held_in: dict[int, Mention]
) -> Mention:
    """What the one rejected phrase leaves out, with the container it was said to be in."""
    c, res = rejected[0]
    found = _mention(c, res, None)
    within = held_in.get(id(c))
    return found if within is None else replace(found, within=within)


def _contrasted(chunks: list[Chunk], resolved: list[Resolved], keep: set[int], k: int) -> bool:
    """The rejected chunk ``k`` names the kind of a thing kept before it ("the blue capacitor,
    not the big one"): a contrast within that kind, not a thing withdrawn for another."""
    head = chunks[k].head_lemma
    return head is not None and any(
        j in keep and resolved[j].role == "thing" and chunks[j].head_lemma == head for j in range(k)
    )


def _denied_clause(ws: tuple[Word, ...], n: int, words: EnglishWords) -> int | None:
    """Where the clause of a denied command ends ("don't | put the lemon in the box |, …"),
    or None when the negation is not on a verb of moving ("not the red ones")."""
    k = n + 1
    while k < len(ws) and k <= n + 3 and (ws[k].qualifier or ws[k].lemma in _DENY_FILLERS):
        k += 1
    if k >= len(ws) or ws[k].pos != "VERB":
        return None
    if ws[k].lemma not in words.sort_verbs and ws[k].lemma not in words.put_verbs:
        return None
    end = k + 1
    while end < len(ws) and not ws[end].punct and ws[end].pos != "CONJ":
        end += 1
    return end


_DENY_FILLERS = frozenset({"do", "not", "ever", "you", "please"})


def _antecedent_of_denied(
    chunks: list[Chunk],
    resolved: list[Resolved],
    keep: set[int],
    ws: tuple[Word, ...],
    negations: tuple[int, ...],
    words: EnglishWords,
) -> tuple[list[Chunk], list[Resolved]]:
    """ "Don't put the lemon in the box, put it in the basket": "it" is what the denied
    command was about (its place was denied, not the thing)."""
    denied = [
        k
        for k, c in enumerate(chunks)
        if k not in keep
        and resolved[k].role in ("thing", "unknown")
        and any(n < c.start and (_denied_clause(ws, n, words) or 0) > c.start for n in negations)
    ]
    if not denied:
        return chunks, resolved
    source = denied[0]
    out_c, out_r = list(chunks), list(resolved)
    for k in sorted(keep):
        c = chunks[k]
        if k > source and _bare_pronoun(c) and not c.prep_kinds:
            a = chunks[source]
            out_c[k] = replace(
                a, start=c.start, end=c.end, verb=c.verb, prep=c.prep, prep_kinds=c.prep_kinds
            )
            out_r[k] = resolved[source]
            break
    return out_c, out_r


def _is_place(c: Chunk, vocab: Vocabulary, names: NameResolver) -> bool:
    """A destination-like phrase: after a directional preposition or headed by a container."""
    if c.prep_kinds & {"dir", "place"}:
        return True
    return _resolve(c, vocab, names)[0] in ("container", "platform")


def _resolve(c: Chunk, vocab: Vocabulary, names: NameResolver) -> Resolved:
    if c.pronoun or c.head is None:
        return Resolved("none" if c.one or not c.pronoun else "pronoun", None, None)
    lemma = c.head_lemma or c.head.lemma
    if c.compound:
        phrase = f"{c.compound[-1]} {lemma}"
        joint = names.resolve(phrase, vocab)
        nearest = joint.approximate and joint.container  # "ink bottle": only the nearest bowl
        if joint.kind in ("name", "category", "platform") and not nearest:
            return Resolved(_role(joint, names, lemma), joint, phrase)
        if names.is_everything_word(lemma) and lemma not in vocab.names:
            # "the blue brace thing": a word for any object after a thing's name is that thing
            thing = names.resolve(c.compound[-1], vocab)
            if thing.kind == "name" and not thing.container:
                return Resolved("thing", thing, c.compound[-1])
        if names.is_measure_word(lemma) and lemma not in vocab.names:
            # "the gauze roll", "a soap bar": a measure noun after a thing's name is that
            # thing (as "a roll of gauze" is); the user's word is the thing's
            thing = names.resolve(c.compound[-1], vocab)
            if thing.kind in ("name", "category") and not thing.container:
                return Resolved("thing", thing, c.compound[-1])
    res = names.resolve(lemma, vocab)
    if res.kind == "unknown" and lemma != c.head.norm:
        alt = names.resolve(c.head.norm, vocab)
        if alt.kind in ("name", "category"):
            res = alt
    placed = bool(c.prep_kinds & {"dir", "place"})
    lacking = res.kind == "unknown" or res.approximate  # ("bottle": no bottle, the nearest box)
    if lacking and c.compound and not (placed and names.is_container_word(lemma)):
        # "the highlighter pen", "the spray bottle": a head the scene lacks after a thing's
        # name is said of that thing (not where things go: "into the fruit bowl")
        thing = names.resolve(c.compound[-1], vocab)
        if thing.kind in ("name", "category") and not thing.container:
            return Resolved("thing", thing, c.compound[-1])
    if c.compound and res.container and not placed and lemma not in vocab.names:
        # "the wasabi dish" where the scene has a "wasabi" and a bowl: a vessel word the
        # scene does not use, after a loose thing's own name, is that thing (not where things
        # go: "into the fruit bowl"; "the apple basket" says the scene's own word)
        thing = names.resolve(c.compound[-1], vocab)
        if thing.kind == "name" and not thing.container:
            return Resolved("thing", thing, c.compound[-1])
    return Resolved(_role(res, names, lemma), res, c.head.text.lower())


def _role(res: Resolution, names: NameResolver, lemma: str) -> Role:
    if res.kind == "platform":
        return "platform"
    if res.kind in ("name", "category"):
        return "container" if res.container else "thing"
    if res.kind == "unknown":
        return "container" if names.is_container_word(lemma) else "unknown"
    return "other"


def _merge(a: Chunk, b: Chunk) -> Chunk:
    # "second float from the left, the yellow one": a rank said in a phrase apart from the
    # colour or size is counted among the things of the kind
    apart = _rank_apart_from(a, b) or _rank_apart_from(b, a)
    # "the middle tag, the white one": the middle is of what its own phrase says (the tags),
    # the colour said after it is of the one it picks, never of that group
    middle_of = _said_of(a) if _middle_of_what_it_says(a) and b.afterthought else None
    if b.afterthought and a.location is not None and _WITHIN.get(a.location) == b.location:
        b = replace(b, location=None)  # "the one closest to you, the near one": said again
    if b.afterthought:  # "the big red apple …, the small one": said last, it wins
        a = replace(
            a,
            color=b.color or a.color,
            size=b.size or a.size,
            location=b.location or a.location,
            also=b.also if b.location else a.also,
            rank=b.rank if b.location else a.rank,
        )
    if (
        a.location is not None
        and b.location is not None
        and a.also is None
        and b.also is None
        and a.rank is None
        and b.rank is None
        and _AXES.get(a.location, "") != _AXES.get(b.location, "")
        and {a.location, b.location} <= _AXES.keys()
    ):
        # "they're all in front, the one on the far left": both directions together
        a = replace(a, also=a.location, location=b.location)
    own = a.location is not None
    if own and _counts_from_side(a, b):
        # "the soda on the right, the second one": a rank said apart from a side counts
        # from that side ("the last one" from the other end)
        side = _OPPOSITE[a.location or ""] if b.last else a.location
        a = replace(a, location=side, rank=b.rank)
    elif not own and _counts_from_side(b, a):
        # "the second soda, from the right": the side said after the rank
        b = replace(b, location=_OPPOSITE[b.location or ""] if a.last else b.location)
        b = replace(b, rank=a.rank)
    ranked = a if own or (b.location is None and b.rank is None) else b
    qty = a.qty if a.qty is not None else b.qty
    if qty is None and _bare_pronoun(a) and not a.plural and b.headless and not b.plural:
        qty = 1  # "the one at the back right, put it in the tray": "it" is one thing
    if b.afterthought and not b.plural and (b.article is not None or b.one) and b.qty is None:
        qty = 1  # "the apples, the right one", "carabiner, orange one": said last, one of them
    article = a.article
    if article is None and a.plural and b.afterthought and b.plural and b.article == "the":
        article = "the"  # "napkins, please, the red ones": the definite plural said last
    return replace(
        a,
        article=article,
        color=a.color or b.color,
        size=a.size or b.size,
        location=a.location or b.location,
        also=a.also if own else b.also,
        # a rank goes with the side it counts from; with no side said, the one said stands
        # ("the second soda, the red one", "the soda, the last one")
        rank=ranked.rank,
        last=ranked.last,
        rank_apart=a.rank_apart or b.rank_apart or apart,
        row=a.row or b.row,
        row_rank=a.row_rank if a.row else b.row_rank,
        qty=qty,
        other=a.other or b.other,
        group=a.group | b.group | (middle_of or frozenset()),
        afterthought=a.afterthought or middle_of is not None,
        holds=a.holds or b.holds,  # "the bucket, the one with the bottle"
        vacant=a.vacant or b.vacant,  # "the bucket, the empty one"
        lacks=a.lacks | b.lacks,
    )


def _rank_apart_from(ranked: Chunk, described: Chunk) -> bool:
    """``ranked`` says a rank and no colour or size, ``described`` a colour or size and no
    rank."""
    return (
        ranked.rank is not None
        and ranked.color is None
        and ranked.size is None
        and described.rank is None
        and (described.color is not None or described.size is not None)
    )


def _counts_from_side(a: Chunk, b: Chunk) -> bool:
    """``a`` says a side of the table and no rank, ``b`` a rank and no side of its own."""
    return (
        a.location in _SIDES
        and a.also is None
        and a.rank is None
        and b.rank is not None
        and b.location is None
        and b.row is None
    )


_SIDES = frozenset({"left", "right"})


def _mention(c: Chunk | None, res: Resolution | None, word: str | None) -> Mention:
    if c is None:
        return Mention()
    name: str | None = None
    names: frozenset[str] = frozenset()
    unknown: str | None = None
    if res is not None and res.kind in ("name", "category", "platform"):
        name, names = res.name, res.names
    elif res is not None and res.kind == "unknown":
        unknown = res.unknown
    # "the second apple" with no side: counted from the left, as the confirmation then says
    # ("the last one": the first from the right)
    side = "right" if c.last else "left"
    location = c.location if c.location is not None or c.rank is None else side
    return Mention(
        name=name,
        names=names,
        word=word,
        color=c.color,
        size=c.size,  # type: ignore[arg-type]
        location=location,  # type: ignore[arg-type]
        unknown_name=unknown,
        also=c.also,  # type: ignore[arg-type]
        rank=c.rank if location is not None else None,
        row=c.row,  # type: ignore[arg-type]
        row_rank=c.row_rank,
        other=c.other,
        holds=c.holds,
        vacant=c.vacant,
        lacks=c.lacks,
        rank_apart=c.rank_apart and c.rank is not None and location is not None,
        # "the middle blue toothbrush": the colour said with "middle" names the group it is
        # the middle of (two blue ones have none), as "the middle one of the blue ones" does
        group=c.group | (_said_of(c) if _middle_of_what_it_says(c) else frozenset()),
    )


def _middle_of_what_it_says(c: Chunk) -> bool:
    """ "The middle blue toothbrush": "middle" before the colour and noun picks among what they
    name. Not "the red cup in the middle" (the one in the middle, which is red), nor a group
    named apart ("the middle one of the red ones"), nor a word said as an afterthought."""
    return (
        c.location == "middle"
        and not c.location_after_head
        and c.head is not None
        and not c.pronoun
        and not c.afterthought
        and not c.group
    )


_INSIDE = ("in", "inside", "into")
_POINTERS = ("it", "there", "them", "that", "this", "here")


def _container_pointer(ws: tuple[Word, ...]) -> str | None:
    """A question about some container's contents with the container left unsaid: the pronoun
    of "in it" / "in there", or "inside" / "in" ending the clause ("what's inside?")."""
    for a, b in pairwise(ws):
        if a.norm in _INSIDE and b.norm in _POINTERS:
            return f"{a.norm} {b.norm}"
    for k, w in enumerate(ws):
        ends_clause = k + 1 == len(ws) or ws[k + 1].punct
        if w.norm in _INSIDE and ends_clause and k > 0:
            return w.norm
    return None


def _pointed_goal(ws: tuple[Word, ...], words: EnglishWords) -> int | None:
    """Where "there" follows a directional preposition ("put it in there", "over there"): a
    container pointed at and not named."""
    norms = tuple(w.norm for w in ws)
    for k in range(1, len(ws)):
        if norms[k] == "there" and words.directional.at(norms, k - 1) is not None:
            return k
    return None


def _number(c: Chunk | None) -> bool | None:
    """The object phrase's number: "the tomato", "the red one" one; "the tomatoes", "them"
    several; a phrase with no noun or pronoun ("on the left") says nothing."""
    if c is None or (c.head is None and not c.pronoun):
        return None
    return c.plural


def _where_number(
    number: bool | None, ws: tuple[Word, ...], cues: Cues, words: EnglishWords
) -> bool | None:
    """The number a where-question asks for: the copula right after "where" says it where the
    phrase says none ("where is the small?": one), and "are" says several where a learner's
    noun says one ("where are the brush?": every one is told, which answers either)."""
    at = cues.interrogative_at
    if cues.interrogative != "where" or at is None or at + 1 >= len(ws):
        return number
    be = ws[at + 1].norm
    if be in words.plural_be and not number:
        return True
    if be in words.singular_be and number is None:
        return False
    return number


def _indefinite(c: Chunk | None, qty: Quantity | None) -> bool:
    """ "a white sock", "an apple", "one glove", "a pink one": a single object of a kind, not a
    particular one ("the white sock", "the one on the left", "one of them" are particular).
    "One of the red chilies" is any one of those (a number of one said of a plural noun)."""
    if c is not None and c.plural and c.qty == 1 and qty == 1 and c.head is not None:
        return not c.pronoun and c.location is None and c.rank is None and c.row is None
    if c is None or c.plural or qty not in (None, 1):
        return False
    if c.head is None or c.pronoun:
        # "a pink one then" (an answer: no number of its own): "one" with "a" is as
        # indefinite as the noun it stands for
        return c.one and c.article == "a" and c.qty in (None, 1)
    if qty != 1:
        return False
    return c.article == "a" or (c.article is None and c.qty == 1)


def _articles_dropped(dest: Found | None) -> bool:
    """The destination is a bare singular noun ("wedge to tray", "cup in box"): the user drops
    the articles a noun needs, so a bare object noun said with it is a singular one too."""
    if dest is None:
        return False
    c = dest[0]
    return c.head is not None and c.article is None and not c.plural and not c.pronoun


def _qty(
    c: Chunk | None, res: Resolution | None, no_default: bool, articles_dropped: bool = False
) -> Quantity | None:
    if c is None:
        return None
    if c.qty is not None:
        return c.qty
    if c.location == "ends" and c.plural and c.rank is None:
        return 2  # "the ones at each end": one at either end
    said = c.article is not None or c.content_besides_pronoun
    if not no_default and c.one and c.head is None and not c.plural and said:
        # "put the middle one in the box", and clipped: "second one from the left, in the
        # box", "middle one into the bucket": "one" is one object
        return 1
    if not no_default and c.rank is not None and c.head is None and not c.plural and said:
        # "the third from the right (in the front row)": a headless ordinal is one object,
        # as "the third one from the right" is
        return 1
    placed = c.location is not None or c.rank is not None  # (a row is a group: all of it)
    if not no_default and c.plural and c.article == "the" and c.head is not None and not placed:
        # "the white mugs": every one that fits ("the grapes on the right" may be one bunch
        # of grapes: how many is asked)
        return "all"
    if no_default or c.head is None or c.pronoun or c.plural:
        return None
    open_number = c.article == "some"  # "some nigiri", "some bread": a mass or a plural
    if (
        c.article is not None
        and not open_number
        and res is not None
        and res.kind
        in (
            "name",
            "category",
            "unknown",
        )
    ):
        return 1
    if c.article is None and (c.color or c.size) and res is not None and res.kind == "name":
        # a bare singular narrowed by a colour or size is a clipped "the small bone" ("Small
        # bone.", "red cup in the bin"): one; a bare noun alone may be a mass or a kind
        # ("garlic in the bin", "corn, please"): how many stays asked
        return 1
    if c.article is None and articles_dropped and res is not None and res.kind == "name":
        # "wedge to tray" (no article anywhere): a clipped "the wedge to the tray", one; with
        # its own article the destination shows the bare noun is meant bare ("glue to the bin")
        return 1
    if (c.rank is not None or c.last or c.location is not None) and res is not None:
        # "second pen from the right into the box", "middle flask onto the tray", "flask on
        # the far right": an ordinal or a place picks one, as a colour does
        return 1 if res.kind == "name" else None
    return None
