"""Each language's grammar for the robot's sentences: noun phrases (counts, articles, plurals,
measure words), places, lists and choices, agreement.

Templates live in the phrasebooks (``data/phrases/<lang>.json``); what cannot be a template —
how words combine — lives here, one class per language, found by :func:`wording_for` from a
table. A third language is a phrasebook and one more class, never a branch on its code.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, Protocol

from sortbot import data_dir
from sortbot.dialogue.errors import DialogueError
from sortbot.language.lexicon import NOUN_SUFFIXES, Lexicon
from sortbot.language.text import is_han

EN_NUMBERS = [
    "zero",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
    "thirteen",
    "fourteen",
    "fifteen",
    "sixteen",
    "seventeen",
    "eighteen",
    "nineteen",
    "twenty",
]
_EN_PLURAL_O = {"tomato", "potato", "mango", "echo", "hero"}
#: Nouns with no singular: counted in pairs ("a pair of pliers", "two pairs of scissors").
_EN_PAIRS = {
    "pliers", "scissors", "tongs", "tweezers", "glasses", "goggles", "binoculars",
    "trousers", "pants", "shorts", "jeans", "headphones",
}  # fmt: skip
_EN_LOCATION = {
    "left": "on the left",
    "right": "on the right",
    "front": "at the front",
    "back": "at the back",
    "middle": "in the middle",
    "nearest": "nearest to me",
    "farthest": "farthest from me",
    "ends": "at each end",
}
_ZH_DIGITS = "零一二三四五六七八九"


@dataclass(frozen=True)
class Phrase:
    """What a noun phrase describes: ``count`` things (None = unspecified, "all")."""

    name: str | None
    color: str | None = None
    size: str | None = None
    location: str | None = None
    noun: str | None = None  # the word to use instead of the lexicon's word for ``name``
    near: str | None = None  # where it stands to a landmark, in words ("next to the blue cup")


@dataclass(frozen=True)
class PlaceParts:
    """A place key (:attr:`sortbot.language.base.Mention.place_key`) taken apart."""

    location: str | None = None
    also: str | None = None
    rank: int | None = None
    row: str | None = None
    row_rank: int | None = None


def parse_place(key: str) -> PlaceParts:
    """The parts of a place key (location, what it combines with, ranks, row).

    >>> parse_place("row:front#2 back left#3")
    PlaceParts(location='left', also='back', rank=3, row='front', row_rank=2)
    """
    row = row_rank = location = also = rank = None
    words = key.split()
    if words and words[0].startswith("row:"):
        head, _, n = words.pop(0)[4:].partition("#")
        row, row_rank = head, int(n) if n.isdigit() else None
    if words:
        last, _, n = words[-1].partition("#")
        location, rank = last, int(n) if n.isdigit() else None
        also = words[0] if len(words) > 1 else None
    return PlaceParts(location, also, rank, row, row_rank)


_EN_ORDINALS = ["zeroth", "first", "second", "third", "fourth", "fifth", "sixth", "seventh",
                "eighth", "ninth", "tenth"]  # fmt: skip


#: Where an object is on the platform: front/back and left/right/middle.
Depth = Literal["front", "back", ""]
Side = Literal["left", "right", "middle"]


class Wording(Protocol):
    """How one language combines words (everything else is a phrasebook template)."""

    #: between two sentences of one reply ("Got it: … instead of …. " + the next one)
    sentence_gap: str

    def np(self, p: Phrase, count: int | str | None, definite: bool = False) -> str: ...

    def number(self, n: int) -> str: ...

    def plural(self, noun: str) -> str:
        """The plural ``np`` says of ``noun`` (a noun with no plural form: itself)."""
        ...

    def be(self, count: int) -> str:
        """The copula agreeing with the first of ``count`` things listed ("there is a … and
        two …")."""
        ...

    def location(self, key: str) -> str: ...

    def join(self, parts: Sequence[str], last: str) -> str: ...

    def choices(self, parts: Sequence[str]) -> str:
        """Alternatives phrased as a choice: "a or b", "a, b, or c"."""
        ...

    def container(self, noun: str, location: str | None) -> str:
        """A container by its place: "the left basket", "左边的篮子"."""
        ...

    def side(self, depth: Depth, side: Side, x: float | None, y: float | None) -> str:
        """Where on the platform: "at the front left (x 0.35 m, y 0.15 m)" (no coordinates
        when they are None)."""
        ...

    def quote(self, words: Sequence[str]) -> str:
        """The user's own words said back: "'florp', 'zorb'"."""
        ...

    def capital(self, text: str) -> str:
        """``text`` as the start of a sentence."""
        ...

    def which(self, single: bool, measure: str) -> str:
        """The pronoun of "which one(s)" for one thing or several (counted by ``measure``)."""
        ...

    def measure(self, p: Phrase) -> str:
        """The measure word a count of the phrase's noun takes (一根香蕉: 根; English: none)."""
        ...


class EnglishWording:
    sentence_gap = " "

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon

    def be(self, count: int) -> str:
        return "is" if count == 1 else "are"

    def choices(self, parts: Sequence[str]) -> str:
        if len(parts) <= 2:
            return " or ".join(parts)
        return ", ".join(parts[:-1]) + ", or " + parts[-1]

    def container(self, noun: str, location: str | None) -> str:
        return f"the {location} {noun}" if location else f"the {noun}"

    def side(self, depth: Depth, side: Side, x: float | None, y: float | None) -> str:
        coords = f" (x {x:.2f} m, y {y:.2f} m)" if x is not None and y is not None else ""
        if side == "middle" and not depth:
            return "in the middle" + coords
        return "at the " + " ".join(w for w in (depth, side) if w and w != "middle") + coords

    def quote(self, words: Sequence[str]) -> str:
        return ", ".join(f"'{w}'" for w in words)

    def capital(self, text: str) -> str:
        return text[:1].upper() + text[1:]

    def which(self, single: bool, measure: str) -> str:
        return "one" if single else "ones"

    def measure(self, p: Phrase) -> str:
        return ""

    def number(self, n: int) -> str:
        return EN_NUMBERS[n] if 0 <= n < len(EN_NUMBERS) else str(n)

    def plural(self, noun: str) -> str:
        """``apple`` -> ``apples``; a noun already plural as named ("sprinkles", "series",
        "pliers") stays as it is.

        >>> w = EnglishWording(Lexicon.__new__(Lexicon))
        >>> [w.plural(n) for n in ("cherry", "box", "sprinkles", "glass", "bus", "mango")]
        ['cherries', 'boxes', 'sprinkles', 'glasses', 'buses', 'mangoes']
        """
        if noun in _EN_PAIRS or (noun.endswith("es") and len(noun) > 3):
            return noun
        if noun.endswith("y") and len(noun) > 1 and noun[-2] not in "aeiou":
            return noun[:-1] + "ies"
        if noun.endswith(("s", "x", "z", "ch", "sh")) or noun in _EN_PLURAL_O:
            return noun + "es"
        return noun + "s"

    def np(self, p: Phrase, count: int | str | None, definite: bool = False) -> str:
        """``two small green apples``, ``a big red apple``, ``all the red apples``."""
        words = [
            self.lexicon.word("sizes", p.size, "en") if p.size else "",
            self.lexicon.word("colors", p.color, "en") if p.color else "",
        ]
        noun = p.noun or (self.lexicon.word("names", p.name, "en") if p.name else "object")
        # count 0 words the bare singular, as in "there is no yellow apple".
        many = count == "all" or count is None or (isinstance(count, int) and count > 1)
        if words[1] == noun:
            words[1] = ""  # "an orange", not "an orange orange"
        head = " ".join(w for w in (*words, self.plural(noun) if many else noun) if w)
        if p.location:
            head += " " + self.location(p.location)
        if p.near:
            head += " " + p.near  # a relation follows its noun: "the apple next to the cup"
        if count == "all":
            return f"all the {head}"
        if count is None:
            return f"the {head}" if definite else head
        if count == 0:
            return head
        if count == 1:
            if definite:
                return f"the {head}"
            if noun in _EN_PAIRS:
                return f"a pair of {head}"
            return ("an " if head[0] in "aeiou" else "a ") + head
        pairs = " pairs of" if noun in _EN_PAIRS else ""
        return f"{'the ' if definite else ''}{self.number(int(count))}{pairs} {head}"

    def location(self, key: str) -> str:
        p = parse_place(key)
        parts = []
        if p.location is not None:
            if p.rank is not None:
                parts.append(f"{self.ordinal(p.rank)} from the {p.location}")
            elif p.also is not None:
                pair = (p.also, p.location) if p.also in ("front", "back") else (p.location, p.also)
                parts.append("at the " + " ".join(pair))
            else:
                parts.append(_EN_LOCATION.get(p.location, p.location))
        if p.row is not None:
            kind = "column" if p.row in ("left", "right") else "row"
            if p.row_rank and p.row_rank > 1:
                parts.append(f"in the {self.ordinal(p.row_rank)} {kind} from the {p.row}")
            else:
                parts.append(f"in the {p.row} {kind}")
        return " ".join(parts)

    def ordinal(self, n: int) -> str:
        return _EN_ORDINALS[n] if 0 <= n < len(_EN_ORDINALS) else f"{n}th"

    def join(self, parts: Sequence[str], last: str) -> str:
        if len(parts) <= 1:
            return "".join(parts)
        if len(parts) == 2:
            return f"{parts[0]} and {parts[1]}"
        return ", ".join(parts[:-1]) + last + parts[-1]


_ZH_THING = "东西"  # a thing of no named kind


def _heads(noun: str) -> list[str]:
    """The heads of a Chinese compound noun, longest first: its proper endings, the nominal
    suffix 子/儿 set aside (化妆棉: 妆棉, 棉; 夹子: 夹)."""
    stem = noun[:-1] if len(noun) > 1 and noun[-1] in NOUN_SUFFIXES["zh"] else noun
    start = 0 if stem != noun else 1
    return [stem[i:] for i in range(start, len(stem)) if is_han(stem[i:])]


_ZH_SIDES = {"left": "左", "right": "右", "middle": "中间", "front": "前", "back": "后"}


class ChineseWording:
    sentence_gap = ""

    def __init__(self, lexicon: Lexicon) -> None:
        # imported here: the zh package loads jieba, which an English session never needs
        from sortbot.language.zh.wordlists import load_wordlists

        self.lexicon = lexicon
        self._counting = load_wordlists(data_dir() / "lexicon" / "zh.json").counting_measures
        self._measures: dict[str, str] = {}

    def measure(self, p: Phrase) -> str:
        return self.measure_of(self.noun(p))

    def noun(self, p: Phrase) -> str:
        return p.noun or (self.lexicon.word("names", p.name, "zh") if p.name else _ZH_THING)

    def measure_of(self, noun: str) -> str:
        """The measure word counting one ``noun``: the lexicon's (一片化妆棉, 一张麻将), else
        CC-CEDICT's that fits (一根香蕉, 一把剪刀), else its head's, the last morphemes of a
        compound CEDICT lacks (麻绳: 绳 -> 一根; 丝带: 带 -> 一条; 药瓶: 瓶 is a container,
        counted with 个), else 个."""
        found = self._measures.get(noun)
        if found is None:
            found = self._measure_of(noun) or next(
                (m for head in _heads(noun) if (m := self._measure_of(head))), "个"
            )
            self._measures[noun] = found
        return found

    def _measure_of(self, noun: str) -> str | None:
        bridge = self.lexicon.bridge
        return self.lexicon.measure(noun, "zh") or (
            bridge.classifier(noun, self._counting) if bridge else None
        )

    def be(self, count: int) -> str:
        return ""  # no copula agreement in Chinese

    def choices(self, parts: Sequence[str]) -> str:
        if len(parts) <= 2:
            return "还是".join(parts)
        return "、".join(parts[:-1]) + "还是" + parts[-1]

    def container(self, noun: str, location: str | None) -> str:
        return (self.location(location) + "的" if location else "") + noun

    def side(self, depth: Depth, side: Side, x: float | None, y: float | None) -> str:
        text = _ZH_SIDES[side] + (_ZH_SIDES[depth] if depth else "")
        text += "方" if side != "middle" or depth else ""
        return text + (f" (x {x:.2f}米, y {y:.2f}米)" if x is not None and y is not None else "")

    def quote(self, words: Sequence[str]) -> str:
        return "、".join(f"“{w}”" for w in words)

    def capital(self, text: str) -> str:
        return text

    def which(self, single: bool, measure: str) -> str:
        return (measure or "个") if single else "些"  # 哪根, 哪些

    def plural(self, noun: str) -> str:
        return noun  # a Chinese noun says no number

    def number(self, n: int) -> str:
        if n == 2:
            return "两"
        if 0 <= n < 10:
            return _ZH_DIGITS[n]
        if 10 <= n < 20:
            return "十" + (_ZH_DIGITS[n - 10] if n > 10 else "")
        if 20 <= n < 100:
            return _ZH_DIGITS[n // 10] + "十" + (_ZH_DIGITS[n % 10] if n % 10 else "")
        return str(n)

    def np(self, p: Phrase, count: int | str | None, definite: bool = False) -> str:
        """``两个小绿苹果``, ``一个大红苹果``, ``所有的红苹果``."""
        size = self.lexicon.word("sizes", p.size, "zh") if p.size else ""
        color = self.lexicon.word("colors", p.color, "zh") if p.color else ""
        if len(color) > 1 and color.endswith("色"):
            color = color[:-1]
        noun = self.noun(p)
        if color and noun.startswith(color):
            color = ""  # 橙子, not 橙橙子
        if color and p.color and noun == _ZH_THING:
            color = self.lexicon.word("colors", p.color, "zh") + "的"  # 橙色的东西, not 橙东西
        head = size.rstrip("的") + color + noun
        if p.location:
            head = self.location(p.location) + "的" + head
        if p.near:
            head = p.near + "的" + head  # a relation precedes its noun: 蓝杯子旁边的苹果
        if count == "all":
            return "所有的" + head
        if count is None or count == 0:
            return ("那些" if definite and count is None else "") + head
        measure = self.measure_of(noun)
        return ("那" if definite and count != 1 else "") + self.number(int(count)) + measure + head

    def ordinal(self, n: int) -> str:
        return "二" if n == 2 else self.number(n)

    def location(self, key: str) -> str:
        p = parse_place(key)
        text = ""
        if p.row is not None:
            side = _ZH_SIDES.get(p.row, p.row)
            kind = "列" if p.row in ("left", "right") else "排"
            n = p.row_rank or 1
            text += f"{side}数第{self.ordinal(n)}{kind}" if n > 1 else f"{side}{kind}"
        if p.location is not None:
            word = self.lexicon.word("locations", p.location, "zh")
            if p.rank == 1:
                word = word if word.startswith("最") else "最" + word  # 最左边, 最近
            elif p.rank is not None:
                word = f"{word}数第{self.ordinal(p.rank)}个"
            elif p.also is not None and p.also in _ZH_SIDES and p.location in _ZH_SIDES:
                pair = (
                    (p.location, p.also)
                    if p.location in ("left", "right")
                    else (p.also, p.location)
                )
                word = _ZH_SIDES[pair[0]] + _ZH_SIDES[pair[1]] + "方"
            text += ("的" if text else "") + word
        return text

    def join(self, parts: Sequence[str], last: str) -> str:
        if len(parts) <= 1:
            return "".join(parts)
        return "、".join(parts[:-1]) + "和" + parts[-1]


#: The grammar of each language the robot speaks.
GRAMMARS: dict[str, type[EnglishWording] | type[ChineseWording]] = {
    "en": EnglishWording,
    "zh": ChineseWording,
}


def wording_for(lang: str, lexicon: Lexicon) -> Wording:
    """The grammar of ``lang``; an unknown language is an error, not English."""
    try:
        return GRAMMARS[lang](lexicon)
    except KeyError:
        raise DialogueError(f"no wording for language {lang!r}") from None
