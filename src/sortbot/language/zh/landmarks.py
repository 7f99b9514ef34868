"""Chinese landmark phrases (issue 9): a thing told by where it stands to another.

- postposed: 碗旁边的梨 / 篮子前面的那个 / 红色的碗边上那个 / 两个苹果中间的 / 碗和篮子之间的,
  and as the place of a question: 碗旁边有什么 / 篮子前面有几个苹果;
- preposed: 挨着蓝杯子的苹果 / 靠着篮子的那个 / 最靠近篮子的 / 离碗最近的梨 / 离篮子最远的.

The landmark is the noun phrase next to the relation word (read back to the verb, 把 or
punctuation before it); it is read as a phrase of its own (it may have a colour, a size, a
place: 左边那个篮子旁边的), and the phrase with the relation is cut out of the text (its 的
stays, so 碗旁边的梨 is still 的梨), like the places of :mod:`places`. The cut is returned with
the position it had, so the phrase there gets the landmark.

A side word (左边, 前面) is a landmark's side only where it cannot be the thing's own place:
after a container (篮子前面的那个), or after another kind of thing with 的 (蓝杯子左边的那个,
杯子左边的苹果); 左边的苹果 and 桌子左边的 stay places of the table. 中间 is "between" only after
two landmarks (碗和篮子中间的, 两个苹果中间的); 三个苹果中间的 is the middle one.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace

from sortbot.language.base import Landmark, Mention, Parse, Relation
from sortbot.language.zh.names import PLATFORM

_BESIDE = "旁边|边上|旁|附近|跟前|身边|隔壁|周围|一旁"
#: Measure words of one thing after a demonstrative (那个, 那节, 这张, 那团).
_ONE = "个颗只枚件块根条粒辆台支枝本片串节张团盏把瓶包卷袋盒罐"
#: A demonstrative and its measure word: a noun phrase of its own starts there (挨着印泥那个).
_POINTED = rf"[那这哪]一?[{_ONE}]"
_SIDES: dict[str, Relation] = {
    "左": "left_of",
    "右": "right_of",
    "前": "front_of",
    "后": "behind",
}
#: A relation word after its landmark, then what must follow (的, a demonstrative, a count).
_POSTPOSED = re.compile(
    rf"(?P<rel>{_BESIDE}|(?P<side>[左右前后])(?:手边|边|面|方|侧|头)|背后|(?P<mid>中间|之间|当中))"
    rf"(?=的|{_POINTED}|[一两二三四五六七八九十]+[个颗只根串条]|有|还有)"
)
#: A relation verb before its landmark, up to the 的 that ends the clause (挨着蓝杯子的) or the
#: demonstrative that opens the thing's own phrase (挨着印泥那个托盘, 挨着大的那个).
_PREPOSED = re.compile(
    r"(?P<most>最|更|比较)?(?P<rel>紧挨着|挨着|靠着|紧靠着|贴着|挨近|靠近|紧邻|邻近)"
    rf"(?P<lm>[^，,。；;！!？?的]{{1,10}}?)(?=的|{_POINTED})"
)
#: 离 + landmark + (最) 近 / 远: the one nearest to / farthest from it.
_DISTANCE = re.compile(
    r"离(?P<lm>[^，,。；;！!？?离]{1,10}?)(?:最|更|比较|稍微)?(?P<d>近|远)(?:一点|一些|点|些)?(?=的|[那这])"
)
#: Not landmarks: the robot and the user (离你最近 is a distance from the robot, places.py).
_SELF = frozenset({"机器人", "机械臂", "手臂", "你", "我", "我们", "你这边", "我这边", "你那边"})
#: What may come before a postposed landmark's noun phrase and ends it (a verb, 把, a marker,
#: a pause or a dash, which repairs what came before: 托盘——右边的 is the right tray; or the
#: 靠/偏 of a thing's own place: 靠左边的那个 is the one on the left, not left of 靠).
_STOP = re.compile(
    r"[，,。；;！!？?：:、—~…]|-{2,}|\.{2,}|把|将|拿|抓|取|要|放|是|给|帮|请|在|到|进|从|离|靠|偏"
)
_AND = re.compile(r"和|跟|与")
#: The verb of a relative clause before its landmark (放在碗前面的, 在篮子旁边的).
_LOCATIVE = ("放在", "摆在", "搁在", "位于", "就在", "在")
_PAIR = re.compile(r"(?P<a>.+?)(?:和|跟|与|同)(?P<b>.+)")
_TWO = re.compile(r"^(?:这|那)?(?:两|二|俩)")
_LONGEST = 10
#: Postpositions that make the words before a side a group picked from (红苹果里右边那个).
_WITHIN = ("里", "里面", "里头", "中", "当中", "之中")

Reader = Callable[[str], Mention]


@dataclass(frozen=True)
class ZhLandmark:
    """A landmark phrase found in the text, at ``start`` of the text left after the cut."""

    start: int
    landmark: Landmark


def read_landmarks(
    text: str, mention: Reader, containers: frozenset[str], stops: frozenset[int] = frozenset()
) -> tuple[str, tuple[ZhLandmark, ...]]:
    """The text without its landmark phrases, and the landmarks.

    ``mention`` reads a landmark's own phrase (a :class:`Mention`; its ``names`` say what it
    is); ``containers`` are the names that can be a destination; ``stops``, the offsets where
    a sorting verb of the speaker's ends (搁, 挪, 装 as the tokens say, beside the verbs
    ``_STOP`` knows): no landmark phrase reaches back over one (把海绵搁右边的篮子里: 右边 is
    the basket's place, not the right of the sponge).

    >>> read = lambda t: Mention(name=t[-1], names=frozenset({t[-1]}))
    >>> out, found = read_landmarks("把碗旁边的梨放到篮子里", read, frozenset({"碗"}))
    >>> out, found[0].landmark.relation, found[0].landmark.what.name
    ('把的梨放到篮子里', 'beside', '碗')
    """
    found: list[tuple[int, int, Landmark]] = []
    for m in _PREPOSED.finditer(text):
        lm = m.group("lm").strip()
        what = _landmark(lm, mention, described_ok=True)
        if what is None:
            continue
        relation: Relation = "nearest_to" if m.group("most") else "beside"
        found.append((m.start(), m.end(), Landmark(relation, what)))
    for m in _DISTANCE.finditer(text):
        if _overlaps(found, m.start(), m.end()):
            continue
        what = _landmark(m.group("lm").strip(), mention)
        if what is not None:
            relation = "nearest_to" if m.group("d") == "近" else "farthest_from"
            found.append((m.start(), m.end(), Landmark(relation, what)))
    for m in _POSTPOSED.finditer(text):
        if _overlaps(found, m.start(), m.end()):
            continue
        start = _phrase_start(text, m.start(), pair=bool(m.group("mid")))
        start = max((e for e in stops if start <= e <= m.start()), default=start)
        lm = text[start : m.start()]
        if not lm or lm.endswith(("的", *_WITHIN)):
            continue  # 红苹果里右边那个: the right one of the red apples, no landmark
        got = _postposed(m, lm, text[m.end() :], mention, containers)
        if got is not None:
            if text.startswith("的", m.end()):
                # 放在碗前面的那个梨: the verb of the relative clause goes with it
                start -= next((len(v) for v in _LOCATIVE if text.endswith(v, 0, start)), 0)
            found.append((start, m.end(), got))
    found.sort(key=lambda f: f[0])
    out, marks, cut = "", [], 0
    for start, end, landmark in found:
        out += text[cut:start]
        marks.append(ZhLandmark(len(out), landmark))
        cut = end
    return out + text[cut:], tuple(marks)


def _postposed(
    m: re.Match[str], lm: str, after: str, mention: Reader, containers: frozenset[str]
) -> Landmark | None:
    if m.group("mid"):
        pair = _PAIR.match(lm)
        if pair:
            a, b = _landmark(pair.group("a"), mention), _landmark(pair.group("b"), mention)
            return Landmark("between", a, b) if a is not None and b is not None else None
        if not _TWO.match(lm):
            return None  # 苹果中间的 / 三个苹果中间的: the middle one, not "between"
        what = _landmark(lm, mention)
        return Landmark("between", what) if what is not None else None
    if m.group("side") or m.group("rel") == "背后":
        relation = _SIDES[m.group("side")] if m.group("side") else "behind"
        what = _landmark(lm, mention, counted_ok=False)
        if what is None:
            return None
        if _side_of_landmark(what, after, mention, containers):
            return Landmark(relation, what)
        if m.group("side") and what.names and _pointed_alone(lm, after, mention):
            return Landmark(relation, what, own_place=True)
        return None
    what = _landmark(lm, mention)
    return Landmark("beside", what) if what is not None else None


def _side_of_landmark(
    what: Mention, after: str, mention: Reader, containers: frozenset[str]
) -> bool:
    """左边/前面 after ``what`` is a side of it, not the thing's own place: ``what`` is a
    container, or another kind than the noun after (杯子左边的苹果), or 的 follows and no noun
    of its own kind (蓝杯子左边的那个)."""
    if (what.names and what.names <= containers) or after.startswith(("有", "还有")):
        return True  # 篮子前面的那个, 蓝杯子后面有什么
    head = mention(_own_phrase(after.removeprefix("的"))) if after else Mention()
    if head.names and what.names:
        return not (head.names & what.names)
    return after.startswith("的") and not head.names


def _pointed_alone(lm: str, after: str, mention: Reader) -> bool:
    """A demonstrative with no noun of its own follows the side word (修正液右手边那个, 灯泡后头
    那个红的): the one on that side of the thing, or, where several such things stand, the one
    on that side among them (苹果左边那个); the scene decides (``Landmark.own_place``). A side
    said as a superlative (第一排最右边那个) is a place only."""
    if lm.endswith(_DEGREE) or not re.match(_POINTED, after):
        return False
    return not mention(_own_phrase(after)).names


#: Words of degree before a side: the side is a superlative place (最右边, 更靠左).
_DEGREE = ("最", "更", "比较", "稍微")


def _own_phrase(after: str) -> str:
    """The noun phrase that opens ``after``, up to the verb, marker or pause that ends it
    (那个放到碗里: 那个; the bowl is the destination's)."""
    end = _STOP.search(after)
    return after[: end.start()] if end else after


def _landmark(
    lm: str, mention: Reader, counted_ok: bool = True, described_ok: bool = False
) -> Mention | None:
    """The landmark's own description, or None when the words are no landmark (nothing
    named, the platform, the robot or the user, or a count where a count makes a partitive);
    after a relation verb a colour or a size alone describes one too (挨着大的那个: the big
    one)."""
    lm = lm.strip()
    if not lm or lm in _SELF or len(lm) > _LONGEST:
        return None
    if not counted_ok and re.match(r"^[这那]?[一两二三四五六七八九十几俩仨]", lm):
        return None  # 两个苹果左边那个: the left one of the two
    what = mention(lm)
    if what.name == PLATFORM or PLATFORM in what.names:
        return None
    described = described_ok and (what.color is not None or what.size is not None)
    if not (what.name or what.names or what.unknown_name or described):
        return None
    return replace(what, near=None)


def _phrase_start(text: str, end: int, pair: bool = False) -> int:
    """Where the noun phrase ending at ``end`` starts: after the last verb, 把, marker or
    punctuation before it (or 和, unless two landmarks are joined: 碗和篮子中间), at most
    _LONGEST characters back."""
    start = max(0, end - _LONGEST * (2 if pair else 1))
    last = start
    for m in _STOP.finditer(text, start, end):
        last = m.end()
    if not pair:
        for m in _AND.finditer(text, last, end):
            last = m.end()
    return last


def _overlaps(found: list[tuple[int, int, Landmark]], start: int, end: int) -> bool:
    return any(s < end and start < e for s, e, _ in found)


#: Words after which a phrase says where things go (the destination), not which ones.
_DEST_MARKERS = ("放到", "放进", "放在", "到", "进", "入")


def with_landmarks(parse: Parse, text: str, marks: tuple[ZhLandmark, ...]) -> Parse:
    """The parse with each landmark on the phrase it was said in: the destination's after a
    destination marker (放进碗旁边的篮子里), else the object's; a bare answer that is both
    (挨着蓝杯子的) keeps both, for the slot asked to decide. "The nearest to" picks one."""
    starts = [text.find(m) for m in _DEST_MARKERS if m in text]
    dest_from = min(starts) if starts else len(text) + 1
    retracted = max((m.end() for m in _RETRACT.finditer(text)), default=0)
    marks = tuple(m for m in marks if m.start >= retracted)  # 碗旁边的…不对，大番茄: taken back
    obj, dest = parse.obj, parse.dest
    both = obj == dest and not parse.sort_cue  # 修正液右手边那个，收一下: the object's only
    qty = parse.qty
    for mark in marks:
        # after a destination marker, or said of a container alone (碗旁边的盒子)
        of_dest = mark.start > dest_from or (obj.empty and not parse.sort_cue)
        if of_dest and not dest.empty and not both:
            dest = replace(dest, near=mark.landmark)
            continue
        obj = replace(obj, near=mark.landmark)
        if both:
            dest = replace(dest, near=mark.landmark)
        superlative = mark.landmark.relation in ("nearest_to", "farthest_from")
        if qty is None and (superlative or _ONE_AFTER.match(text, mark.start)):
            qty = 1  # 离碗最近的, 篮子旁边的那个: one object
    return replace(parse, obj=obj, dest=dest, qty=qty)


#: A self-repair that takes back what came before it (…不对，/ 哦不，/ 说错了，).
_RETRACT = re.compile(r"(?:不对|哦不|说错了|错了|不是不是)[，,]")
#: A singular demonstrative right after the landmark phrase (篮子旁边的那个, 碗前面这只).
_ONE_AFTER = re.compile(rf"的?[那这]一?[{_ONE}]")
