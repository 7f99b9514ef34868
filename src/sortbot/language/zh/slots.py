"""Slot filling: labelled tokens to a :class:`Parse` (the second half of ``parse``).

Noun phrases (attributes, numerals, demonstratives, 的, a head noun, a closing postposition)
are chunked left to right, and each gets a role from what precedes it in its clause: after
把 or a taking verb (拿, 要) it is the object; after a destination marker (到, 进, 放到) the
destination; after a placing verb without a marker (放右边) the destination when it is a
container, a place or a bare location, else the object. Without such a cue the phrase's head
decides: containers and bare locations (右边, 左边那个) are destinations, everything else the
object. In a question the platform or a container with a postposition (桌子上, 篮子里) is the
place asked about (``ask_location``); a bare 里面 (里面有什么) points at a container not yet named.

A demonstrative or a count after a noun opens the next phrase (桌上|这仨: the platform is where
the three are); a singular demonstrative with a measure word (那颗大的, 这辆车, 红的那个) is
one object, unless a number says otherwise. After a bare count, a place-only thing phrase
(一个，最右边那个) says which objects, not where they go. A self-repair (a dash, or a clause
that only retracts: 黄色的车——哦不，蓝色的车) makes what follows win over what came before
in the same role, and is not a correction of the robot's last turn.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from itertools import pairwise
from typing import Literal

from sortbot.language.base import Interrogative, Mention, Quantity, Token, Vocabulary
from sortbot.language.text import is_han
from sortbot.language.zh.labels import L, Label
from sortbot.language.zh.names import PLATFORM, Attr, AttrKind, Ref, Resolver, describe
from sortbot.language.zh.numerals import Reading
from sortbot.language.zh.wordlists import WordLists

Role = Literal["obj", "dest", "ask"]
Ctx = Literal["obj", "dest", "put"] | None
#: Places said as a distance from the robot (最近的, 近一点): the superlative picks one.
_BY_DISTANCE = frozenset({"nearest", "farthest"})
#: Most unknown words reported (a garbage input must not produce a garbage reply).
MAX_UNKNOWN = 8
#: 另 / 另外 / 另一边: "the other".
_OTHER = "另"
_PHRASE = frozenset({L.WORD, L.NUM, L.ALL, L.DE, L.DEG, L.DEM, L.MW, L.POST})
_NAMED = ("name", "category", "platform")


@dataclass
class _Phrase:
    """A noun phrase being read (mutable, local to one ``fill`` call)."""

    ctx: Ctx
    attrs: list[Attr] = field(default_factory=list)
    ref: Ref | None = None
    qty: Reading | None = None
    all_strong: bool = False
    all_weak: bool = False
    post: bool = False
    modifier: bool = False  # closed by a postposition and followed by 的: 篮子里的苹果
    last_word: bool = False  # the previous token was a noun/attribute word of this phrase
    one: bool = False  # a singular demonstrative (那个, 这辆, 那颗): one object, unless counted
    nominal: bool = False  # has 的 or a demonstrative: 右边那个 is a thing, 右边 may be a place
    epoch: int = 0  # self-repairs before the phrase (黄色的车——哦不，蓝色的车): later ones win
    group: bool = False  # 两个橙子里: the group a partitive picks from (its count is the group's)
    pick: bool = False  # 两个橙子里|近一点的那个: the one picked from the group before it
    topic: bool = False  # 两个红线团，比较小的那个…: a counted clause alone, the group picked from
    other: bool = False  # 另一根香蕉, 另外那个: not the one meant so far
    most: bool = False  # a size superlative (最大的): one object
    also: bool = False  # 绿的那个也要: one more of those meant, not a narrowing
    there: bool = False  # 桌上那个: "that one" right after a place (one, when said alone)
    only: bool = False  # said after 只要 / 只拿 (樱桃，不过只要红的): every one of those
    ba: bool = False  # the object of 把 (把火龙果放进篮子里): definite, its number unsaid
    inside: bool = False  # closed by 里 / 里面 (篮子里, 红色的那个里面): the inside of a thing
    joined: bool = False  # joined to the phrase before or after it by "and" (蛋挞同月饼)
    pointed: bool = False  # after a bare 这 / 那 pointing (那黑哑铃): one, when it names a kind
    pair: bool = False  # counted in pairs (那双, 一双): one pair
    do: bool = False  # after 整 / 弄 (do_verbs): a bare description is what is taken (整棕的)
    withdrawn: bool = False  # said before a clause that only takes back (右边——不对，左边那只)

    @property
    def empty(self) -> bool:
        return not (self.attrs or self.ref or self.qty is not None or self.all_strong
                    or self.all_weak or self.other or self.there)  # fmt: skip

    @property
    def bare(self) -> bool:
        """Only a quantity / all: no noun, no attribute."""
        return self.ref is None and not self.attrs


@dataclass(frozen=True)
class Slots:
    sort_cue: bool
    interrogative: Interrogative | None
    obj: Mention
    qty: Quantity | None
    dest: Mention
    ask_location: Mention | None
    affirm: bool | None
    any_choice: bool
    correction: bool
    unknown: tuple[str, ...]
    plural: bool | None = None
    exclude: Mention | None = None
    either_number: bool = False
    #: ``qty`` is "all" only as a tidying verb's default (收起来): a place read later that
    #: singles one out (离你最近的) says one
    tidy_default: bool = False
    indefinite: bool = False
    pair: bool = False


#: Words that make a noun phrase plural (这些苹果, 孩子们, 那几个).
_PLURAL_MARKS = ("些", "们", "几")


def _plural(phrases: Sequence[_Phrase], tokens: Sequence[Token]) -> bool | None:
    """The object phrase's number: plural when counted above one, said with 都/所有 or a plural
    mark; otherwise singular (a bare noun is unmarked in Chinese, and a question about it,
    苹果在哪儿, is about one); None without an object phrase."""
    if not phrases:
        return None
    counted = any(
        ph.all_strong or ph.all_weak or (isinstance(ph.qty, int) and ph.qty > 1) for ph in phrases
    )
    marked = any(m in t.text for t in tokens for m in _PLURAL_MARKS)
    # 柠檬和墨鱼在哪里: two kinds joined are two things at least
    kinds = {ph.ref.key for ph in phrases if ph.ref is not None and ph.ref.kind == "name"}
    return counted or marked or len(kinds) > 1


def _either_number(phrases: Sequence[_Phrase], tokens: Sequence[Token]) -> bool:
    """把火龙果 / 把白碟子: the object of 把 is definite, and a bare noun says no number (the
    one, or all of them); a count, a plural mark, a demonstrative or a superlative says it."""
    return (
        _plural(phrases, tokens) is False
        and any(ph.ba and ph.ref is not None and ph.ref.kind == "name" for ph in phrases)
        and not any(ph.one or ph.most or ph.there or ph.qty is not None for ph in phrases)
    )


def fill(
    tokens: Sequence[Token],
    labels: Sequence[Label],
    vocab: Vocabulary,
    resolver: Resolver,
    lists: WordLists,
) -> Slots:
    """The slots of one utterance."""
    labels = _deferred(tokens, _thought_aloud(tokens, _wondered_where(tokens, labels)), lists)
    tokens, labels = _without_hesitations(tokens, labels)
    tokens, labels = _implied_group(tokens, labels, vocab, resolver)
    live = [lab for lab in labels if not lab.negated]
    asking_cue = any(
        lab.label is L.ASK and not _opens_request(tokens, labels, i, lists)
        for i, lab in enumerate(labels)
        if not lab.negated
    )
    questioned = any(lab.label is L.Q for lab in live)
    sort_cue = not asking_cue and any(
        lab.label in (L.PICK, L.PUT)
        and not lab.negated
        and not (questioned and _stative(tokens, i))  # 篮子里装了什么: a state, not a command
        for i, lab in enumerate(labels)
    )
    interrogative = _interrogative(tokens, labels, lists, sort_cue, asking_cue)
    asking = interrogative is not None and not sort_cue

    phrases, unknown, repairs = _chunk(tokens, labels, vocab, resolver, lists)
    phrases = _unsaid(phrases)
    phrases = phrases if sort_cue else _restated(phrases)
    roles: dict[Role, list[_Phrase]] = {"obj": [], "dest": [], "ask": []}
    content = sum(1 for lab in live if lab.label not in (L.PUNCT, L.QUAL, L.FUNC, L.DE))
    for ph in phrases:
        # 蛋挞同月饼: a noun joined by "and" to a thing of the table's names a thing too
        listed = ph.joined and any(
            o.joined and o.ref is not None and o.ref.kind == "name" for o in phrases
        )
        if (
            ph.ref is not None
            and ph.ref.kind == "unknown"
            and not (listed or _on_topic(ph, sort_cue, asking))
        ):
            unknown.append(ph.ref.word)
            ph.ref = None
        if ph.empty or (
            ph.bare
            and ph.qty is None
            and not (ph.all_strong or ph.there or sort_cue)
            and content > 1
        ):
            continue  # a lone 都 in an off-topic sentence says nothing
        absent_container = (
            asking
            and ph.post
            and ph.ref is not None
            and ph.ref.kind == "unknown"
            and resolver.container_word(ph.ref.word)
        )
        # 碗里有几个苹果 with no bowl here: the container asked about, not the thing counted
        role = "ask" if absent_container else _role(ph, asking, vocab, sort_cue)
        if (
            role == "obj"
            and ph.ctx == "put"
            and ph.ref is not None
            and ph.ref.kind == "unknown"
            and resolver.container_word(ph.ref.word)
        ):
            role = "dest"  # 放篮子 with no basket here: the missing basket is where it goes
        if role:
            roles[role].append(ph)

    _partitives(phrases, roles)
    _repair_in_place(phrases, roles)
    _trailing_destination(phrases, roles, vocab)
    _count_then_place(roles)
    _topic_place(roles)
    _place_said_after(phrases, roles)
    _put_target(roles)
    for role, found in roles.items():
        roles[role] = _repaired(found)
    counts = [_quantity(ph, asking) for ph in roles["obj"]]
    qty = next((q for q in counts if q is not None), None)
    total = _conjuncts_total(roles["obj"], counts) or _each_of_those_named(roles["obj"])
    qty = total or qty  # 那个铃鼓和那根笛子(都): the two of them
    if qty is None and not asking:
        qty = _each_the_only_one(roles["obj"], vocab)  # 把青口和柠檬放进箱子: the two of them
    tidy = any(t.lemma in lists.tidy_verbs and not lab.negated
               for t, lab in zip(tokens, labels, strict=True))  # fmt: skip
    one = any(ph.most or ph.one for ph in roles["obj"])  # 最大的那个收起来: that one
    tidy_default = qty is None and tidy and bool(roles["obj"]) and not asking and not one
    if tidy_default:
        qty = "all"  # 把积木收拾一下, 收拾一下桌上的樱桃: putting them all away
    if qty == "all" and any(not ph.also for ph in roles["obj"]):
        # 三个都放，绿的那个也要: the one said "too" is among all of them, not the only one
        roles["obj"] = [ph for ph in roles["obj"] if not ph.also]
    unknown += [t.text for t, lab in zip(tokens, labels, strict=True)
                if lab.label is L.NUM and lab.quantity == "vague" and not lab.negated
                and not (interrogative == "how_many" and lab.question == "how_many")]  # fmt: skip
    obj, dest = _mention(roles["obj"], vocab), _mention(roles["dest"], vocab)
    if not (sort_cue or asking) and _apposed_place(roles):
        dest = obj = _mention(roles["obj"], vocab)  # 红色的，靠左边那个: as was asked
    lone = _lone_place(roles)
    if lone is not None:
        obj = dest  # 前面那个 said alone: the object or the container, as was asked
        qty = 1 if qty is None and lone.one else qty
    if obj.other and dest.empty and obj == replace(Mention(), other=True):
        dest = obj  # 另外那个 alone: the other object or the other container, as was asked
    ask = _mention(roles["ask"], vocab) if roles["ask"] else None
    if asking and ask is None:
        pointer = _container_pointer(tokens, labels)
        if pointer:
            ask = Mention(word=pointer)  # 这里面有什么: a container not yet named
    affirm = _affirm(tokens, labels, lists)
    any_choice = any(lab.label is L.ANY for lab in labels)
    named = any(ph.ref is not None for ph in roles["obj"])
    if any_choice and qty is None and named and not asking and _any_one(tokens, labels, lists):
        qty = 1  # 樱桃吧，哪个都行: any one of them (随便哪个 alone answers which, not how many)
    anywhere = any(
        lab.label is L.ANY and i > 0 and labels[i - 1].label in (L.PUT, L.TO) and not lab.negated
        for i, lab in enumerate(labels)
    )
    if anywhere and dest.empty:
        # 放哪儿都行, 放哪都可以: any of the containers (named by none of them)
        dest = Mention(
            names=vocab.containers,
            word=next(t.text for t, lab in zip(tokens, labels, strict=True) if lab.label is L.ANY),
        )
    said = not obj.empty or not dest.empty or qty is not None or any_choice
    negated = any(lab.negated for i, lab in enumerate(labels) if i not in repairs)
    correction = any(lab.label is L.CORR for lab in live) or (said and (affirm is False or negated))
    return Slots(
        sort_cue=sort_cue,
        interrogative=interrogative,
        obj=obj,
        qty=qty,
        dest=dest,
        ask_location=ask,
        affirm=affirm,
        any_choice=any_choice,
        correction=correction,
        unknown=tuple(dict.fromkeys(unknown))[:MAX_UNKNOWN],
        plural=_plural(roles["obj"], tokens),
        either_number=qty is None and _either_number(roles["obj"], tokens),
        tidy_default=tidy_default,
        indefinite=qty == 1 and not asking and _indefinite(roles["obj"]),
        pair=qty == 1 and any(ph.pair for ph in roles["obj"]),
        exclude=_rejected(tokens, labels, vocab, resolver, lists.attribute_nouns)
        or _rejected_destination(tokens, labels, vocab, resolver),
    )


_ABSENT = frozenset({"没有", "没"})


def _rejected(
    tokens: Sequence[Token],
    labels: Sequence[Label],
    vocab: Vocabulary,
    resolver: Resolver,
    attribute_nouns: frozenset[str] = frozenset(),
) -> Mention | None:
    """The colour or size a negation rejects with no noun of its own (不是绿的, 不要红的,
    不是大的那个): what is no longer wanted; None when a negated stretch names a thing
    (不要红的苹果: that is a name said, and replaced by what follows) or there are several."""
    stretches: list[list[Token]] = []
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        if not lab.negated:
            continue
        if i == 0 or not labels[i - 1].negated:
            # 没有大小 / 没有红的 says what there is not, not what is not wanted
            absent = i > 0 and tokens[i - 1].lemma in _ABSENT
            stretches.append([] if not absent else [Token("", "", "X")])
        if lab.label is L.WORD and t.lemma not in attribute_nouns:
            stretches[-1].append(t)
    found: list[Mention] = []
    for words in stretches:
        if words and not words[0].text:
            continue  # a stretch after 没有
        attrs: list[Attr] = []
        for t in words:
            ref = resolver.resolve(t.lemma, vocab)
            if ref is not None and ref.kind in _NAMED and ref.direct:
                return None
            attrs.extend(resolver.attributes(t.lemma) or ())
        said = describe(tuple(a for a in attrs if a.kind in ("color", "size")))
        size = said.get("size")
        if said:
            found.append(
                Mention(
                    color=said.get("color"),
                    size=size if size in ("big", "small") else None,  # type: ignore[arg-type]
                )
            )
    return found[0] if len(found) == 1 else None


def _rejected_destination(
    tokens: Sequence[Token], labels: Sequence[Label], vocab: Vocabulary, resolver: Resolver
) -> Mention | None:
    """The container a negation rules out as the destination (别放左边那个, 不要放篮子里,
    不放红碗里, 不要盒子): a negated placing verb or marker with what follows it, or a negated
    container; a phrase with no container word is one of the scene's containers (its place,
    colour or size tells which). None when the negation names an object, or there is none."""
    found: list[Mention] = []
    i = 0
    while i < len(tokens):
        if not labels[i].negated:
            i += 1
            continue
        j = i
        while j < len(tokens) and labels[j].negated:
            j += 1
        stretch = range(i, j)
        placing = labels[i].label in (L.PUT, L.TO)
        names: frozenset[str] = frozenset()
        attrs: list[Attr] = []
        for k in stretch:
            if labels[k].label is not L.WORD:
                continue
            ref = resolver.resolve(tokens[k].lemma, vocab)
            if ref is not None and ref.kind in _NAMED and ref.names:
                if not ref.names <= vocab.containers:
                    return None  # 不要放苹果: an object under negation, not a destination
                names = names | ref.names
                attrs.extend(ref.attrs)
            else:
                attrs.extend(resolver.attributes(tokens[k].lemma) or ())
        said = describe(tuple(attrs))
        if names or (placing and said):
            size = said.get("size")
            found.append(
                Mention(
                    name=next(iter(names)) if len(names) == 1 else None,
                    names=names or vocab.containers,
                    color=said.get("color"),
                    size=size if size in ("big", "small") else None,  # type: ignore[arg-type]
                    location=said.get("location"),  # type: ignore[arg-type]
                )
            )
        i = j
    return found[0] if len(found) == 1 else None


_INSIDE = ("里面", "里头", "里边")
#: 上面 said of a thing not named (上面有什么, 那上面): on it, as on a tray
_ON_TOP = ("上面", "上头", "上边")
_ALSO = frozenset({"也", "也要"})
#: A sentence-final particle of bidding or suggesting (那就几个红的吧): no question
_BIDDING = frozenset({"吧", "呗"})
#: Bare demonstratives that may point at one thing with no measure word (那黑哑铃, 这苹果);
#: of them, those that are never "then".
_BARE_POINTERS = frozenset({"这", "那"})
_THIS = frozenset({"这"})
#: "Only" before what is wanted (只要红的): the phrase is every one of those
_ONLY = frozenset({"只要", "只需要", "只想要"})  # "too": said of one more of the things meant
_POINTERS = ("这", "那", "这个", "那个", "它")


def _container_pointer(tokens: Sequence[Token], labels: Sequence[Label]) -> str | None:
    """这里面 / 那个里面 / 它里面 / a bare 里面, and so 那上面 / a bare 上面 (on a thing not named,
    as a tray is): a question about some container's contents."""
    pointed = (*_INSIDE, *_ON_TOP)
    for a, b in pairwise(tokens):
        if b.text in pointed and a.text in _POINTERS:
            return a.text + b.text
    for t in tokens:
        if t.text in ("这里面", "那里面", "这里头", "那里头", "这上面", "那上面"):
            return t.text
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        if t.text in pointed and not lab.negated and (i == 0 or labels[i - 1].label is not L.WORD):
            return t.text  # 里面有什么: inside something not named (after a noun it is that noun)
    return None


