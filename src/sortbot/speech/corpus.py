"""The recogniser's domain corpus: what the robot can understand, as token lists.

Built at start from the case base's sentences (as they are, and with the scene's names,
colours, sizes and places put in their slots), every phrase of the language's lexicon, number
words, and the scene's noun phrases composed through the language's wording; and sentences
from the task patterns of ``data/speech/<lang>.json``. Rebuilt when the scene changes.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from itertools import pairwise, product
from pathlib import Path
from typing import Any

from sortbot import data_dir
from sortbot.datafile import read_json_object
from sortbot.dialogue.wording import Phrase, Wording, wording_for
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SemanticMap
from sortbot.speech.classlm import ClassCorpus, Pattern, PhraseClass, distinct
from sortbot.speech.errors import SpeechError
from sortbot.speech.languages import Tokens, speech_language

_SLOT = re.compile(r"\{([A-Za-z_.]+)\}")  # lexicon keys as they are spelled (pos.INTJ)
#: Template slots filled from the scene and the concepts (the others name lexicon lists).
FILL_SLOTS = (
    "np",
    "bare_np",
    "dest",
    "num",
    "color",
    "size",
    "location",
    "place",
    "name",
    "container",
    "surface",
)


@dataclass(frozen=True)
class SceneWords:
    """The scene's things in canonical form: (name, colour) per object kind, and containers."""

    kinds: tuple[tuple[str, str], ...]
    containers: tuple[str, ...]

    @classmethod
    def of(cls, scene: SemanticMap, lexicon: Lexicon, containers: Iterable[str]) -> SceneWords:
        known = set(containers)
        kinds: dict[tuple[str, str], None] = {}
        boxes: dict[str, None] = {}
        for o in scene:
            name = lexicon.canonical(o.name, "names")
            if name in known:
                boxes[name] = None
            else:
                kinds[(name, lexicon.canonical(o.color, "colors"))] = None
        return cls(tuple(kinds), tuple(boxes))


def tokenize(text: str, lang: str) -> Tokens:
    """The recogniser's words for a text (:mod:`sortbot.speech.languages` says how).

    >>> tokenize("Put the left-hand one, please!", "en")
    ('put', 'the', 'left', 'hand', 'one', 'please')
    """
    return speech_language(lang).words(text)


def contract(sentence: Tokens, rules: Sequence[tuple[Tokens, str]]) -> Tokens:
    """The sentence with every rule's words replaced by its contraction.

    >>> contract(("what", "is", "on", "the", "table"), [(("what", "is"), "what's")])
    ("what's", 'on', 'the', 'table')
    """
    out = list(sentence)
    for parts, word in rules:
        n, i = len(parts), 0
        while i + n <= len(out):
            if tuple(out[i : i + n]) == parts:
                out[i : i + n] = [word]
            i += 1
    return tuple(out)


def _strings(raw: Any) -> Iterator[str]:
    """Every phrase in a lexicon file: list items and table keys, not comments or synsets."""
    if isinstance(raw, str):
        yield raw
    elif isinstance(raw, list):
        for v in raw:
            yield from _strings(v)
    elif isinstance(raw, Mapping):
        for k, v in raw.items():
            if k.startswith("_"):
                continue
            if isinstance(v, (str, int, float)) or v is None:
                yield k  # a table's value is what the phrase means ("how many": how_many)
            else:
                yield from _strings(v)


def _lists(raw: Mapping[str, Any]) -> dict[str, tuple[str, ...]]:
    """Lexicon keys (and dotted sub-keys) to the phrases under them."""
    out: dict[str, tuple[str, ...]] = {}
    for key, value in raw.items():
        if key.startswith("_"):
            continue
        out[key] = tuple(s for s in _strings(value) if "." not in s)
        if isinstance(value, Mapping):
            for sub, v in value.items():
                if not sub.startswith("_") and isinstance(v, (list, Mapping)):
                    out[f"{key}.{sub}"] = tuple(s for s in _strings(v) if "." not in s)
    return out


