"""The English closed-class word lists and phrases of ``sortbot/data/lexicon/en.json``, as typed values."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Generic, TypeVar

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.language.en.tokens import norms, tokenize
from sortbot.language.errors import LanguageError

T = TypeVar("T")
Tokenize = Callable[[str], tuple[str, ...]]


@dataclass(frozen=True)
class Match(Generic[T]):
    """A phrase found in a token sequence: tokens ``start`` to ``end`` (exclusive)."""

    start: int
    end: int
    value: T


@dataclass(frozen=True)
class PhraseSet(Generic[T]):
    """Multi-word phrases (tuples of normalised tokens) mapped to values; longest match wins.

    >>> ps = PhraseSet.of({("how", "many"): "how_many", ("what",): "what"})
    >>> [(m.start, m.end, m.value) for m in ps.find(("so", "how", "many", "what"))]
    [(1, 3, 'how_many'), (3, 4, 'what')]
    """

    table: Mapping[tuple[str, ...], T]
    longest: int
    #: the longest phrase starting with each first word (a word starting none is not looked
    #: up: most tokens of a sentence start no phrase of a given set)
    starts: Mapping[str, int] = field(default_factory=dict)

    @classmethod
    def of(cls, table: Mapping[tuple[str, ...], T]) -> PhraseSet[T]:
        clean = {k: v for k, v in table.items() if k}
        starts: dict[str, int] = {}
        for k in clean:
            starts[k[0]] = max(starts.get(k[0], 0), len(k))
        return cls(clean, max((len(k) for k in clean), default=0), starts)

    def at(self, norms: tuple[str, ...], i: int) -> Match[T] | None:
        """The longest phrase starting at token ``i``."""
        if 0 <= i < len(norms) and self.starts:
            longest = self.starts.get(norms[i], 0)
        else:
            longest = self.longest
        for n in range(min(longest, len(norms) - i), 0, -1):
            value = self.table.get(norms[i : i + n])
            if value is not None:
                return Match(i, i + n, value)
        return None

    def find(self, norms: tuple[str, ...]) -> list[Match[T]]:
        """Non-overlapping matches, left to right, longest first at each position."""
        found: list[Match[T]] = []
        i = 0
        while i < len(norms):
            m = self.at(norms, i)
            if m is None:
                i += 1
            else:
                found.append(m)
                i = m.end
        return found

    def __contains__(self, phrase: object) -> bool:
        return phrase in self.table


@dataclass(frozen=True)
class EnglishWords:
    """Everything ``en.json`` holds; phrases are tokenised with the layer's own tokenizer."""

    contractions: Mapping[str, tuple[str, ...]]
    suffixes: Mapping[str, str]
    #: texting shorthand and what it stands for ("pls": "please", "n": "and")
    shorthand: Mapping[str, str]
    #: a digit typed for a word ("2": "to"), only right before one of ``digit_words_before``
    digit_words: Mapping[str, str]
    digit_words_before: frozenset[str]
    #: every word the lists of en.json are written in: words a slip of typing can be meant as
    vocabulary: frozenset[str]
    lemmas: Mapping[str, str]
    pos: Mapping[str, frozenset[str]]  # universal tag -> words ("AUX" is tagged VERB)
    numbers: Mapping[str, int]
    ordinals: Mapping[str, int]
    #: ordinals of several words ("second to last", "last but one"); negative from the end
    ordinal_phrases: PhraseSet[int]
    row_words: frozenset[str]
    #: nouns that end a place and name no thing ("the back left corner", "the far side")
    place_nouns: frozenset[str]
    vacant_words: frozenset[str]  # "the empty bucket": a container with nothing in it
    quantities: PhraseSet[int | str]
    singular_articles: frozenset[str]
    open_articles: frozenset[str]  # "some", "several": a number not said
    qualifiers_anywhere: PhraseSet[bool]
    qualifiers_lead: PhraseSet[bool]
    #: fillers only as a whole clause beside other words ("oh, what is it", "where was i")
    qualifiers_aside: frozenset[tuple[str, ...]]
    #: emphasis before a preposition ("right in the middle", "dead at the back")
    intensifiers: frozenset[str]
    intensified: frozenset[str]
    sort_verbs: frozenset[str]
    sort_phrases: PhraseSet[bool]
    sort_synsets: tuple[str, ...]
    sort_senses: int
    sort_steps: int
    not_sort_verbs: frozenset[str]
    put_verbs: frozenset[str]
    motion_verbs: frozenset[str]  # put verbs whose goal needs "to"/"into": "move it to the left"
    placing_verbs: frozenset[str]  # a thing as subject: "the pear goes in the box"
    outcome_phrases: PhraseSet[bool]  # "(the pear) should be / end up (on the left)"
    desire_verbs: frozenset[str]  # "I'd like the cookie put away": object, then participle
    asking: PhraseSet[bool]
    interrogatives: PhraseSet[str]
    affirm: PhraseSet[bool]
    affirm_alone_only: frozenset[tuple[str, ...]]
    deny: PhraseSet[bool]
    correction: PhraseSet[bool]
    any_choice: PhraseSet[bool]
    repair: PhraseSet[bool]  # self-repair markers between two phrases ("sorry", "i mean")
    repair_after_pause: PhraseSet[bool]  # the same, only after a pause ("no", "wait")
    repair_closing: PhraseSet[bool]  # closing a phrase said after a pause ("the bowl instead")
    proposals: PhraseSet[bool]  # "how about", "go with": the phrase after is a plain answer
    directional: PhraseSet[str]
    source: PhraseSet[str]
    place: PhraseSet[str]
    location_phrases: PhraseSet[str]
    location_extra: Mapping[str, str]
    size_extra: Mapping[str, str]
    color_synsets: Mapping[str, str]
    pronouns: PhraseSet[bool]
    everything_words: frozenset[str]
    #: the forms of "be" that say several ("are", "were") and one ("is", "'s")
    plural_be: frozenset[str]
    singular_be: frozenset[str]
    measure_nouns: frozenset[str]  # "both rolls of tape": the measure counts the thing after "of"
    pair_nouns: frozenset[str]  # no singular: "a pair of pliers" is one thing
    container_synsets: tuple[str, ...]
    not_container_synsets: tuple[str, ...]
    object_lexfiles: frozenset[int]
    #: files of the widest nouns ("plant", "animal": noun.Tops): a category over things only
    category_lexfiles: frozenset[int]
    container_min: float
    neutral: frozenset[str]
    subject_pronouns: frozenset[str]
    speaker_possessives: frozenset[str]  # "my eyes aren't what they were": about oneself
    third_persons: frozenset[str]  # "— she's crying —": what someone else does
    purpose_prepositions: frozenset[str]  # "for the party": what the request is for
    open_places: frozenset[str]  # "somewhere", "anywhere": a destination left open
    analytic_superlative: frozenset[str]  # "most near": the superlative "nearest"
    analytic_comparative: frozenset[str]  # "more close": the comparative "closer"
    #: "Mummy says …", "my son wants …": a person's words passed on (verb lemmas)
    reporting_verbs: frozenset[str]
    #: a word speech-to-text types for another that sounds the same ("blew": "blue")
    homophones: Mapping[str, str]
    platform_words: frozenset[str]
    platform_synsets: tuple[str, ...]  # a noun whose first sense is one names the platform

    @property
    def be_forms(self) -> frozenset[str]:
        """The forms of "be" ("is", "'s", "were"), from the lemma table."""
        return frozenset({"be", *(k for k, v in self.lemmas.items() if v == "be")})

    def tagged(self, word: str) -> frozenset[str]:
        """The closed-class tags a word can have (empty for open-class words)."""
        return frozenset(tag for tag, words in self.pos.items() if word in words)