def _opens_request(
    tokens: Sequence[Token], labels: Sequence[Label], at: int, lists: WordLists
) -> bool:
    """The ask cue at ``at`` is a polite opener (请问一下喔，…可以帮我放到右边的盒子吗？): one of
    ``polite_asks``, said with a clause that asks nothing (no question word) and holds a
    sorting verb; 请问苹果放在哪里？ still asks."""
    if tokens[at].lemma not in lists.polite_asks:
        return False
    start = 0
    for end in [*(i for i, lab in enumerate(labels) if lab.label is L.PUNCT), len(labels)]:
        clause = [labels[i] for i in range(start, end) if i != at]
        asks = any(lab.label in (L.Q, L.ASK) for lab in clause)
        told = any(lab.label in (L.PICK, L.PUT) and not lab.negated for lab in clause)
        if told and not asks:
            return True
        start = end + 1
    return False


def _deferred(
    tokens: Sequence[Token], labels: Sequence[Label], lists: WordLists
) -> Sequence[Label]:
    """白扎带先拿起来，搁哪儿回头再说: a 'where' after a sorting verb that the speaker leaves for
    later (a word ending in one of ``deferrals`` in its clause) asks nothing: the request's
    destination is still open, to be asked, no question about where the thing is."""
    out = list(labels)
    start = 0
    for end in [*(i for i, lab in enumerate(labels) if lab.label is L.PUNCT), len(labels)]:
        clause = range(start, end)
        later = any(tokens[i].lemma.endswith(tuple(lists.deferrals)) for i in clause)
        for i in clause if later else ():
            told = any(lab.label in (L.PICK, L.PUT) and not lab.negated for lab in labels[:i])
            if out[i].label is L.Q and out[i].question == "where" and told:
                out[i] = replace(out[i], label=L.FUNC, question=None)
        start = end + 1
    return out


