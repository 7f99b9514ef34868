"""Chinese places that combine (issue 9 §1): rows, ordinals counted from a side, compound
directions. Read before the slots, as a grammar over the closed class of direction morphemes:

- a row or column: 前排 / 后面一排 / 中间那排 / 第二排 (counted from the front) / 左边一列;
- an ordinal from a side: 左边第二个 / 从右边数第三个 / 左起第二个 / 前面第一个;
- a compound direction: 左前方 / 右后边 / 前面靠左 (front, towards the left);
- a distance from the robot: 离机器人近一点 / 离你最远 (nearest / farthest).

Each place phrase is cut out of the text (its 的 stays, so 第二排的苹果 is still 苹果) and
returned with the position it had, so the slot filler's phrase there gets it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from sortbot.language.base import Location, Mention, Parse, Vocabulary
from sortbot.language.zh.numerals import parse_number

_SIDE: dict[str, Location] = {
    "左": "left",
    "右": "right",
    "前": "front",
    "后": "back",
}
_S = "[左右前后]"
#: A side word's suffix (左边, 前面, 左方, 右侧; northern 前头, 后头, with Beijing's 儿: 左边儿).
_SUFFIX = "(?:(?:边|面|方|侧|头)儿?)?"
#: The 儿 a Beijing speaker says after a place word (左前边儿, 最前头儿): the same place.
_ER = "儿?"
_NUM = "[一二两三四五六七八九十0-9]+"
#: How a count from a side is said after it: 左边数第二个, 左起, 左边数来 / 数过来 (Taiwan),
#: 右边算起.
_COUNTED = "(?:开始数|开始算|数过来|数过去|数起来|算起来|数起|数来|算起|算来|数|起)"
#: A row word; 行 asking "is that OK" (放左边行吗, 行不行, 行吧, 行了) is none.
_ROW_WORD = "(?:[排列]|行(?![吗么不吧啊呀啦了嘛哦？?]))"
#: 头一排 / 头排 (northern): the first row, as 第一排; 里头 / 前头 before it stay theirs.
_ROW = re.compile(
    rf"(?:(?:(?P<rev>倒数)?第(?P<n>{_NUM})|(?<![里外前后上下])(?P<head>头)一?)(?P<k1>{_ROW_WORD})"
    rf"|(?P<side>{_S}|中间){_SUFFIX}(?:的)?(?:那一|这一|一|那|这)?(?P<k2>{_ROW_WORD}))"
)
#: The way a count goes, said after its side: 从左往右数, 从右到左数, 从前向后数.
_TOWARDS = rf"(?:(?:往|向|到|朝){_S}{_SUFFIX})?"
_RANK = re.compile(
    rf"(?:从)?(?P<side>{_S}){_SUFFIX}{_TOWARDS}{_COUNTED}?(?:的)?第(?P<n>{_NUM})(?:个|只|颗|辆|根|块|本|支|件|瓶|把|串|盒)?"
)
#: 第二个 with no side said: counted from the left, as one reads a row (第二排 is a row).
_BARE_RANK = re.compile(rf"(?P<rev>倒数)?第(?P<n>{_NUM})(?:个|只|颗|根|块|串|瓶|件|把|盒)")
#: The side a bare ordinal is counted from, said after it (第二个甜筒，从左边数 / 右边数起 /
#: 从右往左数): with its count verb, or it would be a destination (第二个放右边).
_COUNTED_AFTER = re.compile(
    rf"[，,、]?(?:从)?(?P<side>{_S}){_SUFFIX}{_TOWARDS}"
    "(?:开始数|开始算|数过来|数过去|数起来|算起来|数起|数来|算起|算来|数|算|起)"
)
_OPPOSITE: dict[Location, Location] = {
    "left": "right", "right": "left", "front": "back", "back": "front"
}  # fmt: skip
#: 最左边 / 最前面 / 最靠后: the first from that side (a superlative picks one).
_MOST = re.compile(
    rf"最(?:靠)?(?:(?P<side>[左右]){_SUFFIX}|(?P<fb>[前后])(?:(?:边|面|方|侧|头){_ER}|(?=的|[那这一]|排)))"
)  # 最后把… / 最前 alone is "finally" / "first", 最后面的 / 最后那个 / 最前排 a place
_COMPOUND = re.compile(
    rf"(?P<a>[左右])(?P<b>[前后])(?:方|边|面|角){_ER}"
    rf"|(?P<c>[前后])(?P<d>[左右])(?:方|边|面|角){_ER}"
    rf"|(?P<e>[前后]){_SUFFIX}(?:靠|偏)(?P<f>[左右]){_SUFFIX}"
    rf"|(?P<g>[前后])(?:边|面|方|头){_ER}(?P<h>[左右])(?:边|面|方|侧){_ER}"  # 后面左边那个
    rf"|(?P<i>[左右])(?:边|面|侧){_ER}(?P<j>[前后])(?:边|面|方|头){_ER}"  # 右边前面的
)

#: A depth said as a row next to a count or a superlative from a side: 前头左数第二个 /
#: 前头最右边那个 / 从右数第二个，前头的 (the front row, counted from that side). Only the
#: separators between the two may stand between them.
_DEPTH = rf"(?<![最往向到朝靠偏从])(?P<fb>[前后])(?:边|面|方|头){_ER}"
_DEPTH_BEFORE = re.compile(rf"{_DEPTH}(?:的)?(?:[，,、])?$")
_DEPTH_AFTER = re.compile(
    rf"^(?:的)?(?:那个|那只|这个)?[，,、]{_DEPTH}(?:那排|这排|一排)?(?:的)?(?=$|[，,、])"
)

#: Distance from the robot (离机器人近一点, 离你最远): nearest / farthest, by distance, not by x.
_FROM = re.compile(
    r"离(?:机器人|机械臂|手臂|你|我)(?:这边|那边)?(?P<m>最)?(?:更|比较|稍微)?(?P<d>近|远)(?:一点|一些|点|些)?"
    r"|(?P<m2>最)?(?:更|比较)?(?P<n>靠近|挨着)(?:机器人|机械臂|你|我)(?:一点|一些|点|些)?"
    r"|(?P<m3>最)(?P<d3>近|远)(?:机器人|机械臂|手臂|你|我)(?:这边|那边)?"  # 最近你 (Cantonese order)
)


@dataclass(frozen=True)
class ZhPlace:
    """A place phrase found in the text, at ``start`` of the text left after the cut."""

    start: int
    location: Location | None = None
    also: Location | None = None
    rank: int | None = None
    row: Location | None = None
    row_rank: int | None = None
    dest: bool = False  # said under a negated placing verb (不要放后面左边那个)
    depth: bool = False  # a bare 前头 / 后面 said with a count from a side (前头左数第二个)


def with_denied_places(parse: Parse, places: tuple[ZhPlace, ...], vocab: Vocabulary) -> Parse:
    """The parse with a place said under a negation as what is left out: one of the
    containers after a negated placing verb (不要放后面左边那个), else one of the objects
    (不要最左边那个); a second such place is not understood (said back)."""
    if parse.exclude is not None or len(places) > 1:
        return replace(parse, unknown=(*parse.unknown, "不要"))
    (p,) = places
    left_out = _placed(Mention(), p)
    if p.dest:
        left_out = replace(left_out, names=vocab.containers)
    return replace(parse, exclude=left_out)


def counts_from(text: str) -> bool:
    """``text`` is only the side a count goes from, said after its ordinal (从右边数, 左边数起).

    >>> counts_from("从右边数"), counts_from("左边数起"), counts_from("放右边")
    (True, True, False)
    """
    return _COUNTED_AFTER.fullmatch(text.strip(" ，,")) is not None


def read_places(text: str) -> tuple[str, tuple[ZhPlace, ...]]:
    """The text without its combined place phrases, and the places.

    >>> read_places("把第二排左边第一个苹果放到盒子里")
    ('把苹果放到盒子里', (ZhPlace(start=1, location=None, also=None, rank=None, row='front', row_rank=2, dest=False, depth=False), ZhPlace(start=1, location='left', also=None, rank=1, row=None, row_rank=None, dest=False, depth=False)))
    >>> read_places("左前方的苹果")[1][0].also
    'front'
    >>> read_places("从右往左数第三个放盒子里")
    ('放盒子里', (ZhPlace(start=0, location='right', also=None, rank=3, row=None, row_rank=None, dest=False, depth=False),))
    >>> read_places("第三个梨，从右边数")
    ('梨', (ZhPlace(start=0, location='right', also=None, rank=3, row=None, row_rank=None, dest=False, depth=False),))
    """
    found: list[tuple[int, int, ZhPlace | None]] = []
    for m in _ROW.finditer(text):
        if m.group("n") or m.group("head"):
            n = parse_number(m.group("n")) if m.group("n") else 1
            if n is None:
                continue
            # 倒数第二排: counted from the other end (the back; 列 from the right)
            rev = bool(m.group("rev"))
            row: Location = (
                ("right" if rev else "left")
                if m.group("k1") == "列"
                else ("back" if rev else "front")
            )
            found.append((m.start(), m.end(), ZhPlace(0, row=row, row_rank=n)))
        else:
            side = m.group("side")
            found.append((m.start(), m.end(), ZhPlace(0, row=_SIDE.get(side, "middle"))))
    for m in _RANK.finditer(text):
        n = parse_number(m.group("n"))
        if n is None or _overlaps(found, m.start(), m.end()):
            continue
        found.append((m.start(), m.end(), ZhPlace(0, location=_SIDE[m.group("side")], rank=n)))
    for m in _BARE_RANK.finditer(text):
        n = parse_number(m.group("n"))
        if n is None or _overlaps(found, m.start(), m.end()):
            continue
        first: Location = "left"
        side = _COUNTED_AFTER.search(text, m.end())
        if side is not None and not _overlaps(found, side.start(), side.end()):
            first = _SIDE[side.group("side")]
            found.append((side.start(), side.end(), None))  # said of the rank: cut, no place
        if m.group("rev"):
            first = _OPPOSITE[first]  # 倒数第二个: from the other end
        found.append((m.start(), m.end(), ZhPlace(0, location=first, rank=n)))
    for m in _MOST.finditer(text):
        if not _overlaps(found, m.start(), m.end()):
            side = _SIDE[m.group("side") or m.group("fb")]
            found.append((m.start(), m.end(), ZhPlace(0, location=side, rank=1)))
    found += _depth_rows(text, found)
    for m in _FROM.finditer(text):
        if not _overlaps(found, m.start(), m.end()):
            near = m.group("n") or "近" in (m.group("d"), m.group("d3"))
            where: Location = "nearest" if near else "farthest"
            most = 1 if m.group("m") or m.group("m2") or m.group("m3") else None  # 离我最近的
            found.append((m.start(), m.end(), ZhPlace(0, location=where, rank=most)))
    for m in _COMPOUND.finditer(text):
        if _overlaps(found, m.start(), m.end()):
            continue
        g = m.groupdict()
        lr = g["a"] or g["d"] or g["f"] or g["h"] or g["i"]
        fb = g["b"] or g["c"] or g["e"] or g["g"] or g["j"]
        found.append((m.start(), m.end(), ZhPlace(0, location=_SIDE[lr], also=_SIDE[fb])))
    found.sort(key=lambda f: f[0])
    out_text, places, cut = "", [], 0
    for start, end, place in found:
        out_text += text[cut:start]
        cut = end
        if place is None:
            continue
        places.append(ZhPlace(len(out_text), place.location, place.also, place.rank,
                              place.row, place.row_rank, depth=place.depth))  # fmt: skip
    out_text += text[cut:]
    return out_text, tuple(places)


#: Words after which a phrase says where things go (the destination), not which ones.
_DEST_MARKERS = ("放到", "放进", "放在", "到", "进", "入")
#: A placing verb with 去 (Taiwan 放去, 丢去, 拿去放): where it goes comes next.
_GO_TO = re.compile("[放丢扔摆搁塞装收送搬移挪]去")


def with_places(
    parse: Parse, text: str, places: tuple[ZhPlace, ...], placing: frozenset[int] = frozenset()
) -> Parse:
    """The parse with each place on the phrase it was said in: the destination when it comes
    after a destination marker or right after a placing verb or marker (``placing``: the
    offsets where one ends; 放左前方那个盒子, 拿去左边的盒子), and a row never names a
    container; else the object; a bare answer that is both keeps both."""
    starts = [text.find(m) for m in _DEST_MARKERS if m in text]
    starts += [m.start() for m in _GO_TO.finditer(text)][:1]
    dest_from = min(starts) if starts else len(text) + 1
    obj, dest = parse.obj, parse.dest
    asked = parse.ask_location
    if (
        parse.interrogative is not None
        and asked is not None
        and not asked.empty
        and obj.empty
        and dest.empty
        and all(p.row is None for p in places)
    ):
        # 后头左边那个蓝的里头装的啥？: the place is the container's asked about, not of
        # what it holds
        for p in places:
            asked = _placed(asked, p)
        return replace(parse, ask_location=asked)
    # a bare place answers whichever was asked, unless a count makes it the objects' (两个，最左边的)
    # or a verb of sorting makes it a command (把最右边那个收起来: what is tidied away)
    both = obj == dest and (not obj.empty or parse.qty is None) and not parse.sort_cue
    for p in places:
        after = p.start > dest_from or p.start in placing
        if p.depth and after:
            continue  # 放后面左边第一个盒子里: of a container only its count from the side
        # after a destination marker, or said of a container alone (右边前面的盒子)
        of_dest = after or (obj.empty and parse.qty is None and not parse.sort_cue)
        to_dest = p.row is None and of_dest and (not dest.empty or after)
        if to_dest and (not both or after):  # 放到后面右边那个里面: where to
            dest = _placed(dest, p)
        else:
            obj = _placed(obj, p)
            if both and (p.row is None or not placing):
                # (前头一排收一哈: with a placing verb a row is of the things put, never of
                # where they go; a bare answer, 前排左边第二个, answers whichever was asked)
                dest = _placed(dest, p)
    placed_only = replace(dest, location=None, also=None, rank=None).empty
    if any(p.row for p in places) and obj.name is None and not both and placed_only:
        # 后排中间的那个: a row is of objects, so the place said with it is the object's too;
        # a destination said by more than a place (第二排那个白的，放粉的里) stays the destination
        obj = replace(obj, location=obj.location or dest.location, also=obj.also or dest.also)
        dest = Mention()
    qty = parse.qty
    if qty is None and _singles_out(obj, text, places):
        qty = 1
    if qty == "all" and obj.rank is not None and obj.rank != parse.obj.rank:
        qty = 1  # A和右数第一支，都放…: 都 gathers the parts, and an ordinal says one
    return replace(parse, obj=obj, dest=dest, qty=qty)


#: A singular demonstrative right after a place phrase (第二排靠左的那个, 左前方这颗).
_ONE_AFTER = re.compile("的?[那这]一?[个颗只枚件块根条粒辆台支本片]")


def _singles_out(obj: Mention, text: str, places: tuple[ZhPlace, ...]) -> bool:
    """The object place names one position: a rank (左边第二个, 最左边的), a corner (左前方),
    a side within a row (第二排靠右), or a place said with 那个 (前排靠左的那个)."""
    if obj.rank is not None or obj.also is not None:
        return True
    if obj.row is not None and obj.location is not None:
        return True
    return obj.placed and any(_ONE_AFTER.match(text, p.start) for p in places)


def _placed(m: Mention, p: ZhPlace) -> Mention:
    out = m
    if p.row is not None:
        out = replace(out, row=p.row, row_rank=p.row_rank)
    if p.location is not None:
        out = replace(out, location=p.location, also=p.also, rank=p.rank)
    return out


def _depth_rows(
    text: str, found: list[tuple[int, int, ZhPlace | None]]
) -> list[tuple[int, int, ZhPlace | None]]:
    """The rows a bare 前头 / 后面 names right before or after a place counted from the left or
    the right (前头左数第二个: the second from the left of the front row)."""
    out: list[tuple[int, int, ZhPlace | None]] = []
    for start, end, place in list(found):
        if place is None or place.row is not None or place.location not in ("left", "right"):
            continue
        if place.rank is None or place.also is not None:
            continue
        before = _DEPTH_BEFORE.search(text, 0, start)
        after = _DEPTH_AFTER.search(text[end:])
        if before is not None and not _overlaps(found + out, before.start(), before.end()):
            row: Location = _SIDE[before.group("fb")]
            out.append((before.start(), before.end(), ZhPlace(0, row=row, depth=True)))
        elif after is not None and not _overlaps(found + out, end, end + after.end()):
            row = _SIDE[after.group("fb")]
            out.append(
                (end + after.start("fb"), end + after.end(), ZhPlace(0, row=row, depth=True))
            )
    return out


def _overlaps(found: list[tuple[int, int, ZhPlace | None]], start: int, end: int) -> bool:
    return any(s < end and start < e for s, e, _ in found)
