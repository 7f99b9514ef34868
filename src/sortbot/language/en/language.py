"""``EnglishLanguage``: the English implementation of :class:`sortbot.language.base.Language`."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TypeVar

from sortbot.language.base import Mention, Parse, Sentence, Token, Vocabulary
from sortbot.language.en import chunks as chunking
from sortbot.language.en import slots
from sortbot.language.en.asides import said_to_others
from sortbot.language.en.cues import Cues, read_cues
from sortbot.language.en.landmarks import (
    among_others,
    noun_before,
    read_landmarks,
    with_landmarks,
)
from sortbot.language.en.names import NameResolver
from sortbot.language.en.negated import cut_negated_clauses, negated_predicate
from sortbot.language.en.resources import EnglishWords, load_words
from sortbot.language.en.spelling import edits, nearest, one, swaps
from sortbot.language.en.tagging import SCENE_KINDS, Info, Word, sentence, tag, word_info
from sortbot.language.en.tokens import RawToken, tokenize
from sortbot.language.en.wordnet import WordNet
from sortbot.language.lexicon import Lexicon
from sortbot.language.similarity import sentence_similarity

_K = TypeVar("_K")
_V = TypeVar("_V")
_WN_POS = {"NOUN": "n", "VERB": "v", "ADJ": "a", "ADV": "r"}
_CACHE_LIMIT = 50_000
_PERSON_LEXFILE = 18  # WordNet's noun.person
_NUMBER_SIMILARITY = 0.6  # "two" vs "three": both quantities, as HowNet's shared sememe gives


class EnglishLanguage:
    """English tokens, POS, WordNet similarity and slot extraction.

    Every instance keeps its own caches; WordNet files are memory-mapped, not loaded.
    """

    code = "en"

    def __init__(
        self,
        lexicon: Lexicon | None = None,
        words_path: Path | None = None,
        wordnet: WordNet | None = None,
    ) -> None:
        self.lexicon = lexicon or Lexicon.load()
        self.wordnet = wordnet or WordNet()
        self.words: EnglishWords = load_words(words_path)
        self._names = NameResolver(self.lexicon, self.words, self.wordnet)
        self._info: dict[str, Info] = {}
        #: word -> (as meant, how unknown, the known words one slip away)
        self._spelling: dict[str, tuple[str, int, frozenset[str]]] = {}
        self._wsim: dict[tuple[str, str, str, str], float] = {}
        self._sort: dict[str, bool] = {}
        self._seeds: tuple[tuple[str, int], ...] | None = None

    # -- Language protocol -------------------------------------------------------------------

    def analyse(self, text: str) -> Sentence:
        """Tokenise, tag, drop global qualifiers, find the central word (Fig. 8)."""
        return self._analyse(text)[1]

    def without_story(self, text: str, vocab: Vocabulary) -> str:
        """English reads the asides of a story in the dialogue (``dialogue.asides``)."""
        return text

    def standard(self, text: str, vocab: Vocabulary) -> str:
        """``text`` as meant when typed in a hurry: texting shorthand written out (en.json
        ``shorthand``: "pls", "n", "u"; ``digit_words``: "2" before "the" or "u"), and each
        slip of typing mended to the word the robot knows (``_spelled``: "exept", "moev",
        "wite" beside white things), so that every reader of the text sees the words meant.
        A capitalised word inside a sentence (a name) and a word with an apostrophe stay as
        typed; so does a real word the robot does not know ("the kiwis")."""
        words = self.words
        found = list(_WORD.finditer(text))
        out: list[str] = []
        end = 0
        for k, m in enumerate(found):
            w = m.group()
            low = w.lower()
            before = text[found[k - 1].end() : m.start()] if k else ""
            start = k == 0 or bool(_SENTENCE_END.search(before))
            meant = None
            if w != low and not (start and w[1:] == low[1:]):
                pass  # "Jamie", "NASA": a name, or shouted
            elif low in words.shorthand:
                meant = words.shorthand[low]
            elif low in words.digit_words:
                after = found[k + 1] if k + 1 < len(found) else None
                if after is not None and not text[m.end() : after.start()].strip():
                    nxt = after.group().lower()
                    if words.shorthand.get(nxt, nxt) in words.digit_words_before:
                        meant = words.digit_words[low]  # "closest 2 u", "2 the tray"
            elif "'" not in low and low not in words.contractions:
                fixed = self._spelled(RawToken(low, low), vocab.names, vocab.colors).norm
                meant = fixed if fixed != low else None
            if meant is not None:
                out.append(text[end : m.start()] + meant)
                end = m.end()
        out.append(text[end:])
        return "".join(out)

    def word_similarity(self, a: Token, b: Token) -> float:
        """1 for the same lemma; Wu-Palmer over WordNet senses of the same POS; else 0."""
        if a.lemma == b.lemma:
            return 1.0
        key = (a.lemma, a.pos, b.lemma, b.pos)
        found = self._wsim.get(key)
        if found is None:
            found = self._word_similarity(a, b)
            _remember(self._wsim, key, found)
        return found

    def sentence_similarity(self, s1: Sentence, s2: Sentence) -> float:
        """Eqs. 3-4 with this language's word similarity."""
        return sentence_similarity(s1, s2, self.word_similarity)

    def parse(self, text: str, vocab: Vocabulary) -> Parse:
        """The slots of an utterance against a scene's vocabulary."""
        if not isinstance(text, str):
            text = str(text)

        def reader(words: str) -> Mention:
            return self._landmark(words, vocab)

        text = said = among_others(text)
        negated = cut_negated_clauses(text, reader, lambda t: noun_before(t, reader))
        text, left_out = negated.text, negated.left_out
        rest, marks = read_landmarks(text, reader)
        parse = None
        if marks:
            found = with_landmarks(self._parse(rest, vocab), rest, marks, self.words.put_verbs)
            if found is not None:
                parse = replace(found, sentence=self._analyse(text, vocab.names)[1])
        parse = _superlative(parse or self._parse(text, vocab), text)
        if self._denies_in_question(text):
            # "how many cups are not on the left?": a denial a question makes that no reading
            # above took (no attribute, no clause) is said back, never dropped
            return replace(parse, unknown=(*parse.unknown, "not"), meaning_unread=("not",))
        if negated.unread:  # "the jars that are not on the left": "not" is said back
            parse = replace(parse, unread=(*parse.unread, "not"))
        if not left_out:
            return parse
        if len(left_out) == 1 and parse.exclude is None:
            # "the basket that isn't green": what the clause denies is left out
            sent = self._analyse(said, vocab.names)[1]
            return replace(parse, exclude=left_out[0], sentence=sent)
        return replace(
            parse, unknown=(*parse.unknown, "not"), meaning_unread=("not",)
        )  # said back, never ignored

    def _denies_in_question(self, text: str) -> bool:
        """The text asks a question and still says "not" outside its asides ("..., my eyes
        aren't what they were" is a remark about oneself)."""
        if not negated_predicate(text):
            return False  # ("I can't quite see from here": no predicate of the things)
        ws, _, cues = self._analyse(text)
        return cues.asking and any(
            w.norm == "not" and not w.qualifier and i not in cues.used for i, w in enumerate(ws)
        )

    def _landmark(self, words: str, vocab: Vocabulary) -> Mention:
        """What a landmark's words describe ("the blue cup", "the left basket"); a noun the
        scene lacks is kept as the user's word, to be said back."""
        p = self._parse(words, vocab)
        said = p.obj if not p.obj.empty else p.dest
        targets = said.named
        if targets and targets <= vocab.containers and said.word:
            # the nearest container will do as a destination ("bin" -> basket), not as a
            # landmark: "next to the kettle" with no kettle is said back
            forms = {said.word.lower(), *(t.lemma for t in p.sentence.tokens)}
            if not any(self.lexicon.lookup(w, "en", "categories") for w in forms):
                meant = {c.key for w in forms for c in self.lexicon.lookup(w, "en", "names")}
                if not (meant | forms) & targets:
                    return Mention(unknown_name=said.word)
        return said

    def _parse(self, text: str, vocab: Vocabulary) -> Parse:
        ws, sent, cues = self._analyse(text, vocab.names)

        def modifier(w: Word, before_noun: bool) -> tuple[str, str] | None:
            return self._modifier(w, before_noun, vocab.colors)

        found = chunking.chunk(ws, set(cues.used), self.words, modifier, self.is_sort_verb)
        found = chunking.colour_heads(found, vocab.names, self._colour_of(vocab))
        parse = slots.assign(sent, ws, cues, found, vocab, self._names, self.words)
        unknown = self._unknown(ws, cues.used, vocab)
        return replace(parse, unknown=unknown, unread=self._unread(ws, unknown, parse, vocab))

    # -- pieces ------------------------------------------------------------------------------

    def is_sort_verb(self, w: Word) -> bool:
        """A sorting verb: listed in en.json, or a WordNet hyponym of a sorting synset."""
        lemma = w.lemma
        found = self._sort.get(lemma)
        if found is None:
            found = self._sort_verb(lemma)
            _remember(self._sort, lemma, found)
        return found

    def _sort_verb(self, lemma: str) -> bool:
        words = self.words
        if lemma in words.not_sort_verbs:
            return False
        if lemma in words.sort_verbs:
            return True
        if self._seeds is None:
            found = (self.wordnet.synset_named(n) for n in words.sort_synsets)
            self._seeds = tuple(s.key for s in found if s is not None)
        for s in self.wordnet.synsets(lemma, "v", limit=words.sort_senses):
            if any(self.wordnet.is_a(s.key, k, words.sort_steps) for k in self._seeds):
                return True
        return False

    def _analyse(
        self, text: str, names: frozenset[str] = frozenset()
    ) -> tuple[tuple[Word, ...], Sentence, Cues]:
        if not isinstance(text, str):
            text = str(text)
        raw = tuple(
            self._spelled(t, names)
            for t in tokenize(text, self.words.contractions, self.words.suffixes)
        )
        raw = self._analytic_superlatives(raw)
        infos = [self._word_info(t.norm) for t in raw]
        raw, infos = self._homophones(raw, infos)
        others = said_to_others(raw, infos, names, self._person, self.lexicon, self.words)
        asides = self._reported(raw, infos, names) | others
        ws = tag(raw, infos, self.words, names, asides)
        cues = read_cues(ws, self.words, self.is_sort_verb, names)
        return ws, sentence(text, ws, cues.interrogative_at), cues

    def _analytic_superlatives(self, raw: tuple[RawToken, ...]) -> tuple[RawToken, ...]:
        """ "The notebook most near to you", "the most far tray": "most" before an adjective
        whose superlative the robot reads as a place or a size is that superlative
        ("nearest", "farthest"), as learners say it; "more" before one whose comparative is
        a place is that comparative ("the scaler more close to you": "closer")."""
        out: list[RawToken] = []
        i = 0
        while i < len(raw):
            t = raw[i]
            meant = None
            if i + 1 < len(raw) and t.norm in self.words.analytic_superlative:
                meant = self._superlative(raw[i + 1].norm)
            elif i + 1 < len(raw) and t.norm in self.words.analytic_comparative:
                meant = self._comparative(raw[i + 1].norm)
            if meant is not None:
                out.append(RawToken(f"{t.text} {raw[i + 1].text}", meant))
                i += 2
                continue
            out.append(t)
            i += 1
        return tuple(out)

    def _superlative(self, base: str) -> str | None:
        """The superlative of adjective ``base`` that names a place or a size, or None; a side
        word's is the one in -most ("left": "leftmost")."""
        if not base.isalpha() or base in self.words.analytic_superlative:
            return None
        if "locations" in self._word_info(base + "most").kinds:
            return base + "most"  # "most left", "most front": a side's superlative ("leftmost")
        regular = (base + "est", base + "st", base + base[-1] + "est", base[:-1] + "iest")
        irregular = self.wordnet.inflected(base, "a")
        for form in (*regular, *irregular):
            if not form.endswith("est") or not self._word_info(form).kinds & _PLACE_OR_SIZE:
                continue
            if form in irregular or base in self.wordnet.regular_bases(form, "a"):
                return form
        return None

    def _comparative(self, base: str) -> str | None:
        """The comparative of adjective ``base`` that names a place ("close": "closer"), or
        None (a size's is not read: "more small ones" are other small ones)."""
        if not base.isalpha() or base in self.words.analytic_comparative:
            return None
        regular = (base + "er", base + "r", base + base[-1] + "er", base[:-1] + "ier")
        irregular = self.wordnet.inflected(base, "a")
        for form in (*regular, *irregular):
            if not form.endswith("er") or "locations" not in self._word_info(form).kinds:
                continue
            if form in irregular or base in self.wordnet.regular_bases(form, "a"):
                return form
        return None

    def _homophones(
        self, raw: tuple[RawToken, ...], infos: list[Info]
    ) -> tuple[tuple[RawToken, ...], list[Info]]:
        """A word speech-to-text typed for another that sounds the same (en.json homophones)
        is that word where only it fits: a colour between an article or a number and the
        noun ("the blew glove", "the read brush"), a number between a verb of putting and a
        plural noun ("put to sponges in the bucket", "grab for pens")."""
        table = self.words.homophones
        out, found = list(raw), list(infos)
        for i, t in enumerate(raw):
            meant = table.get(t.norm)
            if meant is None or i == 0 or i + 1 >= len(raw):
                continue
            before, after = infos[i - 1], infos[i + 1]
            noun_next = after.nounish and not after.closed and not after.modifier
            if self.lexicon.lookup(meant, "en", "colors"):
                fits = noun_next and (bool(before.closed & {"DET"}) or before.number is not None)
            else:
                verb = before.lemmas.get("v")
                putting = verb in self.words.put_verbs or verb in self.words.sort_verbs
                plural = after.lemmas.get("n") not in (None, raw[i + 1].norm)
                fits = (
                    putting and noun_next and plural and self.words.numbers.get(meant) is not None
                )
            if fits:
                out[i] = RawToken(meant, meant)
                found[i] = self._word_info(meant)
        return tuple(out), found

    def _reported(
        self, raw: tuple[RawToken, ...], infos: list[Info], names: frozenset[str]
    ) -> frozenset[int]:
        """The words that pass a person's request on ("Mummy says the timer goes in the
        basket", "my son wants the red car", "Grandma told me to put ..."): at a clause's
        start, a noun whose first WordNet sense is a person and that the scene does not name,
        then a reporting verb (and "that", or "me to"): the request is what follows. Such a
        noun said to someone ("no sweetie, the small car") is an address."""
        out: set[int] = set()
        for i, t in enumerate(raw):
            # an address: "no sweetie, ...", "..., kiddo.", "thanks, son": a person alone
            # between pauses, or after an interjection
            before = i == 0 or raw[i - 1].punct or "INTJ" in infos[i - 1].closed
            last = i + 1 == len(raw) or raw[i + 1].punct
            # typed with no comma, an address ends the utterance after its last phrase ("the
            # blue ball in the box son"), not a phrase of its own ("next to the teacher")
            after_phrase = 0 < i == len(raw) - 1 and not infos[i - 1].closed
            spoken_to = (before or after_phrase) and last and not t.punct
            if spoken_to and self._person(t.norm, infos[i], names):
                out.add(i)
            if i and not raw[i - 1].punct:
                continue
            j = i
            if j < len(raw) and infos[j].closed & {"DET", "PRON"} and not infos[j].lemmas:
                j += 1  # "my son", "the kid"
            if j + 1 >= len(raw) or not self._person(raw[j].norm, infos[j], names):
                continue
            verb = infos[j + 1].lemmas.get("v")
            if verb not in self.words.reporting_verbs:
                continue
            end = j + 2
            if end < len(raw) and raw[end].norm == "that":
                end += 1
            elif end + 1 < len(raw) and raw[end + 1].norm == "to" and infos[end].closed:
                end += 2  # "told me to", "wants you to"
            if end < len(raw):
                out.update(range(i, end))
        return frozenset(out)

    def _person(self, norm: str, info: Info, names: frozenset[str]) -> bool:
        """A noun that names a person first ("mummy", "my son", "the kid"), not a thing the
        scene has (a "doll", a toy "teacher"), nor a word of colour, size or place ("white",
        whose first WordNet sense is a person, said alone answers "what colour?")."""
        noun = info.lemmas.get("n")
        if noun is None or norm in names or noun in names or info.kinds & SCENE_KINDS:
            return False
        first = self.wordnet.synsets(noun, "n", limit=1)
        return bool(first) and first[0].lexfile == _PERSON_LEXFILE

    def _spelled(
        self,
        t: RawToken,
        names: frozenset[str] = frozenset(),
        colors: frozenset[str] = frozenset(),
    ) -> RawToken:
        """A word nobody knows that is one slip of typing away from one known word is that
        word: two neighbouring letters swapped ("teh", "rigth", "bukcet"), or, in a word of
        four letters or more, one letter left out, added or mistyped ("blck", "bucet",
        "towl"). The scene's own names (``names``) are tried first, then every word the robot
        knows (en.json, the lexicon); among several, the one that sounds as typed, then one of
        the scene's names and ``colors``, then a swap or a keyboard slip wins
        (spelling.nearest). A rare
        word WordNet has ("maks": "mak") is mended only to a scene name, and only by a swap. A
        word of the lexicon, a scene name or its plural, a known word with a plural "-s"
        ("others"), or a word near none or several known words alike stays as typed."""
        n = t.norm
        if n in names:
            return t
        entry = self._spelling.get(n)
        if entry is None:
            entry = n, 0, frozenset()
            es = len(n) > 4 and n.endswith("es") and self._known(n[:-2])
            inflected = n.endswith("s") and (self._known(n[:-1]) or es)
            if 3 <= len(n) <= 20 and n.isascii() and n.isalpha() and not self._known(n):
                if inflected:
                    pass  # "others": a known word's plural is no slip
                elif any(self.wordnet.morphy(n, p) for p in ("n", "v", "a", "r")):
                    entry = n, 1, frozenset()
                else:
                    near = frozenset(w for w in edits(n, 4) if self._known(w))
                    entry = one(near) or n, 2, near
            _remember(self._spelling, n, entry)
        fixed, level, near = entry
        info = self._word_info(n) if level and names else None
        if info is not None and (info.lemmas.get("n") in names or set(info.other_nouns) & names):
            return t  # "pompoms" beside the scene's "pompom", "onesies": a plural is no slip
        if level == 2 and fixed == n and near:
            # "evry": "every", not "very"; "wite" beside white things: "white", not "with"
            fixed = nearest(n, near, names | colors) or n
        if level and names:
            named = one(swaps(n) & names)
            if level == 2:
                named = named or one(edits(n, 4) & names)
                if n.endswith("s") and not n.endswith("ss") and not named:
                    # "mussles": a slip of the scene's "mussel", said in the plural
                    single = one(edits(n[:-1], 4) & names)
                    named = f"{single}s" if single else None
            fixed = named or fixed
        return t if fixed == n else RawToken(fixed, fixed)

    def _known(self, norm: str) -> bool:
        return bool(
            norm in self.words.vocabulary
            or self.words.tagged(norm)
            or self.lexicon.lookup(norm, "en")
        )

    def _word_info(self, norm: str) -> Info:
        found = self._info.get(norm)
        if found is None:
            found = word_info(norm, self.words, self.lexicon, self.wordnet)
            _remember(self._info, norm, found)
        return found

    def _modifier(
        self, w: Word, before_noun: bool, colors: frozenset[str] = frozenset()
    ) -> tuple[str, str] | None:
        """(slot, canonical key) for a colour, size or location word; ``colors`` are the
        scene's own colour words, a colour even when the lexicon lacks them ("navy")."""
        lex, words = self.lexicon, self.words
        if before_noun and w.norm in colors and not lex.lookup(w.norm, "en", "colors"):
            return "color", w.norm  # "navy cans"; "the lime ball" when the scene has one
        if w.norm in colors and lex.is_shade(w.norm):
            return "color", w.norm  # "the teal cup" beside a turquoise one: the scene's shade
        kinds = (("colors", "color"), ("sizes", "size"), ("locations", "location"))
        for kind, slot in kinds:
            hits = lex.lookup(w.norm, "en", kind)
            if hits:
                return slot, hits[0].key
        if w.norm in words.location_extra:
            # before the lemma's own place: "nearer" is "nearest" (of two, the one closer to
            # the robot), not "near" (at the front)
            return "location", words.location_extra[w.norm]
        for kind, slot in kinds:
            hits = lex.lookup(w.lemma, "en", kind)
            if hits:
                return slot, hits[0].key
        for form in (w.norm, w.lemma):
            if form in words.size_extra:
                return "size", words.size_extra[form]
        adj = self.wordnet.morphy(w.norm, "a") if w.norm.isascii() else None
        if adj and adj != w.norm:
            hits = lex.lookup(adj, "en", "sizes")
            if hits:
                return "size", hits[0].key
        if w.pos == "ADJ" and before_noun and not lex.lookup(w.lemma, "en", "names"):
            color = self._wordnet_color(w.lemma)  # "maroon apples", not "lemon"
            if color:
                return "color", color
        return None

    def _colour_of(self, vocab: Vocabulary) -> Callable[[Word], str | None]:
        """The colour a word names, where some thing of the scene has that colour."""

        def colour(w: Word) -> str | None:
            mod = self._modifier(w, True, vocab.colors)
            key = mod[1] if mod is not None and mod[0] == "color" else None
            return key if key is not None and key in vocab.colors else None

        return colour

    def _wordnet_color(self, lemma: str) -> str | None:
        wn = self.wordnet
        for key, name in self.words.color_synsets.items():
            root = wn.synset_named(name)
            if root is None:
                continue
            for s in wn.synsets(lemma, "n", limit=3):
                if wn.is_a(s.key, root.key, 3):
                    return key
        return None

    def _word_similarity(self, a: Token, b: Token) -> float:
        if a.pos == "NUM" and b.pos == "NUM":
            return _NUMBER_SIMILARITY
        pa, pb = _WN_POS.get(a.pos), _WN_POS.get(b.pos)
        if pa is None or pa != pb:
            return 0.0
        wn = self.wordnet
        sa = wn.synsets(a.lemma.replace(" ", "_"), pa)
        sb = wn.synsets(b.lemma.replace(" ", "_"), pb)
        if pa in ("a", "r"):
            keys_a = {s.key for s in sa} | {k for s in sa for k in s.similar}
            if keys_a & {s.key for s in sb}:
                return 1.0 if {s.key for s in sa} & {s.key for s in sb} else 0.8
            sa, sb = wn.synsets(a.lemma, "n", limit=3), wn.synsets(b.lemma, "n", limit=3)
        return max((wn.wup(x.key, y.key) for x in sa for y in sb), default=0.0)

    def _unknown(
        self, ws: tuple[Word, ...], used: frozenset[int], vocab: Vocabulary
    ) -> tuple[str, ...]:
        """Content words nothing could interpret (for "I don't understand 'florp'")."""
        out: list[str] = []
        words = self.words
        # the words of a quantity phrase give the number: "a couple of", "half a dozen"
        counted = {
            j
            for m in words.quantities.find(tuple(w.norm for w in ws))
            for j in range(m.start, m.end)
        }
        for i, w in enumerate(ws):
            if i in used or i in counted or w.qualifier:
                continue
            if w.pos not in ("NOUN", "VERB", "ADJ", "X"):
                continue
            if w.norm.isdigit():
                continue
            n = w.norm
            if (
                words.tagged(n)
                or n in words.neutral
                or w.lemma in words.neutral
                or self.lexicon.lookup(n, "en")
                or self.lexicon.lookup(w.lemma, "en")
                or n in words.everything_words
                or n in words.location_extra
                or n in words.size_extra
                or n in words.row_words
                or n in words.ordinals
                or w.lemma in words.measure_nouns  # "a pair of pliers", "two rolls of tape"
            ):
                continue
            if w.pos == "VERB" and self.is_sort_verb(w):
                continue
            if w.pos in ("NOUN", "X"):
                nxt = ws[i + 1] if i + 1 < len(ws) else None
                if nxt is not None and nxt.pos == "NOUN":
                    joint = self._names.resolve(f"{w.lemma} {nxt.lemma}", vocab)
                    if joint.kind in ("name", "category", "platform"):
                        continue  # "production" in "production line"
                    compound = f"{w.lemma}_{nxt.lemma}"
                    if nxt.lemma in vocab.names and self.wordnet.has(compound, "n"):
                        continue  # "soldering" in "soldering iron" beside the scene's iron
                res = self._names.resolve(w.lemma, vocab)
                if res.kind in ("name", "category", "platform"):
                    continue
                if res.kind == "unknown" and self.wordnet.has(w.lemma, "n"):
                    continue  # a real object word, reported as Mention.unknown_name
                if res.kind == "other" and _purpose_at(ws, i, words.purpose_prepositions):
                    continue  # "three tarts for the party": what they are for, no thing
            if w.pos == "ADJ" and self._modifier(w, True):
                continue
            if w.pos == "ADJ" and i > 0 and ws[i - 1].norm in words.open_places:
                continue  # "somewhere sensible", "anywhere safe": where is still open
            if n not in out:
                out.append(n)
        return tuple(out)

    def _unread(
        self, ws: tuple[Word, ...], unknown: tuple[str, ...], parse: Parse, vocab: Vocabulary
    ) -> tuple[str, ...]:
        """The unknown words said before the object's noun as its modifiers ("the florpy
        toothbrush", "the shiny thing", "the wooden one"): the noun is the object's own word, a
        word for any thing, or "one"; a phrase after a preposition of direction (the
        destination) or of place (a landmark) is not the object's."""
        if not unknown:
            return ()
        words = self.words
        # the noun as said, or (its word lost to a place read apart: "the shiny cups on the
        # left") the scene's name it stands for
        said = {parse.obj.word.lower()} if parse.obj.word else set(parse.obj.names)
        other = {parse.dest.word.lower()} if parse.dest.word and parse.dest != parse.obj else set()
        out: list[str] = []
        for i, w in enumerate(ws):
            if w.norm not in unknown or w.norm in out:
                continue
            j = i + 1
            while j < len(ws) and (
                ws[j].norm in unknown
                or (ws[j].pos == "ADJ" and self._modifier(ws[j], True, vocab.colors))
            ):
                j += 1
            if j >= len(ws):
                continue
            head = ws[j]
            forms = {head.norm, head.lemma}
            anything = bool(forms & ({*words.everything_words, "one", "ones"}))
            if not (forms & said or (anything and not forms & other)):
                continue
            k = i - 1
            while k >= 0 and (ws[k].pos in ("DET", "NUM", "ADJ") or ws[k].norm in unknown):
                k -= 1
            if k >= 0 and ws[k].pos == "ADP" and ws[k].norm != "of":
                continue  # "into the florpy one": the destination, "next to the shiny thing"
            out.append(w.norm)
        return tuple(out)