def _wondered_where(tokens: Sequence[Token], labels: Sequence[Label]) -> Sequence[Label]:
    """报纸……撂哪块呢, 你帮我把圆规……搁哪块呢, 搁到哪儿呢: a 'where' right after a placing verb
    wonders where the thing should go - a request whose destination is still open, to be
    asked, no question about where the thing is - when the verb says a goal (到 / 进), or
    follows 把 or a pause after what it is about. Said as one (钳子搁哪儿呢？: 搁 is also 'be
    at'), and as 放在哪里 (where it is kept), 放哪了 / 搁哪儿去了 (where it went) or a question
    asked as one (想知道…放哪), it still asks."""
    if any(lab.label is L.ASK for lab in labels):
        return labels
    out = list(labels)
    for i, lab in enumerate(labels):
        if lab.label is not L.Q or lab.question != "where" or i == 0:
            continue
        verb, goal = i - 1, False
        if labels[verb].label is L.TO:
            if tokens[verb].lemma in _KEPT_AT:
                continue  # 放在哪里: where it is
            verb, goal = verb - 1, True
        put = labels[verb] if verb >= 0 else None
        if put is None or put.label is not L.PUT or put.negated:
            continue
        if tokens[verb].lemma.endswith(_KEPT_AT) or _done_after(tokens, labels, i):
            continue
        goal = goal or put.dest
        paused = verb > 0 and labels[verb - 1].label is L.PUNCT
        if goal or paused or any(b.label is L.BA for b in labels[:verb]):
            out[i] = replace(lab, label=L.FUNC, question=None)
    return out


#: The markers of where a thing is kept (放在哪里, 搁在哪儿): no destination asked for.
_KEPT_AT = ("在",)


def _done_after(tokens: Sequence[Token], labels: Sequence[Label], at: int) -> bool:
    """A 了 follows ``at`` in its clause: what was done is asked (放哪了, 搁哪儿去了)."""
    for t, lab in zip(tokens[at + 1 :], labels[at + 1 :], strict=True):
        if lab.label is L.PUNCT:
            return False
        if "了" in t.text:
            return True
    return False


def _thought_aloud(tokens: Sequence[Token], labels: Sequence[Label]) -> Sequence[Label]:
    """红筷子放哪儿呢……放盒子里: a question broken off by a pause and answered by a command
    after it is the speaker thinking aloud; its question words ask nothing. So is a 'put it
    where' that trails off unanswered (那把钳子，搁……搁哪儿呢……): the speaker wonders where to
    put the thing, a request whose destination is still open, no question about where it is."""
    pauses = [i for i, t in enumerate(tokens) if labels[i].label is L.PUNCT and _pause(t.text)]
    if not pauses:
        return labels
    cut = pauses[-1]
    told = any(lab.label in (L.PICK, L.PUT, L.TO) and not lab.negated for lab in labels[cut:])
    if _trails_off(labels, cut):
        told = any(
            lab.question == "where" and _restarted(tokens, labels, pauses, i - 1)
            for i, lab in enumerate(labels[:cut])
            if i > 0 and lab.label is L.Q
        )
    if not told or not any(lab.label is L.Q for lab in labels[:cut]):
        return labels
    return [
        replace(lab, label=L.FUNC, question=None) if i < cut and lab.label is L.Q else lab
        for i, lab in enumerate(labels)
    ]


def _restarted(
    tokens: Sequence[Token], labels: Sequence[Label], pauses: Sequence[int], at: int
) -> bool:
    """``at`` is a placing verb said right after a pause that broke off the same verb (搁……搁)."""
    if labels[at].label not in (L.PUT, L.TO) or at - 1 not in pauses or at < 2:
        return False
    return tokens[at - 2].text == tokens[at].text


def _trails_off(labels: Sequence[Label], cut: int) -> bool:
    """The pause at ``cut`` ends the utterance: nothing but punctuation and fillers after it."""
    return all(lab.label in (L.PUNCT, L.QUAL) for lab in labels[cut:])


def _restated(phrases: list[_Phrase]) -> list[_Phrase]:
    """白色的啦，就那个白色的桶: a description with no noun said again with its noun after it
    is one thing described twice; the later phrase, which says what it is, stands for both
    (the colour is the bin's, not an object's). Only with no sorting verb said: 红的，放红篮子
    is an object and a container."""
    out = []
    for k, ph in enumerate(phrases):
        bare = ph.ref is None and bool(ph.attrs) and ph.qty is None and not ph.post
        later = phrases[k + 1 :]
        if bare and any(
            p.ref is not None and p.ctx is None and set(ph.attrs) <= set(p.attrs) for p in later
        ):
            continue
        out.append(ph)
    return out


def _implied_group(
    tokens: Sequence[Token], labels: Sequence[Label], vocab: Vocabulary, resolver: Resolver
) -> tuple[Sequence[Token], Sequence[Label]]:
    """三颗红色跳棋中间的那颗: a counted noun with a place right after it and then 的 and a
    demonstrative is the group the one is picked from, as if 里 closed it (三颗红色跳棋里中间的
    那颗); the count is the group's, not how many are moved."""
    at: list[int] = []
    counted = False
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        k = lab.label
        if k in (L.PUNCT, L.PICK, L.PUT, L.TO, L.BA, L.POST, L.DEM):
            counted = False
        if k is L.NUM and isinstance(lab.quantity, int) and lab.quantity > 1:
            counted = True
        if not counted or i == 0 or i + 2 >= len(tokens) or k is not L.WORD:
            continue
        attrs = resolver.attributes(t.lemma)
        before = resolver.resolve(tokens[i - 1].lemma, vocab)
        if (
            attrs
            and all(a.kind == "location" for a in attrs)
            and before is not None
            and before.kind == "name"
            and labels[i + 1].label is L.DE
            and labels[i + 2].label is L.DEM
        ):
            at.append(i)
            counted = False
    if not at:
        return tokens, labels
    out_t, out_l = list(tokens), list(labels)
    for i in reversed(at):
        out_t.insert(i, Token("里", "里", "ADP"))
        out_l.insert(i, Label(L.POST))
    return out_t, out_l


#: What goes on a phrase said before it: 都, 的, 里, a measure word (莲雾……都, 篮子……里面).
_CONTINUING = frozenset({L.ALL, L.DE, L.POST, L.MW})


def _without_hesitations(
    tokens: Sequence[Token], labels: Sequence[Label]
) -> tuple[Sequence[Token], Sequence[Label]]:
    """帮我把桌上的莲雾……都……嗯: a pause (and the fillers after it) before a word that goes
    on the phrase said before the pause is the speaker hesitating inside one phrase, not a
    clause boundary: the pause is left out, so 莲雾 都 is all of them."""
    drop: set[int] = set()
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        if i == 0 or lab.label is not L.PUNCT or not _pause(t.text):
            continue
        j = i + 1
        while j < len(labels) and labels[j].label is L.QUAL:
            j += 1
        if j < len(labels) and labels[j].label in _CONTINUING and not labels[j].negated:
            drop.update(range(i, j))
    if not drop:
        return tokens, labels
    kept = [k for k in range(len(tokens)) if k not in drop]
    return [tokens[k] for k in kept], [labels[k] for k in kept]


def _pause(text: str) -> bool:
    """A dash or an ellipsis: the speaker breaks off (and may start the phrase again)."""
    return any(ch in text for ch in "—–-…~～") or "..." in text


def _partitives(phrases: Sequence[_Phrase], roles: dict[Role, list[_Phrase]]) -> None:
    """两个橙子里靠后的那个: the group and the pick are one object mention (the group says what
    kind, the pick which one); the group's count is the group's, the pick is one unless it is
    counted itself (三个苹果里挑两个)."""
    for group, chosen in pairwise(phrases):
        if not (group.group and chosen.pick):
            continue
        both = (group, chosen)
        for role in roles:
            roles[role] = [ph for ph in roles[role] if all(ph is not b for b in both)]
        roles["obj"].extend(both)
        group.qty, group.all_strong, group.all_weak = None, False, False
        if chosen.qty is None and not (chosen.all_strong or chosen.all_weak):
            chosen.qty = 1