def load_words(path: Path | None = None) -> EnglishWords:
    """Read ``en.json``; its phrases are split with the same tokenizer as user input."""
    p = path or data_dir() / "lexicon" / "en.json"
    raw = read_json_object(p, "English word list", LanguageError)
    try:
        contractions = {
            k.lower(): tuple(v) for k, v in raw["contractions"].items() if not k.startswith("_")
        }
        shorthand = {k.lower(): str(v) for k, v in raw["shorthand"].items() if k[0] != "_"}
        for k, v in shorthand.items():
            contractions.setdefault(k, tuple(v.split()))
        suffixes = dict(raw["suffixes"])

        def tok(text: str) -> tuple[str, ...]:
            return norms(tokenize(text, contractions, suffixes))

        return _build(raw, tok, contractions, suffixes)
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        raise LanguageError(f"{p}: malformed English word list ({err!r})") from None


def _build(
    raw: Mapping[str, Any],
    tok: Tokenize,
    contractions: Mapping[str, tuple[str, ...]],
    suffixes: Mapping[str, str],
) -> EnglishWords:
    def words(key: str) -> frozenset[str]:
        return frozenset(w.lower() for w in _strings(raw[key]))

    def phrases(items: Iterable[str]) -> PhraseSet[bool]:
        return PhraseSet.of({tok(p): True for p in items})

    def valued(table: Mapping[str, Any]) -> dict[tuple[str, ...], Any]:
        return {tok(k): v for k, v in table.items() if not k.startswith("_")}

    sort_syn = raw["sort_verb_synsets"]
    lexfiles = {k: v for k, v in raw["object_lexfiles"].items() if not k.startswith("_")}
    tops = {k: v for k, v in raw["category_lexfiles"].items() if not k.startswith("_")}
    digits = raw["digit_words"]
    return EnglishWords(
        contractions=contractions,
        suffixes=suffixes,
        shorthand={k.lower(): str(v) for k, v in raw["shorthand"].items() if k[0] != "_"},
        digit_words={str(k): str(v) for k, v in digits["words"].items()},
        digit_words_before=frozenset(_strings(digits["before"])),
        vocabulary=frozenset(w for w in _all_words(raw, tok) if w.isalpha()),
        lemmas={k: v for k, v in raw["lemmas"].items() if not k.startswith("_")},
        pos={tag: frozenset(w.lower() for w in ws) for tag, ws in raw["pos"].items()},
        numbers={k: int(v) for k, v in raw["numbers"].items()},
        ordinals={k: int(v) for k, v in raw["ordinals"].items() if not k.startswith("_")},
        ordinal_phrases=PhraseSet.of(valued(raw["ordinal_phrases"])),
        row_words=frozenset(_strings(raw["row_words"])),
        place_nouns=frozenset(_strings(raw["place_nouns"])),
        vacant_words=frozenset(_strings(raw["vacant_words"])),
        quantities=PhraseSet.of(valued(raw["quantity_phrases"])),
        singular_articles=words("singular_articles"),
        open_articles=words("open_articles"),
        qualifiers_anywhere=phrases(_strings(raw["qualifiers"]["anywhere"])),
        qualifiers_lead=phrases(_strings(raw["qualifiers"]["lead"])),
        qualifiers_aside=frozenset(tok(p) for p in _strings(raw["qualifiers"]["aside"])),
        intensifiers=frozenset(_strings(raw["qualifiers"]["intensifiers"])),
        intensified=frozenset(_strings(raw["qualifiers"]["intensified"])),
        sort_verbs=words("sort_verbs"),
        sort_phrases=phrases(_strings(raw["sort_phrases"])),
        sort_synsets=tuple(_strings(sort_syn["synsets"])),
        sort_senses=int(sort_syn["senses"]),
        sort_steps=int(sort_syn["steps"]),
        not_sort_verbs=words("not_sort_verbs"),
        put_verbs=words("put_verbs"),
        motion_verbs=frozenset(_strings(raw["motion_verbs"]["words"])),
        placing_verbs=words("placing_verbs"),
        outcome_phrases=phrases(_strings(raw["outcome_phrases"]["words"])),
        desire_verbs=frozenset(_strings(raw["desire_verbs"]["words"])),
        asking=phrases(_strings(raw["asking_phrases"])),
        interrogatives=PhraseSet.of(valued(raw["interrogatives"])),
        affirm=phrases(_strings(raw["affirm"])),
        affirm_alone_only=frozenset(tok(p) for p in _strings(raw["affirm_alone_only"])),
        deny=phrases(_strings(raw["deny"])),
        correction=phrases(_strings(raw["correction"])),
        any_choice=phrases(_strings(raw["any_choice"])),
        repair=phrases(_strings(raw["self_repair"]["anywhere"])),
        repair_after_pause=phrases(_strings(raw["self_repair"]["after_pause"])),
        repair_closing=phrases(_strings(raw["self_repair"]["closing"])),
        proposals=phrases(_strings(raw["proposal_phrases"])),
        directional=PhraseSet.of({tok(p): p for p in _strings(raw["directional_prepositions"])}),
        source=PhraseSet.of({tok(p): p for p in _strings(raw["source_prepositions"])}),
        place=PhraseSet.of({tok(p): p for p in _strings(raw["place_prepositions"])}),
        location_phrases=PhraseSet.of(_articles_optional(valued(raw["location_phrases"]))),
        location_extra={k: v for k, v in raw["location_extra"].items() if not k.startswith("_")},
        size_extra={k: v for k, v in raw["size_extra"].items() if not k.startswith("_")},
        color_synsets={k: v for k, v in raw["color_synsets"].items() if not k.startswith("_")},
        pronouns=phrases(_strings(raw["pronouns"])),
        everything_words=words("everything_words"),
        plural_be=frozenset(_strings(raw["be_number"]["plural"])),
        singular_be=frozenset(_strings(raw["be_number"]["singular"])),
        measure_nouns=frozenset(_strings(raw["measure_nouns"]["words"])),
        pair_nouns=frozenset(_strings(raw["pair_nouns"]["words"])),
        container_synsets=tuple(_strings(raw["container_synsets"])),
        not_container_synsets=tuple(_strings(raw["not_container_synsets"]["synsets"])),
        object_lexfiles=frozenset(int(v) for v in lexfiles.values()),
        category_lexfiles=frozenset(int(v) for v in tops.values()),
        container_min=float(raw["name_similarity"]["container_min"]),
        neutral=words("neutral_words"),
        subject_pronouns=words("subject_pronouns"),
        speaker_possessives=frozenset(_strings(raw["speaker_possessives"]["words"])),
        third_persons=frozenset(_strings(raw["third_persons"]["words"])),
        purpose_prepositions=frozenset(_strings(raw["purpose_prepositions"]["words"])),
        open_places=frozenset(_strings(raw["open_places"]["words"])),
        analytic_superlative=frozenset(_strings(raw["analytic_superlative"]["words"])),
        analytic_comparative=frozenset(_strings(raw["analytic_comparative"]["words"])),
        reporting_verbs=words("reporting_verbs"),
        homophones={k: str(v) for k, v in raw["homophones"].items() if not k.startswith("_")},
        platform_words=words("platform_words"),
        platform_synsets=tuple(_strings(raw["platform_synsets"]["synsets"])),
    )