_PLACE_OR_SIZE = frozenset({"locations", "sizes"})
#: the words of a text as the tokenizer cuts them (tokens.py), for mending them in place
_WORD = re.compile(r"\d+(?i:st|nd|rd|th)\b|\d+(?:[.,]\d+)?|[^\W\d_]+(?:'[^\W\d_]+)*")
_SENTENCE_END = re.compile(r"[.!?]")

_SUPERLATIVES = re.compile(
    r"\b(?:biggest|largest|smallest|tiniest|littlest|most (?:big|large|small))\b", re.IGNORECASE
)


def _superlative(parse: Parse, text: str) -> Parse:
    """ "The biggest pear": the size is the one most so (a superlative word with the size)."""
    if parse.obj.size is None or not _SUPERLATIVES.search(text):
        return parse
    return replace(parse, obj=replace(parse.obj, most=True))


def _remember(table: dict[_K, _V], key: _K, value: _V) -> None:
    if len(table) >= _CACHE_LIMIT:
        table.clear()
    table[key] = value


def _purpose_at(ws: tuple[Word, ...], i: int, purpose: frozenset[str]) -> bool:
    """Word ``i`` is the noun of a phrase that says what the request is for ("for the
    party", "for my kids"): a purpose preposition, then only determiners, numbers and
    adjectives before it."""
    k = i - 1
    while k >= 0 and ws[k].pos in ("DET", "NUM", "ADJ", "PRON") and not ws[k].punct:
        k -= 1
    return k >= 0 and ws[k].norm in purpose