def _repair_in_place(phrases: Sequence[_Phrase], roles: dict[Role, list[_Phrase]]) -> None:
    """那根胡萝卜，左边的，不对，右边的: a self-repair with no noun and no count that says again
    a kind of attribute of the phrase it takes back says it of that phrase's thing: it takes
    that phrase's role (the carrot on the right), not the one a bare place has alone (a
    destination)."""
    role_of = {id(ph): r for r, found in roles.items() for ph in found}
    for k, ph in enumerate(phrases):
        before = [o for o in phrases[:k] if o.epoch < ph.epoch]
        if not before or ph.ref is not None or ph.ctx is not None or ph.qty is not None:
            continue
        taken_back = before[-1]
        was, now = role_of.get(id(taken_back)), role_of.get(id(ph))
        kinds = {a.kind for a in ph.attrs}
        if was is None or now is None or was == now or not kinds:
            continue
        if kinds <= {a.kind for a in _all_attrs(taken_back)}:
            roles[now].remove(ph)
            roles[was].append(ph)
            role_of[id(ph)] = was


def _trailing_destination(
    phrases: Sequence[_Phrase], roles: dict[Role, list[_Phrase]], vocab: Vocabulary
) -> None:
    """贴纸放篮子里，前面那个 / 银色的小口琴搁篮子里……红色那个: a phrase with no noun and no
    count said after a named container destination is about the nearest noun it can be about,
    the container, when the scene has several of that kind and one can be the colour or size
    it says; or when it tells a kind of attribute the object was told by already (the object
    keeps its own colour). Otherwise it stays the object's (口琴放篮子里，银色那个 with one
    red basket: the silver harmonica)."""
    where = {id(ph): i for i, ph in enumerate(phrases)}
    dests = [ph for ph in roles["dest"] if ph.ref is not None and ph.ref.kind == "name"]
    if not dests:
        return
    last = max(dests, key=lambda ph: where[id(ph)])
    assert last.ref is not None
    kinds_of = last.ref.names
    several = not vocab.single or bool(kinds_of - vocab.single)
    told = {
        a.kind
        for ph in roles["obj"]
        if ph.ref is not None and where[id(ph)] < where[id(last)]
        for a in (*ph.attrs, *ph.ref.attrs)
    }
    for ph in [*roles["obj"], *roles["dest"]]:
        counted = ph.qty not in (None, 1) or ph.all_strong or ph.all_weak
        kinds = {a.kind for a in ph.attrs}
        if not (
            where[id(ph)] > where[id(last)]
            and ph.ref is None
            and ph.nominal
            and kinds
            and not counted
            and ph.ctx is None
        ):
            continue
        values = [a.key for a in ph.attrs if a.kind in ("color", "size")]
        fits = several and any(all(vocab.can_be(n, v) for v in values) for n in kinds_of)
        if fits or kinds <= told:
            if ph in roles["obj"]:
                roles["obj"].remove(ph)
                roles["dest"].append(ph)
            ph.ctx = "dest"  # the container's, not a place of the object said after it


def _put_target(roles: dict[Role, list[_Phrase]]) -> None:
    """放绿色那个, 放大的那个吧: after a placing verb with no 把, a phrase with no noun and no
    count is where it goes (放两个 and 放苹果 are objects)."""
    if roles["dest"]:
        return
    for ph in list(roles["obj"]):
        counted = ph.qty is not None or ph.all_strong or ph.all_weak
        taken = ph.do  # 整棕的: after 整 a bare description is what is taken
        if (
            ph.ctx == "put"
            and ph.ref is None
            and ph.attrs
            and ph.nominal
            and not counted
            and not taken
        ):
            roles["obj"].remove(ph)
            roles["dest"].append(ph)


def _lone_place(roles: dict[Role, list[_Phrase]]) -> _Phrase | None:
    """The one phrase said, when it is only a place with 那个/的 (前面那个, 靠左的): it names an
    object or a container alike."""
    if roles["obj"] or roles["ask"] or len(roles["dest"]) != 1:
        return None
    (ph,) = roles["dest"]
    places = ph.ref is None and bool(ph.attrs) and all(a.kind == "location" for a in ph.attrs)
    if ph.ctx is None and places and ph.nominal and not ph.post:
        return ph
    return None


def _apposed_place(roles: dict[Role, list[_Phrase]]) -> bool:
    """红色的，靠左边那个 / 小的 靠后的那个: a description with no noun, then, after a pause, a
    place-only phrase with 那个/的 and no verb about either: one thing described twice (the
    one said apart is no destination), an object or a container alike. Moves the place into
    the object phrases; False when the words are no such pair."""
    objs, dests = roles["obj"], roles["dest"]
    if not objs or len(dests) != 1 or roles["ask"]:
        return False
    (ph,) = dests
    places = ph.ref is None and bool(ph.attrs) and all(a.kind == "location" for a in ph.attrs)
    unnamed = all(o.ref is None and o.ctx is None and o.attrs for o in objs)
    if not (places and unnamed and ph.ctx is None and ph.nominal and not ph.post):
        return False
    if any(a.kind == "location" for o in objs for a in o.attrs):
        return False
    objs.append(ph)
    dests.clear()
    return True


def _place_said_after(phrases: list[_Phrase], roles: dict[Role, list[_Phrase]]) -> None:
    """红的那个，前头的，放右手边灰的里: a description with no noun, then, after a pause, a
    place-only phrase with 的/那个 before any verb, then a placing verb with a destination of
    its own: the place is the object's, said after it (as ``_apposed_place`` reads it in an
    answer), not a second destination whose place would replace the one said for it."""
    objs, dests = roles["obj"], roles["dest"]
    apart = [ph for ph in dests if ph.ctx is None]
    marked = [ph for ph in dests if ph.ctx in ("dest", "put")]
    if not objs or roles["ask"] or len(apart) != 1 or not marked:
        return
    (ph,) = apart
    at = {id(p): i for i, p in enumerate(phrases)}
    if any(id(p) not in at for p in (*objs, *dests)):
        return
    if not (max(at[id(o)] for o in objs) < at[id(ph)] < min(at[id(m)] for m in marked)):
        return  # 蓝的那个，放灰的里，右边的: a place said after the destination is its own
    places = ph.ref is None and bool(ph.attrs) and all(a.kind == "location" for a in ph.attrs)
    unnamed = all(o.ref is None and o.ctx is None and o.attrs for o in objs)
    if not (places and unnamed and ph.nominal and not ph.post):
        return
    if any(a.kind == "location" for o in objs for a in o.attrs):
        return  # 左边那个红的，前面的: two places said of it; which is whose stays as it was
    dests.remove(ph)
    objs.append(ph)


def _topic_place(roles: dict[Role, list[_Phrase]]) -> None:
    """中间那个放进盒子, 后排左边的放到篮子里, 左边那个放右边篮子里: a place-only thing phrase
    before a verb that has its own destination is the topic, the object moved (not a second
    destination)."""
    marked = [ph for ph in roles["dest"] if ph.ctx in ("dest", "put")]
    if not marked or roles["obj"]:
        return
    for ph in list(roles["dest"]):
        places = ph.ref is None and bool(ph.attrs) and all(a.kind == "location" for a in ph.attrs)
        # 叉烧包放入托盘: a compound only guessed to be a container by its head (包 "bag")
        guessed = ph.ref is not None and ph.ref.kind == "name" and not ph.ref.direct
        if ph.ctx is None and ((places and ph.nominal) or guessed) and not ph.post:
            roles["dest"].remove(ph)
            roles["obj"].append(ph)


def _count_then_place(roles: dict[Role, list[_Phrase]]) -> None:
    """一个，最右边那个: after a bare count, a place-only thing phrase says which objects; so
    does a definite one (那个, 这颗) after a thing named with no count or place of its own
    (小茄子，左边那个: the left one of the small aubergines; 要樱桃，不过只要前面那串)."""
    counted = any(ph.bare and (ph.qty is not None or ph.all_strong) for ph in roles["obj"])
    for ph in list(roles["dest"]) if counted else ():
        if ph.ref is not None and ph.ref.kind == "platform" and ph.post and ph.ctx is None:
            roles["dest"].remove(ph)  # 桌上就两个: where the counted things are, not a destination
    named = len(roles["obj"]) == 1 and _unplaced_name(roles["obj"][0])
    if not (counted or named):
        return
    # 那个黄梨，左边的: a place said after the thing, with no other destination said but a
    # container named after it (那根黄瓜，右边的，搁托盘里) or a place a self-repair takes back
    # (那根胡萝卜，左边的，不对，右边的: both go with the thing, the later winning)
    dest = roles["dest"]
    places = [ph for ph in dest if _place_only(ph)]
    moved: list[_Phrase] = []
    for k, ph in enumerate(dest):
        if ph not in places:
            continue
        alone = all(
            (o in places and o.epoch < ph.epoch) or (o.ref is not None and j > k)
            for j, o in enumerate(dest)
            if o is not ph
        )
        if counted or ((ph.one or alone) and ph.qty is None):
            moved.append(ph)
    latest = min((ph.epoch for ph in moved), default=None)
    for ph in places:
        if ph in moved or (latest is not None and ph.epoch < latest and not counted):
            dest.remove(ph)
            roles["obj"].append(ph)