#: sections whose strings are no words a user types (synset names, homophones' misheard forms)
_NOT_WORDS = frozenset({"homophones", "shorthand", "digit_words"})


def _all_words(raw: Any, tok: Tokenize, top: bool = True) -> Iterable[str]:
    """The words of every string in ``raw`` and of the keys below its sections ("how many"),
    comments, section names, tags ("DET") and synset names left out."""
    if isinstance(raw, str):
        if "." not in raw:
            yield from tok(raw)
    elif isinstance(raw, list):
        for item in raw:
            yield from _all_words(item, tok, False)
    elif isinstance(raw, dict):
        for k, v in raw.items():
            if k.startswith("_") or k in _NOT_WORDS:
                continue
            if not top and not k.isupper() and "_" not in k:
                yield from _all_words(k, tok, False)
            yield from _all_words(v, tok, False)


def _articles_optional(table: Mapping[tuple[str, ...], Any]) -> dict[tuple[str, ...], Any]:
    """A place of several words said with its article left out, as learners say it ("in
    middle", "at back", "closest to robot"), means what it means with the article.

    >>> sorted(_articles_optional({("in", "the", "middle"): "middle"}))
    [('in', 'middle'), ('in', 'the', 'middle')]
    """
    out = dict(table)
    for phrase, value in table.items():
        bare = tuple(w for w in phrase if w != "the")
        if len(bare) > 1:
            out.setdefault(bare, value)
    return out


def _strings(items: Any) -> list[str]:
    if not isinstance(items, list) or not all(isinstance(w, str) for w in items):
        raise TypeError(f"expected a list of strings, got {items!r:.60}")
    return items