#: A slot's phrases and their weights.
Fill = Mapping[str, float]


def _alike(phrases: Iterable[str]) -> dict[str, float]:
    """Phrases of one weight each (a phrase listed twice weighs two)."""
    out: dict[str, float] = {}
    for p in phrases:
        out[p] = out.get(p, 0.0) + 1.0
    return out


def _bad_file(message: str) -> SpeechError:
    """A data file the corpus needs that is missing or malformed (``message`` names it)."""
    return SpeechError("bad_path", message)


class CorpusBuilder:
    """Everything but the scene, loaded once per language; :meth:`build` per scene."""

    def __init__(self, lang: str, lexicon: Lexicon, cases: CaseBase, path: Path | None = None):
        self.lang = lang
        self.lexicon = lexicon
        self.cases = cases
        self.wording: Wording = wording_for(lang, lexicon)
        self._lex_path = data_dir() / "lexicon" / f"{lang}.json"
        self.lists = _lists(read_json_object(self._lex_path, "lexicon", _bad_file))
        p = path or data_dir() / "speech" / f"{lang}.json"
        if path is None and not p.exists():
            raise SpeechError(
                "no_model",
                f"speech input in {lang!r} is not available yet: this build has no patterns"
                f" for its recogniser's language model ({p}); type instead",
            )
        spec = read_json_object(p, "speech corpus patterns", _bad_file)
        self.templates = tuple(str(t) for t in spec.get("templates", ()))
        self.samples = int(spec.get("samples", 40))
        np_spec = spec.get("np", {})
        self.counts: tuple[int | str | None, ...] = tuple(np_spec.get("counts", [None, 1]))
        #: the numbers of this lexicon table above the counts are one count choice more,
        #: shared among them ("put the four lemons ...", "put three peaches ...")
        self.more_counts = self._more_counts(str(np_spec.get("more_counts", "")), p)
        self.definite: tuple[bool, ...] = tuple(np_spec.get("definite", [False, True]))
        #: the word that stands for a thing's name in a description ("the small red one")
        self.pronoun = str(np_spec.get("pronoun", ""))
        self.alone: tuple[str, ...] = tuple(str(k) for k in spec.get("alone", ()))
        raw_answers = spec.get("answers", {})
        if not isinstance(raw_answers, Mapping):
            raise SpeechError("bad_path", f"{p}: 'answers' must be a table of slot -> templates")
        self.answers: dict[str, tuple[str, ...]] = {
            str(k): tuple(str(t) for t in v) for k, v in raw_answers.items()
        }
        self.answer_share = float(spec.get("answer_share", 0.5))
        #: a list whose words may lead any answer ("oh, the green ones"), and how often an
        #: answer pattern is sampled so led, against once as it is
        self.answer_lead = str(spec.get("answer_lead", ""))
        self.answer_lead_share = float(spec.get("answer_lead_share", 0.5))
        self.spoken_as = [
            (tokenize(str(a), lang), tokenize(str(b), lang))
            for a, b in spec.get("spoken_as", {}).items()
        ]
        every = [*self.templates, *(t for ts in self.answers.values() for t in ts)]
        for t in every:
            for slot in _SLOT.findall(t):
                if slot not in FILL_SLOTS and slot not in self.lists:
                    raise SpeechError("bad_path", f"{p}: template slot {{{slot}}} is unknown")
        for key in self.alone:
            if key not in self.lists:
                raise SpeechError("bad_path", f"{p}: 'alone' names {key!r}, no lexicon list")
        if self.answer_lead and self.answer_lead not in self.lists:
            raise SpeechError("bad_path", f"{p}: 'answer_lead' names no lexicon list")

    def _more_counts(self, table: str, path: Path) -> tuple[int, ...]:
        if not table:
            return ()
        raw = read_json_object(self._lex_path, "lexicon", _bad_file).get(table)
        if not isinstance(raw, Mapping):
            raise SpeechError("bad_path", f"{path}: 'more_counts' names no lexicon table")
        top = max((c for c in self.counts if isinstance(c, int)), default=0)
        return tuple(sorted({v for v in raw.values() if isinstance(v, int) and v > top}))

    def count_choices(self) -> list[tuple[int | str | None, float]]:
        """The counts a noun phrase is said with, each with its weight: the listed ones alike,
        and the numbers above them as one choice more, shared among them."""
        out: list[tuple[int | str | None, float]] = [(c, 1.0) for c in self.counts]
        out += [(n, 1.0 / len(self.more_counts)) for n in self.more_counts]
        return out

    def concept_words(self, kind: str) -> tuple[str, ...]:
        return tuple(
            w for c in self.lexicon.concepts(kind) for w in c.words.get(self.lang, (c.key,))
        )

    def noun_phrases(self, scene: SceneWords) -> list[str]:
        return list(self.weighted_noun_phrases(scene))

    def weighted_noun_phrases(
        self, scene: SceneWords, definite: Sequence[bool] | None = None, counted: bool = True
    ) -> dict[str, float]:
        """The scene's noun phrases, each with its weight in the noun phrases' class (its
        count's weight, :meth:`count_choices`; the most of any two ways it is made); with
        ``definite``, only those made so (the patterns' choices by default); not ``counted``:
        with no count or "a" only."""
        articles = self.definite if definite is None else tuple(definite)
        counts = [(c, w) for c, w in self.count_choices() if counted or c in (None, 1)]
        sizes: list[str | None] = [None, *(c.key for c in self.lexicon.concepts("sizes"))]
        places: list[str | None] = [None, *(c.key for c in self.lexicon.concepts("locations"))]
        out: dict[str, float] = {}

        def add(phrase: str, weight: float = 1.0) -> None:
            out[phrase] = max(out.get(phrase, 0.0), weight)

        for (name, color), size, place in product(scene.kinds, sizes, places):
            for col in (None, color):
                for (count, weight), the in product(counts, articles):
                    add(self.wording.np(Phrase(name, col, size, place), count, the), weight)
        for phrase, weight in self.pronoun_phrases(scene, sizes, places, articles, counts).items():
            add(phrase, weight)
        # a container in the singular: a request has one destination, and "the baskets on the
        # left" as half the destinations' phrases had "the basket ..." heard "the baskets ..."
        # (the evaluation sets say a container's plural 11 times in some 10,000 mentions)
        for name in scene.containers:
            noun = self.lexicon.word("names", name, self.lang)
            for place in places:
                add(self.wording.np(Phrase(name, location=place), 1, True))
                # "the left basket", "the far box": each word of the place as the noun's
                # modifier, as the answer patterns' "the {location} {container}" has them
                for word in self._place_words(place):
                    add(self.wording.np(Phrase(name, noun=f"{word} {noun}"), 1, True))
        return out

    def _place_words(self, place: str | None) -> tuple[str, ...]:
        concept = self.lexicon.concept("locations", place) if place else None
        return concept.words.get(self.lang, (concept.key,)) if concept is not None else ()

    def pronoun_phrases(
        self,
        scene: SceneWords,
        sizes: Sequence[str | None],
        places: Sequence[str | None],
        articles: Sequence[bool] | None = None,
        counts: Sequence[tuple[int | str | None, float]] | None = None,
    ) -> dict[str, float]:
        """The scene's descriptions with the pronoun for the name ("the small red ones",
        "move the big green one", "the one on the left"), each once, with its count's weight:
        the dialogue reads them as the described things, and the names' phrases alone made
        "ones" a word the model had after almost nothing ("the small red ones" heard "the
        small red one ends")."""
        if not self.pronoun:
            return {}
        colors = [None, *dict.fromkeys(color for _, color in scene.kinds)]
        out: dict[str, float] = {}
        for color, size, place in product(colors, sizes, places):
            if color is None and size is None and place is None:
                continue
            choices = product(
                self.count_choices() if counts is None else counts,
                self.definite if articles is None else articles,
            )
            for (count, weight), definite in choices:
                if color is None and size is None and count not in (None, 1):
                    continue  # "two ones on the left": a count needs a description
                phrase = self.wording.np(Phrase(None, color, size, place, noun=self.pronoun),
                                         count, definite)  # fmt: skip
                out[phrase] = max(out.get(phrase, 0.0), weight)
        return out

    def case_sentences(self, scene: SceneWords) -> list[str]:
        """Each case's problem, and again with the scene's values in the case's slots."""
        out = []
        for case in self.cases.index.cases:
            out.append(case.problem)
            state = case.initial_state
            for (name, color), size in product(scene.kinds, ("big", "small")):
                text = case.problem
                swaps = {"Obj_name": name, "Obj_color": color, "Obj_size": size}
                if scene.containers and "Des_name" in state:
                    swaps["Des_name"] = scene.containers[0]
                for slot, value in swaps.items():
                    text = self._swap(text, slot, state.get(slot), value)
                out.append(text)
        return out

    def _swap(self, text: str, slot: str, old: str | None, new: str) -> str:
        kind = {"Obj_name": "names", "Des_name": "names", "Obj_color": "colors"}.get(slot, "sizes")
        if old is None:
            return text
        a = self.lexicon.word(kind, old, self.lang)
        b = self.lexicon.word(kind, new, self.lang)
        if kind == "names":  # plural forms too, as the wording makes them
            pa = self.wording.np(Phrase(old, noun=a), None)
            pb = self.wording.np(Phrase(new, noun=b), None)
            text = re.sub(rf"\b{re.escape(pa)}\b", pb, text) if pa != a else text
        if not speech_language(self.lang).word_boundaries:
            return text.replace(a, b)
        return re.sub(rf"\b{re.escape(a)}\b", b, text)

    def _fill(self, words: SceneWords) -> dict[str, Fill]:
        """Each slot's phrases with their weights (the noun phrases' counts', the others'
        alike; a phrase listed twice counts twice)."""
        nps = self.weighted_noun_phrases(words)
        dests = {
            p: w for p, w in nps.items() if any(self._mentions(p, c) for c in words.containers)
        }
        dests = dests or nps
        things = {p: w for p, w in nps.items() if p not in dests} or nps
        #: after a question word, which is the phrase's determiner ("how many green apples",
        #: "which red ones"; no article, no count): "what the red apple" is no question, and
        #: as one of the patterns' fills it made "put the ..." heard "what the ..."
        bare = {
            p: w
            for p, w in self.weighted_noun_phrases(words, (False,), counted=False).items()
            if p not in dests
        } or things
        names: list[str] = []
        for name, _color in words.kinds:
            noun = self.lexicon.word("names", name, self.lang)
            names += [noun, self.wording.np(Phrase(name, noun=noun), None)]
        plain: dict[str, Sequence[str]] = {
            "num": list(self.lists.get("numbers", ())) or ["one"],
            "color": self.concept_words("colors"),
            "size": self.concept_words("sizes"),
            "location": self.concept_words("locations"),
            "place": [self.wording.location(c.key) for c in self.lexicon.concepts("locations")],
            "name": list(dict.fromkeys(names)),
            "container": [self.lexicon.word("names", c, self.lang) for c in words.containers],
            "surface": [*self.lists.get("platform_words", ()), *self._platform_words()],
        }
        return {
            "np": things,
            "bare_np": bare,
            "dest": dests,
            **{k: _alike(v) for k, v in plain.items()},
        }

    def _platform_words(self) -> tuple[str, ...]:
        concept = self.lexicon.concept("names", "platform")
        return concept.words.get(self.lang, ()) if concept is not None else ()

    def _patterns(
        self, templates: Sequence[str], fill: Mapping[str, Fill | Sequence[str]], samples: int = 0
    ) -> list[Pattern]:
        """Each template as a pattern of classes: a slot is the class of its fills (with the
        words written after it, so that a contraction or a spelling across the two is made:
        "{interrogatives} is" has "what's"), every fill alike; the pattern's mass is the
        number of distinct sentences that ``samples`` random fills of it give (every one of
        a pattern with fewer combinations), as when the patterns were filled at random."""
        made: dict[tuple[str, Tokens], PhraseClass] = {}
        out = []
        for template in templates:
            pieces = _SLOT.split(template)
            classes: list[PhraseClass] = []
            lead = tokenize(pieces[0], self.lang)
            if lead:
                classes.append(PhraseClass.of(self.respell(lead)))
            combinations = 1
            for slot, text in zip(pieces[1::2], pieces[2::2], strict=True):
                tail = tokenize(text, self.lang)
                choices = self._choices(slot, fill)
                if (slot, tail) not in made:
                    made[(slot, tail)] = PhraseClass.weighted(
                        (self.respell((*tokenize(c, self.lang), *tail)), w)
                        for c, w in choices.items()
                    )
                classes.append(made[(slot, tail)])
                combinations *= len(choices)
            out.append(Pattern(tuple(classes), distinct(combinations, samples or self.samples)))
        return out

    def build(self, scene: SemanticMap) -> ClassCorpus:
        """The corpus for one scene (deterministic): the sentences a user may say, and the
        task patterns as patterns of classes (:mod:`sortbot.speech.classlm`).

        The lexicon's phrases are sentences of their own only for the lists named ``alone``
        in the patterns file (yes, no, numbers ...); the rest are :meth:`words`.
        """
        words = SceneWords.of(scene, self.lexicon, self.cases.destination_names(self.lexicon))
        fill = self._fill(words)
        lines: list[str] = list(self.case_sentences(words))
        for key in self.alone:
            lines.extend(self.lists[key])
        mass = dict.fromkeys(self._tokens(lines), 1.0)
        for phrase, w in [*fill["np"].items(), *fill["dest"].items()]:
            t = self.respell(tokenize(phrase, self.lang))
            if t:
                mass[t] = max(mass.get(t, 0.0), w)
        sentences = ClassCorpus(tuple(Pattern.sentence(t, m) for t, m in mass.items()))
        return sentences + ClassCorpus(tuple(self._patterns(self.templates, fill)))

    def words(self) -> Tokens:
        """Every word of the lexicon's phrases and the concepts: in the vocabulary, so that
        the recogniser can hear them anywhere, without being sentences of their own."""
        lines = [v for values in self.lists.values() for v in values]
        for kind in ("colors", "sizes", "locations", "names", "categories"):
            lines.extend(self.concept_words(kind))
        # a name's plural as the wording makes it ("how many kiwis?" about a scene without
        # any: "kiwis" was no word of the model, heard "kiwi see" and refused as no request)
        for c in self.lexicon.concepts("names"):
            for noun in c.words.get(self.lang, (c.key,)):
                lines.append(self.wording.np(Phrase(c.key, noun=noun), None))
        return tuple(dict.fromkeys(w for line in lines for w in tokenize(line, self.lang)))

    def classes(self, scene: SemanticMap) -> dict[Tokens, tuple[Tokens, ...]]:
        """The phrases that fill the patterns' name slots, as classes (for
        :func:`~sortbot.speech.ngram.fit`): every object name of the lexicon, in the singular
        and in the plural as the wording makes it, to the scene's names of the same number;
        every container's name to the scene's containers'. The corpus has only the scene's
        names in those slots, so a question about a thing not on the table ("how many
        kiwis?") read as unlikely as word salad; as the class it reads as the task does."""
        words = SceneWords.of(scene, self.lexicon, self.cases.destination_names(self.lexicon))
        boxes = self.cases.destination_names(self.lexicon)
        out: dict[Tokens, tuple[Tokens, ...]] = {}
        for in_scene, is_box in (([n for n, _ in words.kinds], False), (words.containers, True)):
            members = [self._forms(name, self.lexicon.word("names", name, self.lang))
                       for name in dict.fromkeys(in_scene)]  # fmt: skip
            singular = tuple(dict.fromkeys(m[0] for m in members))
            plural = tuple(dict.fromkeys(m[1] for m in members))
            for c in self.lexicon.concepts("names"):
                if (c.key in boxes) != is_box:
                    continue
                for noun in c.words.get(self.lang, (c.key,)):
                    one, many = self._forms(c.key, noun)
                    for form, cls in ((one, singular), (many, plural)):
                        if cls and form:
                            out[form] = tuple(dict.fromkeys([*out.get(form, ()), *cls]))
        return out

    def _forms(self, name: str, noun: str) -> tuple[Tokens, Tokens]:
        """A name's noun in the singular and in the plural, as the recogniser spells them."""
        plural = self.wording.np(Phrase(name, noun=noun), None)
        return self.respell(tokenize(noun, self.lang)), self.respell(tokenize(plural, self.lang))

    def answers_to(self, scene: SemanticMap, slots: Sequence[str]) -> ClassCorpus:
        """What a user may answer when the robot has asked for ``slots`` (an ``ask`` reply's
        slots, or ``confirm``): the answer patterns of those slots, filled from the scene.
        Empty when the patterns file has none for them."""
        templates = [t for slot in slots for t in self.answers.get(slot, ())]
        if not templates:
            return ClassCorpus()
        words = SceneWords.of(scene, self.lexicon, self.cases.destination_names(self.lexicon))
        fill = self._fill(words)
        templates = list(dict.fromkeys(templates))
        patterns = self._patterns(templates, fill)
        if self.answer_lead:  # "oh, the green ones": an interjection before the answer
            led = [f"{{{self.answer_lead}}} {t}" for t in templates]
            patterns += self._patterns(
                led, fill, max(1, round(self.samples * self.answer_lead_share))
            )
        return ClassCorpus(tuple(patterns))

    def respell(self, words: Tokens) -> Tokens:
        """``spoken_as``: one spelling for word sequences that sound the same."""
        for old, new in self.spoken_as:
            n, i, out = len(old), 0, list(words)
            while i + n <= len(out):
                if tuple(out[i : i + n]) == old:
                    out[i : i + n] = new
                i += 1
            words = tuple(out)
        return words

    def contractions(
        self, corpus: Iterable[Tokens], is_word: Callable[[str], bool]
    ) -> list[tuple[Tokens, str]]:
        """Spoken contractions of the corpus's word pairs ("what is" -> "what's"): the
        lexicon's whole-word contractions with an apostrophe and its suffix rules (n't, 's,
        're ...), kept where ``is_word`` (the pronunciation dictionary) knows the result."""
        raw = read_json_object(self._lex_path, "lexicon", _bad_file)
        rules: dict[Tokens, str] = {}
        suffixes = {v: k for k, v in raw.get("suffixes", {}).items() if isinstance(v, str)}
        pairs = {(a, b) for t in corpus for a, b in pairwise(t)}
        for a, b in sorted(pairs):  # the generic rules first: "is not" -> "isn't"
            word = a + suffixes[b] if b in suffixes else ""
            if word and is_word(word):
                rules[(a, b)] = word
        for word, parts in raw.get("contractions", {}).items():
            if "'" in word and isinstance(parts, list) and is_word(word):
                rules.setdefault(tuple(str(p) for p in parts), word)
        return list(rules.items())

    def _tokens(self, lines: Iterable[str]) -> list[Tokens]:
        out = [self.respell(tokenize(line, self.lang)) for line in lines]
        return [t for t in dict.fromkeys(out) if t]

    def _choices(self, slot: str, fill: Mapping[str, Fill | Sequence[str]]) -> Fill:
        given = fill.get(slot) or self.lists.get(slot) or ("",)
        return given if isinstance(given, Mapping) else _alike(given)

    def _mentions(self, phrase: str, container: str) -> bool:
        word = self.lexicon.word("names", container, self.lang)
        return word in phrase