def _place_only(ph: _Phrase) -> bool:
    """右边的 / 左边那个: a thing said by its place alone, not closed by a postposition."""
    return (
        ph.ctx is None
        and ph.ref is None
        and bool(ph.attrs)
        and all(a.kind == "location" for a in ph.attrs)
        and ph.nominal
        and not ph.post
    )


def _unplaced_name(ph: _Phrase) -> bool:
    """A thing named with no count, all or place of its own, and no verb but one of taking
    (小茄子, 要樱桃)."""
    return (
        ph.ctx in (None, "obj")
        and ph.ref is not None
        and ph.ref.kind == "name"
        and (ph.qty is None or (ph.one and ph.qty == 1))  # 那个黄梨: that one, no count
        and not (ph.all_strong or ph.all_weak)
        and not any(a.kind == "location" for a in (*ph.attrs, *ph.ref.attrs))
    )


def _unsaid(phrases: list[_Phrase]) -> list[_Phrase]:
    """Without each nameless description taken back by a self-repair that says again what
    kind of thing it told (右边——哎，不对不对，左边那只棉球: 左边 replaces 右边, which is no
    place of the destination either) or names a thing anew (从右边——不是不是，从左边数第二只
    珍珠: the count from the left is read apart, and 右边 is taken back all the same; 红的——
    不对，手镯); a named one is left to :func:`_repaired`."""
    out = []
    for ph in phrases:
        kinds = {a.kind for a in ph.attrs}
        later = [o for o in phrases if o.epoch > ph.epoch]
        restated = any(a.kind in kinds for o in later for a in _all_attrs(o))
        if ph.withdrawn and ph.ref is None and kinds and (restated or any(o.ref for o in later)):
            continue
        out.append(ph)
    return out


def _repaired(phrases: list[_Phrase]) -> list[_Phrase]:
    """Phrases of one role, later self-repairs first; a repaired noun replaces the earlier one."""
    if len({ph.epoch for ph in phrases}) < 2:
        return phrases
    ordered = sorted(phrases, key=lambda ph: -ph.epoch)
    ordered = _restated_whole(ordered)
    named = [ph for ph in ordered if ph.ref is not None]
    if not named:
        return ordered
    last = named[0]
    key = last.ref.key if last.ref is not None else None
    # 右边的托盘，哦不，盒子里: a repair naming another kind of thing names a new one, and the
    # description of the withdrawn one (its place, colour, size) goes with it
    other = any(ph.epoch < last.epoch and ph.ref is not None and ph.ref.key != key for ph in named)
    return [
        ph if ph.epoch >= last.epoch else replace(ph, ref=None, attrs=[] if other else ph.attrs)
        for ph in ordered
    ]


def _restated_whole(ordered: list[_Phrase]) -> list[_Phrase]:
    """小白划粉，不对，白的: a self-repair that says again one of the earlier description's
    attributes restates the whole description, so the earlier attributes it leaves out (小)
    are withdrawn; one that repeats none (大红线轴，不对，小的) changes only what it says."""
    last = ordered[0].epoch
    later = {(a.kind, a.key) for ph in ordered if ph.epoch == last for a in _all_attrs(ph)}
    earlier = {(a.kind, a.key) for ph in ordered if ph.epoch < last for a in _all_attrs(ph)}
    if not later & earlier:
        return ordered
    out = []
    for ph in ordered:
        if ph.epoch < last:
            ref = ph.ref
            ph = replace(ph, attrs=[], ref=replace(ref, attrs=()) if ref is not None else None)
        out.append(ph)
    return out


def _all_attrs(ph: _Phrase) -> tuple[Attr, ...]:
    return (*ph.attrs, *(ph.ref.attrs if ph.ref is not None else ()))


def _stative(tokens: Sequence[Token], i: int) -> bool:
    """The verb at ``i`` is followed by an aspect particle or 的 (装了, 放着, 装的是)."""
    return i + 1 < len(tokens) and tokens[i + 1].lemma in ("了", "着", "过", "的")


#: Questions of whether there is such a thing (有没有苹果): beside a request for it, the
#: request is what is asked (its reply says whether there is one).
_WHETHER_THERE = frozenset({"有没有", "是否有"})


def _interrogative(
    tokens: Sequence[Token],
    labels: Sequence[Label],
    lists: WordLists,
    sort_cue: bool,
    asking_cue: bool,
) -> Interrogative | None:
    found = [lab.question for lab in labels if lab.label is L.Q and not lab.negated]
    words = [t.lemma for t, lab in zip(tokens, labels, strict=True) if lab.label is not L.PUNCT]
    marked = "?" in "".join(t.text for t in tokens) or bool(
        words and words[-1] in lists.question_particles
    )
    bidding = bool(words) and words[-1] in _BIDDING and "?" not in "".join(t.text for t in tokens)
    yes_no = bool(words) and words[-1] in lists.question_particles
    asked = [t.lemma for t, lab in zip(tokens, labels, strict=True) if lab.label is L.Q]
    if sort_cue and asked and all(w in _WHETHER_THERE for w in asked):
        return None  # 我想要凤梨，有没有凤梨？: the request, checking the thing is there
    if not found and not sort_cue and _many_asked(labels, marked):
        return "how_many"  # 有好多个苹果？(southwestern): 好多 asks how many
    if found and found[0] is not None:
        if found[0] == "how_many" and (sort_cue or bidding) and (yes_no or not marked):
            # 拿几个苹果, 那就几个红的吧: "a few", not a question; so in a request asked with
            # 吗 (可以帮我拿几个茶杯放进碗里吗？), whose question words are indefinites
            return None
        return found[0]
    if sort_cue:
        return None
    exists = any(lab.label is L.EXIST and not lab.negated for lab in labels)
    if exists and words and words[-1] in lists.question_particles:
        return "how_many"  # 平台上有苹果吗
    return "what" if asking_cue else None


def _many_asked(labels: Sequence[Label], marked: bool) -> bool:
    """A 好多 that asks how many: in a question (marked by its mark or particle), or after a
    verb of existence (盒子里有好多个苹果); elsewhere it says "many" (好多苹果放到篮子里)."""
    for i, lab in enumerate(labels):
        if lab.label is L.NUM and lab.question == "how_many" and not lab.negated:
            exists = any(b.label is L.EXIST and not b.negated for b in labels[:i])
            return marked or exists
    return False


def _chunk(
    tokens: Sequence[Token],
    labels: Sequence[Label],
    vocab: Vocabulary,
    resolver: Resolver,
    lists: WordLists,
) -> tuple[list[_Phrase], list[str], set[int]]:
    """Noun phrases with their clause context; words that fit nowhere; self-repair tokens."""
    chunker = _Chunker(labels, vocab, resolver, lists, [t.lemma for t in tokens])
    for i, (t, lab) in enumerate(zip(tokens, labels, strict=True)):
        chunker.step(i, t, lab)
    chunker.close()
    return chunker.phrases, chunker.unknown, chunker.repairs


