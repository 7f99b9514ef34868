"""The one interface every language implements, and the language-neutral values it returns.

A :class:`Language` turns text into a :class:`Sentence` (tokens, POS, central word), scores
word and sentence similarity (eqs. 3-4), and extracts a :class:`Parse`: what the utterance says
about the paper's slots (Fig. 7), with every value in canonical form (English concept keys such
as ``"red"``, ``"big"``, ``"left"``, and object names as the semantic map spells them), so the
reasoning never sees language-specific words.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol

#: Universal POS tags used by both languages.
Pos = Literal[
    "NOUN", "VERB", "ADJ", "NUM", "DET", "PRON", "ADP", "ADV", "CONJ", "PART", "PUNCT", "INTJ", "X"
]
Interrogative = Literal["what", "how_many", "where"]
#: A quantity: a positive number of objects, or every one that fits.
Quantity = int | Literal["all"]
#: Canonical spatial words (robot frame, contracts §1).
#: "ends": both ends of the group, along the line it stands in ("the ones at each end").
Location = Literal["left", "right", "front", "back", "middle", "nearest", "farthest", "ends"]
#: A thing's outline as words tell it (concepts.json ``shapes``): 圆圆的, 长长的, 扁扁的.
Outline = Literal["round", "long", "flat"]
OUTLINES: tuple[Outline, ...] = ("round", "long", "flat")
#: How a thing stands to a landmark (robot frame): next to it, on one side of it (left_of: at
#: larger y), nearest to / farthest from it, or between two landmarks.
Relation = Literal[
    "beside", "left_of", "right_of", "front_of", "behind", "nearest_to", "farthest_from", "between"
]


@dataclass(frozen=True)
class Token:
    """One word: surface text, lemma (lower-case base form) and universal POS tag."""

    text: str
    lemma: str
    pos: Pos


@dataclass(frozen=True)
class Sentence:
    """A tokenised sentence with its central word (the paper's Fig. 8 pipeline).

    ``positions[i]`` is token i's position relative to the central word (eq. 4's ``pos``);
    global qualifiers (politeness, fillers) are already removed from ``tokens``.
    """

    text: str
    tokens: tuple[Token, ...]
    central: int  # index into tokens, -1 when the sentence has no content word

    @property
    def positions(self) -> tuple[int, ...]:
        anchor = max(self.central, 0)
        return tuple(i - anchor for i in range(len(self.tokens)))


@dataclass(frozen=True)
class Vocabulary:
    """The words a scene gives meaning to, in canonical form (built from map + case base).

    ``names``: the object names in the map (as the map spells them, canonicalised through the
    bilingual lexicon, e.g. ``"苹果"`` -> ``"apple"``). ``containers``: the subset of names that
    can be a destination. ``colors``: colours present in the map. ``described``: the (name,
    value) pairs the map holds, a value being a colour or a size class ("tomato", "big"): what
    a word like "the big one" can name; empty when unknown (then any name may carry any value).
    ``single``: the names the map holds exactly one thing of, counting containers and the
    objects on the platform, not those inside a container (one basket: "the front one" tells no
    basket apart); empty when unknown. ``labels``: (the map's own word, its name) where the
    two differ (a map's "roll" that the lexicon files as bread).
    """

    names: frozenset[str]
    containers: frozenset[str]
    colors: frozenset[str] = frozenset()
    described: frozenset[tuple[str, str]] = frozenset()
    single: frozenset[str] = frozenset()
    labels: frozenset[tuple[str, str]] = frozenset()

    def can_be(self, name: str, value: str) -> bool:
        """Some object called ``name`` has the colour or size class ``value`` (or nothing is
        known about the scene's attributes)."""
        return not self.described or (name, value) in self.described


@dataclass(frozen=True)
class Mention:
    """What an utterance says about one object or destination; ``None`` = not said.

    ``name`` is a name of the :class:`Vocabulary` (or a category that covers several, see
    ``names``); ``word`` is the user's own word for it, for replies ("the bin").
    ``names`` lists every vocabulary name the word refers to: one for "apple", several for a
    category like "fruit"; empty when the user named no object. ``unknown_name`` is a noun the
    user used for the object that refers to nothing in the vocabulary ("the kiwis" on a table
    without kiwis): the reasoning reports it instead of ignoring it.
    """

    name: str | None = None
    names: frozenset[str] = frozenset()
    word: str | None = None
    color: str | None = None
    size: Literal["big", "small"] | None = None
    location: Location | None = None
    unknown_name: str | None = None
    #: what it looks like in outline (圆圆的, 长长的, 扁扁的): only things known to look so fit
    shape: Outline | None = None
    #: Places that combine (issue 9): ``also`` a second direction ("front left": location
    #: left, also front); ``rank`` the n-th along ``location`` ("second from the left": 2);
    #: ``row`` the row (front/back/middle, by x) or column (left/right, by y) the object is in,
    #: ``row_rank`` the n-th row counted from that side ("the second row": front, 2).
    also: Location | None = None
    rank: int | None = None
    row: Location | None = None
    row_rank: int | None = None
    #: "the other basket", "the other one": not the one meant so far (a correction); the
    #: dialogue resolves it against what it was about to use
    other: bool = False
    #: a container told by what is in it ("the basket with the plum", "the one the egg is in"):
    #: the names of those objects
    holds: frozenset[str] = frozenset()
    #: a container told by what is not in it: ``vacant`` nothing at all ("the empty bucket",
    #: 空的盒子), ``lacks`` nothing of those names ("the bucket without the bottle")
    vacant: bool = False
    lacks: frozenset[str] = frozenset()
    #: a thing told by where it stands to another ("the apple next to the blue cup",
    #: 碗旁边的梨): the relation and the landmark's own description
    near: Landmark | None = None
    #: a thing the dialogue has already resolved it to ("the same basket" as the last move)
    thing: int | None = None
    #: the size said as a superlative ("the biggest", 最大的): the one most so, not any big one
    most: bool = False
    #: the attributes said of the group a place is judged within, in the utterance that says
    #: the place ("the middle one of the red cups", 红杯子里中间那个: the colour): when the
    #: group narrowed by the other words has no middle, these are never dropped
    group: frozenset[Literal["color", "size"]] = frozenset()
    #: the container a thing is in ("the kiwi in the bowl into the basket", "take the kiwi
    #: from the bowl"): it is taken from there, not from the table
    within: Mention | None = None
    #: the rank said apart from the colour or size ("the blue one, second from the right"):
    #: counted among the things of that kind, the one it picks having that colour; said with
    #: them ("the second blue one from the right") it counts among those they narrow
    rank_apart: bool = False
    #: more left out with this one, said after it with "and" ("except the kneepad and the
    #: puck"): only an exclusion has them
    besides: tuple[Mention, ...] = ()

    @property
    def empty(self) -> bool:
        return not (
            self.name
            or self.color
            or self.size
            or self.shape
            or self.location
            or self.unknown_name
            or self.row
            or self.by_contents
            or self.near
            or self.thing is not None
        )

    @property
    def by_contents(self) -> bool:
        """The container is told by its contents: what is in it ("the basket with the plum"),
        that nothing is ("the empty bucket") or what is not ("the bucket without the bottle")."""
        return bool(self.holds or self.vacant or self.lacks)

    @property
    def named(self) -> frozenset[str]:
        """Every vocabulary name the mention refers to: ``names``, or its one ``name``."""
        return self.names or frozenset({self.name} if self.name else ())

    @property
    def placed(self) -> bool:
        """The mention says where the object is (a direction, a rank or a row)."""
        return self.location is not None or self.row is not None

    @property
    def place_key(self) -> str | None:
        """The place as one string (a slot value): "left", "front left", "left#2",
        "row:front", "row:front#2 right"."""
        parts = []
        if self.row is not None:
            parts.append(f"row:{self.row}" + (f"#{self.row_rank}" if self.row_rank else ""))
        if self.location is not None:
            where = f"{self.also} {self.location}" if self.also else self.location
            parts.append(where + (f"#{self.rank}" if self.rank else ""))
        return " ".join(parts) or None


@dataclass(frozen=True)
class Landmark:
    """Where a thing stands to a landmark: ``relation`` to the thing(s) ``what`` describes
    (a name, a colour, a place of its own: "the left basket"); ``second`` the other end of
    "between the bowl and the basket" ("between the two apples" has ``what`` only)."""

    relation: Relation
    what: Mention
    second: Mention | None = None
    #: "next to it", "in front of it": the landmark is one said before (``what`` is empty
    #: until the dialogue or the rest of the utterance tells which)
    back: bool = False
    #: the side word may instead be the place of the thing among those ``what`` describes
    #: (苹果左边那个: the left one of the apples, where several stand; 修正液右手边那个: the one
    #: right of the only 修正液); the dialogue decides on the scene
    own_place: bool = False


@dataclass(frozen=True)
class Parse:
    """Everything one utterance says, language-neutral.

    Topic cues (step 1 of retrieval): ``sort_cue`` is true when a sorting keyword occurs
    (grab, take, put, move, want, 拿, 放, 抓, 要 ...), ``interrogative`` when a question word
    does. ``obj`` / ``dest`` are the object and destination phrases; ``qty`` the object quantity
    (Obj_qty); ``ask_location`` the place a question is about ("platform" or a container
    mention). Dialogue acts: ``affirm`` (yes=True / no=False / neither=None), ``any_choice``
    ("any", "whichever", 随便), ``correction`` ("no, the left one", "I said three", 不是...).
    ``unknown`` are content words the layer could not interpret (for helpful replies).
    """

    sentence: Sentence
    sort_cue: bool = False
    interrogative: Interrogative | None = None
    obj: Mention = field(default_factory=Mention)
    qty: Quantity | None = None
    dest: Mention = field(default_factory=Mention)
    ask_location: Mention | None = None
    affirm: bool | None = None
    any_choice: bool = False
    correction: bool = False
    unknown: tuple[str, ...] = ()
    #: what an exclusion leaves out ("all the apples except the big one": the big one)
    exclude: Mention | None = None
    #: the object phrase's grammatical number where the language marks it ("the tomato":
    #: False, "the tomatoes", "them": True); None when unmarked or no object phrase was said
    plural: bool | None = None
    #: the object phrase is definite but says no number (把火龙果放进篮子里: the one, or all
    #: of them?), where the language can leave the number unsaid: several fitting, the robot
    #: asks which one or how many
    either_number: bool = False
    #: the object phrase is a singular indefinite ("a white sock", "one glove"): any one of
    #: those that fit will do, so the robot picks one and says which, it does not ask
    indefinite: bool = False
    #: one thing counted as a pair (那双白袜子, 一双手套): two alike things, where the scene's
    #: things come singly (``reasoning.interaction.alike_pair``)
    pair: bool = False
    #: words of ``unknown`` said of the object as its modifiers ("the florpy toothbrush", "the
    #: shiny thing"): they may narrow which object is meant, so when several fit the rest of
    #: what was said the dialogue says them back and asks which, never drops them
    unread: tuple[str, ...] = ()
    #: words of ``unknown`` that change the meaning (a negation the layer could not read:
    #: "how many cups are not on the left?", 有几个罐子不在左边？): said back, and nothing is
    #: answered or moved, in every language alike
    meaning_unread: tuple[str, ...] = ()
    #: "all but N" (留两个, "all but two"): how many of the things that fit stay where they are;
    #: the dialogue takes every other one (``dialogue.remainder``)
    keep: int | None = None


class Language(Protocol):
    """One natural language: analysis, similarity, slot extraction and reply wording."""

    code: str  # "en" or "zh"

    def analyse(self, text: str) -> Sentence:
        """Tokenise, POS-tag, drop global qualifiers, find the central word (Fig. 8)."""
        ...

    def word_similarity(self, a: Token, b: Token) -> float:
        """Similarity of two words in [0, 1] from the lexical knowledge base."""
        ...

    def sentence_similarity(self, s1: Sentence, s2: Sentence) -> float:
        """Relative-position-offset sentence similarity of eqs. 3-4, in [0, 1]."""
        ...

    def parse(self, text: str, vocab: Vocabulary) -> Parse:
        """Extract the slots of an utterance against the scene's vocabulary."""
        ...

    def standard(self, text: str, vocab: Vocabulary) -> str:
        """``text`` with each word of a regional register read as the standard word it stands
        for (啥子 -> 什么, 覅 -> 不要), cut as the scene's words are, so that the dialogue's
        markers (exclusion, "and", withdrawal) are heard in every register; a language with no
        such words returns it as is."""
        ...

    def without_story(self, text: str, vocab: Vocabulary) -> str:
        """``text`` without the story a request is told in: of several clauses, those that
        carry no request (阿婆我孙女最喜欢红色的扣子，…; 我等一下要去喝老爸茶) are context and left
        out, so that no reader of the turn takes their words for things wanted or commands; a
        language that reads none returns it as is."""
        ...