class _Chunker:
    """The left-to-right chunker's state and its passes over one token: the clause (pauses and
    retractions), the marks a token puts on the phrase before it, the noun phrase being built,
    and the clause context a verb or a marker sets for the phrases after it."""

    def __init__(
        self,
        labels: Sequence[Label],
        vocab: Vocabulary,
        resolver: Resolver,
        lists: WordLists,
        texts: Sequence[str] = (),
    ) -> None:
        self.labels, self.vocab, self.resolver, self.lists = labels, vocab, resolver, lists
        self.texts = texts
        self.phrases: list[_Phrase] = []
        self.unknown: list[str] = []
        self.repairs: set[int] = set()  # the 哦不 of 黄色的车——哦不，蓝色的: retracting
        self.ctx: Ctx = None
        self.put_seen = False
        self.cur: _Phrase | None = None
        self.epoch = 0  # self-repairs so far
        self.clause: list[tuple[int, L]] = []  # tokens since the last punctuation
        self.after_dem = False  # the previous token was a bare demonstrative (那|颗)
        self.dem_placed = False  # ... said right after a place (桌上|那|根)
        self.other = False  # 另 was said: the next phrase is "the other one"
        self.only = False  # 只要 / 只拿 was said in this clause
        self.ba = False  # 把 was said in this clause
        self.joined = False  # an "and" was said after the last phrase: the next is joined
        self.do = False  # the placing verb said last is one of any doing (整, 弄)
        self.rejected: Token | None = None  # the previous token, a word said back unknown

    def step(self, i: int, t: Token, lab: Label) -> None:
        k = lab.label
        dem_before, self.after_dem = self.after_dem, False
        rejected, self.rejected = self.rejected, None
        post_before = (
            i > 0
            and self.labels[i - 1].label is L.POST
            and self.cur is None
            and bool(self.phrases)
            and self.phrases[-1].post
        )
        self._clause(i, t, k)
        if k is L.PUNCT:
            self.only = self.ba = False
        elif t.lemma in _ONLY or (t.lemma == "只" and self._verb_next(i)):
            self.only = True
        if t.lemma in _ALSO:
            last = self.cur or (self.phrases[-1] if self.phrases else None)
            if last is not None:
                last.also = True
        if lab.negated:
            self.close()
            return
        if t.lemma in self.lists.conjunctions and k is L.FUNC:
            self.close()
            if self.phrases:
                self.phrases[-1].joined = self.joined = True
            return
        if t.lemma.startswith(_OTHER) and k in (L.WORD, L.FUNC, L.OTHER):
            self.other = True  # 另一根香蕉, 另外那个, 另一边的篮子: its phrase is "the other"
            if self.cur is not None:
                self.cur.other = True
            return
        self._mark_before(k, post_before)
        if k is L.WORD:
            if dem_before and self.cur is not None and self._pointing(i - 1):
                self.cur.pointed = True
            self._word(self._joined(rejected, t) if rejected is not None else t)
        elif k in _PHRASE:
            self._phrase_part(i, t, lab, dem_before)
            cur = self.cur
            if k is L.DEM and lab.quantity == 1 and cur and self._after_place(i, post_before):
                cur.there = True  # 桌上那个, 碗里的那个: the one there
            elif k is L.DEM:
                self.dem_placed = self._after_place(i, post_before)
            elif k is L.MW and dem_before and self.dem_placed and cur and cur.one:
                cur.there = True  # 桌上那根, 盒子里的这颗: as 那个, the one there
        else:
            self.close()
            self._cue(t, lab)

    def close(self) -> None:
        """End the phrase being read (kept unless it says nothing)."""
        cur, phrases = self.cur, self.phrases
        if cur is not None and phrases and not cur.post and _picks_among(phrases[-1], cur):
            phrases[-1].group = True  # 棕色的里头|中间那只: the brown ones, the middle one
        picked = cur is not None and bool(phrases) and phrases[-1].group and not cur.post
        if picked and cur is not None and phrases[-1].topic:
            # 三粒绿纽扣，中间那粒…: only a description with no noun of its own picks from it
            picked = cur.ref is None and cur.ctx not in ("put", "dest") and bool(cur.attrs)
        if cur is not None and self.other:
            cur.other, self.other = True, False
        if cur is not None and cur.pointed and cur.ref is not None and cur.ref.kind == "name":
            cur.one = True  # 那黑哑铃, 拿这红杯子: "that dumbbell", one of them
        if cur is not None and (not cur.empty or (picked and cur.one)):
            cur.pick = picked  # 两个橙子里 | 靠后的那个 (| 的那个, its place read apart)
            phrases.append(cur)
        self.cur = None

    def _open(self) -> _Phrase:
        if self.cur is None:
            self.cur = _Phrase(
                self.ctx,
                epoch=self.epoch,
                only=self.only,
                ba=self.ba,
                joined=self.joined,
                do=self.do and self.ctx == "put",
            )
            self.joined = False
        return self.cur

    def _pointing(self, i: int) -> bool:
        """The bare demonstrative at ``i`` (这, 那) points at a thing: 这 always; 那 unless it
        is "then", opening a clause after another one (没有篮子？那托盘) or one that bids (那
        绿苹果吧: then green apples)."""
        if i < 0 or i >= len(self.texts) or self.texts[i] not in _BARE_POINTERS:
            return False
        if self.texts[i] in _THIS:
            return True
        opens = i == 0 or self.labels[i - 1].label is L.PUNCT
        if not opens:
            return True  # 拿那黑哑铃: after a verb it is "that"
        if i > 0:
            return False
        end = next((j for j in range(i, len(self.labels)) if self.labels[j].label is L.PUNCT),
                   len(self.labels))  # fmt: skip
        return not any(self.texts[j] in _BIDDING for j in range(i, end))

    def _verb_next(self, i: int) -> bool:
        """A sorting verb follows token ``i`` (只|拿红的)."""
        return i + 1 < len(self.labels) and self.labels[i + 1].label in (L.PICK, L.PUT)

    def _clause(self, i: int, t: Token, k: L) -> None:
        """Pauses and retractions at punctuation; the tokens of the clause so far."""
        if k is not L.PUNCT:
            self.clause.append((i, k))
            return
        topic = self._counted_alone()
        if topic is not None:
            topic.group = topic.topic = True
        elif self.cur is None and self.phrases and not self._only_a_group():
            self.phrases[-1].group = False  # a partitive picks within its clause
        retracting = _retraction([c for _, c in self.clause])
        if retracting and self.phrases:
            self.repairs.update(j for j, _ in self.clause)
            for ph in self.phrases:
                ph.withdrawn = True
        if _pause(t.text) or retracting:
            self.epoch += 1  # 黄色的车——哦不，蓝色的车: what follows replaces what came before
        self.clause = []

    def _counted_alone(self) -> _Phrase | None:
        """The phrase of a clause that is only a counted noun phrase of the scene's things (三粒
        绿纽扣，…; 两个红线团，…): it sorts, asks and places nothing, so a description in the
        next clause (中间那粒, 比较小的那个) picks from it, and its count is the group's."""
        said = {k for _, k in self.clause}
        if not said or not said <= {L.NUM, L.MW, L.WORD, L.DE, L.DEM, L.DEG}:
            return None
        alone = [self.cur] if self.cur is not None and not self.phrases else self.phrases
        if len(alone) != 1 or alone[0] is None:
            return None
        ph = alone[0]
        ref = ph.ref
        named = ref is not None and ref.kind == "name" and bool(ref.names)
        counted = isinstance(ph.qty, int) and ph.qty > 1
        return ph if counted and named and not ph.post else None

    def _only_a_group(self) -> bool:
        """The clause is a partitive group alone (两个红的订书机里头，近一点的那个…): it sorts,
        asks and places nothing, so the pick in the next clause is made from it."""
        said = {k for _, k in self.clause}
        return self.phrases[-1].group and not said & _NOT_A_GROUP

    def _mark_before(self, k: L, post_before: bool) -> None:
        """What a token says about the closed phrase before it: a place it is in."""
        last = self.phrases[-1] if self.phrases else None
        if k is L.DE and last is not None and post_before:
            # the place the next noun is in, not a destination; a 的 after another word
            # (…放到红垃圾桶里，有害的那个: a word said back) is that word's
            last.modifier = True
        if k in (L.DEM, L.NUM) and post_before and last is not None and last.ctx in (None, "obj"):
            last.modifier = True  # 桌子上|这两根: where they are, not where they go

    def _after_place(self, i: int, post_before: bool) -> bool:
        """Token ``i`` follows a place phrase closed by a postposition (桌上|那个, 碗里的|那个)."""
        if post_before:
            return True
        labels, phrases = self.labels, self.phrases
        return (
            i > 1
            and labels[i - 1].label is L.DE
            and labels[i - 2].label is L.POST
            and bool(phrases)
            and phrases[-1].post
        )

    def _word(self, t: Token) -> None:
        """A noun or an attribute: into the phrase, or a new phrase, or an unknown word."""
        cur = self._open()
        verdict = _add_word(cur, t, self.vocab, self.resolver)
        if verdict == "new":  # a second noun: 苹果的篮子, 苹果两个梨
            self.close()
            cur = self._open()
            verdict = _add_word(cur, t, self.vocab, self.resolver)
        if verdict == "no":
            self.close()
            if _is_content(t) and not self.resolver.place_word(t.lemma, self.vocab):
                self.unknown.append(t.text)  # 那旮旯那个桂皮: a corner is no missing thing
                self.rejected = t
        else:
            cur.last_word = True

    def _joined(self, rejected: Token, t: Token) -> Token:
        """A word said back unknown and the noun right after it are one compound when
        together they name a scene thing the noun alone does not (jieba's 采血 + 针: 采血针,
        the lancets, read in their definition; see :meth:`Resolver.resolve`)."""
        alone = self.resolver.resolve(t.lemma, self.vocab)
        if alone is not None and alone.kind in _NAMED and alone.names:
            return t
        joined = self.resolver.resolve(rejected.lemma + t.lemma, self.vocab)
        if joined is None or joined.kind not in _NAMED or not joined.names:
            return t
        self.unknown.remove(rejected.text)
        return Token(rejected.text + t.text, rejected.lemma + t.lemma, "NOUN")

    def _phrase_part(self, i: int, t: Token, lab: Label, dem_before: bool) -> None:
        """A numeral, demonstrative, measure word, 的, 都 or postposition of a noun phrase."""
        k = lab.label
        ref = self.cur.ref if self.cur is not None else None
        # 红苹果中间的那个: a demonstrative after 的 is "that one" of the phrase itself
        own = k is L.DEM and i > 0 and self.labels[i - 1].label is L.DE
        # 红苹果中间那个, 青苹果左边那个: "that one" right after a place word of the phrase is
        # the one at that place (landmark sides are read before: 碗左边那个)
        cur0 = self.cur
        placed = (
            k is L.DEM
            and cur0 is not None
            and cur0.last_word
            and bool(cur0.attrs)
            and cur0.attrs[-1].kind == "location"
        )
        own = own or placed
        if k in (L.DEM, L.NUM) and ref is not None and not (own and ref.kind != "platform"):
            self.close()  # 桌上|这仨, 苹果|三个: a demonstrative or a count opens a phrase
        cur = self._open()
        cur.last_word = False
        if k is L.NUM and lab.quantity is not None and lab.quantity != "vague":
            if cur.qty is not None:
                self.close()
                cur = self._open()
            cur.qty = lab.quantity
            cur.pair = lab.quantity == 1 and t.lemma.endswith(tuple(self.lists.pair_measures))
        elif k is L.DEM:
            cur.nominal = True
            if lab.quantity == 1:
                cur.one = True  # 那个, 这一个
                if t.lemma[1:] not in self.lists.measure_words and cur.qty is None:
                    cur.qty = 1  # 那一个: the numeral said is a count (那就那一个 = just one)
            elif isinstance(lab.quantity, int) and cur.qty is None:
                cur.qty = lab.quantity  # 这俩
            self.after_dem = lab.quantity is None and len(t.lemma) == 1
        elif k is L.MW:
            cur.pair = cur.pair or t.lemma in self.lists.pair_measures  # 那|双
            if dem_before and t.lemma not in self.lists.collective_measures:
                cur.one = True  # 那|颗, 这|辆
            elif i > 0 and self.labels[i - 1].label in (L.PICK, L.PUT) and cur.qty is None:
                cur.qty = 1  # 挑|个苹果: a verb with a bare measure word is 挑一个
        elif k is L.DE:
            cur.nominal = True
        elif k is L.ALL:
            if t.lemma in self.lists.all_weak:
                cur.all_weak = True
            else:
                cur.all_strong = True
        elif k is L.POST:
            cur.post = True
            cur.inside = t.lemma in _INSIDE_POSTS
            cur.group = _partitive_group(cur, t, self.vocab)
            self.close()

    def _cue(self, t: Token, lab: Label) -> None:
        """The clause context a verb or a marker sets for the phrases after it."""
        k = lab.label
        if k is L.PUNCT:
            self.ctx, self.put_seen = None, False
        elif k is L.BA:
            self.ctx, self.ba = "obj", True
        elif k is L.PICK:
            self.ctx = "dest" if lab.dest else "obj"
        elif k is L.PUT:
            self.ctx, self.put_seen = ("dest" if lab.dest else "put"), True
            self.do = t.lemma in self.lists.do_verbs  # 整棕的 takes the brown one, 整碗里 puts
        elif k is L.TO and (t.lemma != "在" or self.put_seen or self._outcome_said()):
            self.ctx = "dest"
        elif (
            k is L.TO
            and self.phrases
            and self.cur is None
            and self._names_a_thing(self.phrases[-1])
        ):
            self.ctx = "obj"  # 大的在右边: where the thing said is, not where it goes
        elif k is L.OTHER and _is_content(t):
            self.unknown.append(t.text)

    def _outcome_said(self) -> bool:
        """The clause so far says where a thing is to end up (应该, 最好, 希望, 想让 …): a 在
        after it marks the destination (红杯子应该在托盘里), as after a putting verb."""
        return any(self.texts[i] in self.lists.outcome_words for i, _ in self.clause)

    def _names_a_thing(self, ph: _Phrase) -> bool:
        """A phrase that can only be an object (大的, 那个苹果): no container or platform."""
        ref = ph.ref
        if ref is not None and (
            ref.kind == "platform" or (ref.names and ref.names <= self.vocab.containers)
        ):
            return False
        return ref is not None or bool(ph.attrs)


#: Postpositions of the inside of a thing (篮子里, 红色的那个里面).
_INSIDE_POSTS = frozenset({"里", *_INSIDE})
#: Postpositions that can open a partitive (两个橙子里, 红色的里面, 三个苹果中).
_PARTITIVE_POSTS = frozenset({"里", "里面", "里头", "里边", "中", "当中", "之中"})


#: Labels of a clause that does more than name a group to pick from.
_NOT_A_GROUP = frozenset(
    {L.PICK, L.PUT, L.TO, L.BA, L.EXIST, L.Q, L.NEG, L.NO, L.CORR, L.ASK, L.ANY}
)


def _picks_among(before: _Phrase, ph: _Phrase) -> bool:
    """棕色的里头|中间那只: a description with no noun and no count closed by 里 or 中, not
    where something is put (搁粉的里头 is a container), is the group the place and the one
    said right after it pick from."""
    if before.group or not before.post or before.ref is not None or not before.attrs:
        return False
    if before.ctx in ("put", "dest") or ph.ctx in ("put", "dest") or ph.ref is not None:
        return False
    if not before.inside:
        return False
    placed = any(a.kind == "location" for a in ph.attrs)
    return placed and ph.one


def _partitive_group(ph: _Phrase, post: Token, vocab: Vocabulary) -> bool:
    """两个橙子里 / 两个红色的里面 / 这些苹果中: a counted group of objects closed by 里 or 中 is
    what a partitive picks from, not a place (篮子里 is a container, 桌子上 the platform)."""
    if post.lemma not in _PARTITIVE_POSTS:
        return False
    counted = (isinstance(ph.qty, int) and ph.qty > 1) or ph.all_strong or ph.all_weak
    ref = ph.ref
    if ref is None:
        return counted and bool(ph.attrs)
    if ref.kind == "platform" or (ref.names and ref.names <= vocab.containers):
        return False
    # 小红苹果里最靠前的那个: a kind of object (not a container) is a group to pick from too
    return counted or (ref.kind in ("name", "category") and ref.direct and bool(ref.names))


def _add_word(
    cur: _Phrase, t: Token, vocab: Vocabulary, resolver: Resolver
) -> Literal["ok", "new", "no"]:
    """Add a noun or attribute to the phrase: done, needs a new phrase, or not such a word."""
    ref = resolver.resolve(t.lemma, vocab)
    attrs = resolver.attributes(t.lemma)
    if attrs and not (ref is not None and ref.direct and ref.kind in _NAMED):
        if cur.ref is not None and cur.ref.kind == "platform":
            return "new"  # modifiers precede their noun: 桌上|小的青的 starts another phrase
        cur.attrs.extend(attrs)  # 橙 is a colour unless the scene has oranges
        if "最" in t.lemma and any(
            a.kind == "size" or (a.kind == "location" and a.key in _BY_DISTANCE) for a in attrs
        ):
            cur.most = True  # 最大的, 个头最小的, 最近的: the one that is most so
        return "ok"
    if ref is not None and ref.kind in _NAMED and (ref.direct or t.pos in ("NOUN", "X")):
        if cur.ref is not None and cur.ref.kind in _NAMED and not cur.last_word:
            return "new"
        if ref.kind == "platform" and cur.ref is not None and cur.ref.kind != "platform":
            return "new"  # 红苹果|桌上有几个: the things, then the table they are on
        served = ref.kind_of and cur.ref is not None and cur.ref.kind == "name" and cur.ref.direct
        if not served:  # 芥末碟: the wasabi in its dish, the table's bowl only a kind of dish
            cur.ref = ref  # adjacent nouns are a compound, head-final: 苹果篮子 is a basket
        return "ok"
    if ref is not None and (ref.kind == "pronoun" or (t.pos in ("NOUN", "X") and _is_content(t))):
        if cur.ref is not None and cur.ref.kind in _NAMED:
            return "new" if not cur.last_word else "ok"  # 苹果酱: keep the known part
        cur.ref = _compound(cur, ref, t, vocab, resolver)
        return "ok"
    return "no"


def _compound(cur: _Phrase, ref: Ref, t: Token, vocab: Vocabulary, resolver: Resolver) -> Ref:
    """Two nouns that name nothing of the scene said one after the other are one compound,
    head-final, when together they name a scene thing (法国 + 面包: 法国面包, the baguette)."""
    before = cur.ref
    if ref.kind != "unknown" or before is None or before.kind != "unknown" or not cur.last_word:
        return ref
    joined = resolver.resolve(before.word + t.lemma, vocab)
    return joined if joined is not None and joined.kind in _NAMED else ref


def _is_content(t: Token) -> bool:
    return t.pos in ("NOUN", "VERB", "ADJ", "X") and (is_han(t.text) or t.text.isalpha())


def _on_topic(ph: _Phrase, sort_cue: bool, asking: bool) -> bool:
    """An unknown noun is an object the user means only where an object is expected."""
    return ph.ctx is not None or sort_cue or asking or bool(ph.attrs) or ph.qty is not None


def _role(ph: _Phrase, asking: bool, vocab: Vocabulary, sort_cue: bool = False) -> Role | None:
    ref = ph.ref
    container = ref is not None and bool(ref.names) and ref.names <= vocab.containers
    place = ref is not None and ref.kind == "platform"
    loc_only = ref is None and bool(ph.attrs) and all(a.kind == "location" for a in ph.attrs)
    if loc_only and isinstance(ph.qty, int) and not ph.post and ph.ctx != "dest":
        return "obj"  # 左边两个, 前面三个: counted, so things (a destination is never counted)
    # 白色那个里面有什么: a description with no noun closed by 里面 is the container asked
    # about, when some container fits it
    unnamed_place = (
        ref is None
        and bool(ph.attrs)
        and ph.post
        and not ph.group
        and all(
            a.kind == "location" or any(vocab.can_be(c, a.key) for c in vocab.containers)
            for a in ph.attrs
        )
    )
    if asking:
        if place or (container and ph.post) or loc_only or unnamed_place:
            return "ask"
    elif ph.modifier:
        # 篮子里的那个 / 桌上的那个 said alone: where the object is (what "which one?" is
        # answered with); in a command the place is only where the objects are taken from
        return "ask" if (container or (place and not sort_cue)) and ph.ctx is None else None
    elif unnamed_place and ph.inside and ph.nominal and ph.qty is None and ph.ctx != "obj":
        return "dest"  # 棕色的那个里面，放两个柿子: only a container has an inside
    if asking:
        generic = ref is not None and ref.generic
        return None if generic and not ph.attrs else "obj"  # 有哪些东西: no restriction
    if ph.ctx == "dest":
        return "dest"
    if ph.ctx == "obj":  # 把桌上的东西, 拿篮子里的苹果: the platform or container is a source
        return None if place or (container and ph.post) else "obj"
    if ph.ctx == "put":
        return "dest" if container or place or ph.post or loc_only else "obj"
    if container or (place and ph.post) or loc_only:
        return "dest"
    if place and ph.nominal and not sort_cue:
        return "ask"  # 桌上的那个 said alone: the one on the table
    return None if place else "obj"


def _conjuncts_total(phrases: list[_Phrase], counts: list[Quantity | None]) -> int | None:
    """How many two or more phrases naming different things ask for, each with its own count
    or singular demonstrative (一个A和两个B: three; 那个A和那根B都: two, 都 gathering them);
    ``None`` when one of them is uncounted (A和B都: all of both) or two name one thing."""
    refs = [ph.ref.key if ph.ref is not None else None for ph in phrases]
    if len(phrases) < 2 or None in refs or len(set(refs)) < len(refs):
        return None
    total = 0
    for ph, q in zip(phrases, counts, strict=True):
        if isinstance(ph.qty, int):
            total += ph.qty
        elif ph.one or isinstance(q, int):
            total += q if isinstance(q, int) else 1
        else:
            return None
    return total


def _each_of_those_named(phrases: list[_Phrase]) -> int | None:
    """鸭子和梨，两个都放进盒子: a bare count said of as many phrases as it counts, each
    naming a different thing with no count of its own, is one of each (two: a duck and the
    pear), not "both" of the first (两个都 said of one kind is all of them). None otherwise."""
    named = [ph for ph in phrases if not ph.bare]
    counts = [ph for ph in phrases if ph.bare and isinstance(ph.qty, int)]
    refs = {ph.ref.key for ph in named if ph.ref is not None}
    if len(named) < 2 or len(counts) != 1 or len(refs) != len(named):
        return None
    if any(ph.qty is not None or ph.all_strong or ph.all_weak for ph in named):
        return None
    (count,) = counts
    return count.qty if count.qty == len(named) else None


def _indefinite(phrases: Sequence[_Phrase]) -> bool:
    """拿一个蛋挞, 挑个苹果: one thing of a kind, counted with a numeral and no demonstrative,
    place or superlative (那个蛋挞, 左边那个, 最大的 are particular ones): any of those that fit
    will do. The kind may be said first and the count after the verb (风车拿1个, 垫片整一个):
    the same one of a kind."""
    if len(phrases) == 2 and phrases[1].bare and phrases[0].qty is None:
        named, counted = phrases  # (梨一个 with no verb between counts per kind, 苹果两个，梨一个)
        verb = named.ctx is None and counted.ctx is not None
        if verb and not (counted.one or counted.there or counted.all_strong or counted.all_weak):
            phrases = (replace(named, qty=counted.qty),)
    if len(phrases) != 1:
        return False
    (ph,) = phrases
    ref = ph.ref
    return (
        ph.qty == 1
        and ref is not None
        and ref.kind == "name"
        and not (ph.one or ph.most or ph.there or ph.other or ph.ba or ph.pick or ph.also)
        and not any(a.kind == "location" for a in (*ph.attrs, *ref.attrs))
    )


def _each_the_only_one(phrases: list[_Phrase], vocab: Vocabulary) -> int | None:
    """Two or more phrases, uncounted, each naming a different kind the table holds one of
    (青口和柠檬 with one mussel and one lemon out): one of each, so as many as the kinds. None
    when a kind has several (虾和柠檬: how many shrimps is asked) or the scene is unknown."""
    if len(phrases) < 2 or not vocab.single:
        return None
    keys = []
    for ph in phrases:
        ref = ph.ref
        counted = ph.qty is not None or ph.all_strong or ph.all_weak
        if ref is None or ref.kind != "name" or counted or len(ref.names) != 1:
            return None
        if not ref.names <= vocab.single:
            return None
        keys.append(ref.key)
    return len(keys) if len(set(keys)) == len(keys) else None


def _quantity(ph: _Phrase, asking: bool) -> Quantity | None:
    if ph.all_strong:
        return "all"
    if isinstance(ph.qty, int):
        return "all" if ph.all_weak and ph.bare else ph.qty  # 两个都 = both
    if ph.all_weak:
        return "all"
    if ph.most and not asking:
        return 1  # 最大的苹果: a superlative picks one
    attrs = (*ph.attrs, *(ph.ref.attrs if ph.ref is not None else ()))
    if not asking and any(a.kind == "location" and a.key == "middle" for a in attrs):
        return 1  # 中间的橘子: the middle one is one (two of them have none, and the robot asks)
    described = ph.nominal or ph.ref is not None
    if ph.only and ph.attrs and described and not ph.one and not asking:
        return "all"  # 不过只要红的, 只拿大的, 只要小的饼干: every one of those, not "how many?"
    if ph.there and ph.bare and not asking:
        return 1  # 桌上那个 answering "not enough kiwis": the one on the table
    return 1 if ph.one and not ph.bare and not asking else None  # 那颗大的, 这辆车


def _any_one(tokens: Sequence[Token], labels: Sequence[Label], lists: WordLists) -> bool:
    """A free choice of one (哪个都行, 随便哪一个, 任意一个, 哪颗都可以), not of several (哪些)."""
    for t, lab in zip(tokens, labels, strict=True):
        if lab.label is not L.ANY or lab.negated:
            continue
        for at in range(len(t.lemma)):
            if t.lemma[at] in "哪一":
                rest = t.lemma[at + 1 :].removeprefix("一")
                if any(rest.startswith(w) for w in lists.measure_words - lists.collective_measures):
                    return True
    return False


def _retraction(clause: Sequence[L]) -> bool:
    """A clause that only takes back what came before: 哦不, 不对, 不是, 哎呀说错了."""
    return any(k in (L.NEG, L.NO, L.CORR) for k in clause) and all(
        k in (L.NEG, L.NO, L.CORR, L.QUAL, L.FUNC) for k in clause
    )


def _mention(phrases: Sequence[_Phrase], vocab: Vocabulary) -> Mention:
    """One mention from every phrase of a role (the first value of each field wins)."""
    out = Mention()
    for ph in phrases:
        ref = ph.ref
        attrs = describe((*ph.attrs, *(ref.attrs if ref else ())))
        names = ref.names if ref is not None and ref.kind in _NAMED else frozenset()
        if ref is not None and ref.kind == "platform":
            names = frozenset({PLATFORM}) & vocab.names
        size = attrs.get("size")
        out = replace(
            out,
            name=out.name or (ref.key if ref is not None and ref.kind in _NAMED else None),
            names=out.names | names,
            word=out.word or (ref.word if ref is not None else None),
            color=out.color or attrs.get("color"),
            size=out.size or (size if size in ("big", "small") else None),  # type: ignore[arg-type]
            shape=out.shape or attrs.get("shape"),  # type: ignore[arg-type]
            location=out.location or attrs.get("location"),  # type: ignore[arg-type]
            unknown_name=out.unknown_name
            or (ref.word if ref is not None and ref.kind == "unknown" else None),
            other=out.other or ph.other,
            most=out.most or (ph.most and size in ("big", "small")),
            # 红杯子里中间那个 (a partitive), 中间那个红汽车 (said with 中间): the group it is
            # the middle of keeps that colour and size (two red cars have no middle)
            group=out.group
            | (_said_of(attrs) if ph.group or _middle_of_itself(ph) else frozenset()),
        )
    kinds = {ph.ref.key for ph in phrases if ph.ref is not None and ph.ref.kind == "name"}
    if len(kinds) > 1:
        out = replace(out, word=None)  # 柠檬和罐子: each kind by its own name, no one word
    return out


def _middle_of_itself(ph: _Phrase) -> bool:
    """中间那个红汽车: 中间 with a colour or size and a noun of its own, picking from no group
    said before it (红苹果里中间的小苹果 picks among the red apples)."""
    return (
        ph.ref is not None
        and ph.ref.kind in _NAMED
        and not ph.pick
        and any(a.kind == "location" and a.key == "middle" for a in ph.attrs)
    )


def _said_of(attrs: Mapping[AttrKind, str]) -> frozenset[Literal["color", "size"]]:
    """The colour and size a group says (红杯子里: the colour)."""
    said: set[Literal["color", "size"]] = set()
    if attrs.get("color"):
        said.add("color")
    if attrs.get("size") in ("big", "small"):
        said.add("size")
    return frozenset(said)


def _affirm(tokens: Sequence[Token], labels: Sequence[Label], lists: WordLists) -> bool | None:
    """Yes / no from the first clause that says something; a clause that judges what was
    done wrong (你拿错了, 螺丝刀拿错了) says no."""
    words: list[str] = []
    judged = False
    for t, lab in zip(tokens, labels, strict=True):
        misdone = any(t.lemma.endswith(w) for w in lists.misdone)
        judged = judged or (lab.label is L.NO and misdone and not lab.negated)
        if lab.label is L.PUNCT:
            if words and _pause(t.text) and all(w in lists.qualifiers for w in words):
                words = []  # 嗯……: a hesitation, not a yes
            if words:
                break
            continue
        if lab.label is not L.QUAL:
            words.append(t.lemma)
    if len(words) > 1 and words[0] in ("我", "我们"):
        words = words[1:]
    if not words:
        return None
    joined = "".join(words)
    if _says(joined, lists.yes):
        return True
    if _says(joined, lists.no):
        return False
    if words[0] in lists.no_lead or (words[0] in lists.negators and len(words) > 1):
        return False
    if words[0] in lists.yes_lead:
        return True
    return False if judged else None


def _says(text: str, words: frozenset[str]) -> bool:
    """``text`` is one of ``words``, maybe repeated (对对对, 好好好)."""
    if text in words:
        return True
    for size in range(1, len(text) // 2 + 1):
        unit = text[:size]
        if len(text) % size == 0 and unit * (len(text) // size) == text and unit in words:
            return True
    return False
