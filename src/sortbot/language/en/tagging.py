"""POS tags, lemmas, global qualifiers and the central word (the paper's Fig. 8, for English).

No trained tagger is available offline, so tags come from closed-class lists (``en.json``),
the concept lexicon (colours, sizes, places, names), WordNet's POS for open-class words and a
few context rules (an imperative verb opens a command; after a determiner comes an adjective
or a noun; "orange" before a noun is a colour, after "an" a fruit).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from sortbot.language.base import Pos, Sentence, Token
from sortbot.language.en.resources import EnglishWords
from sortbot.language.en.tokens import RawToken
from sortbot.language.en.wordnet import WordNet
from sortbot.language.lexicon import Lexicon

WN_TAGS: Mapping[str, Pos] = {"n": "NOUN", "v": "VERB", "a": "ADJ", "r": "ADV"}
_MODIFIER_KINDS = frozenset({"colors", "sizes", "locations"})
_CLOSED_ORDER: tuple[Pos, ...] = ("PRON", "ADP", "CONJ", "PART", "INTJ", "ADV", "DET")
_CLAUSE_OPENERS: frozenset[Pos] = frozenset({"PUNCT", "CONJ", "INTJ"})


@dataclass(frozen=True)
class Info:
    """What is known about one normalised word out of context."""

    closed: frozenset[str]  # closed-class tags from en.json (AUX included)
    lemmas: Mapping[str, str]  # WordNet POS letter -> lemma, for the POS the word has
    kinds: frozenset[str]  # concept kinds from the lexicon ("colors", "names", ...)
    number: int | None
    # the nouns the plural's regular ending gives where WordNet's exceptions say another
    # ("syringes": syrinx, or syringe); the scene's names choose (:func:`_scene_nouns`)
    other_nouns: tuple[str, ...] = ()

    @property
    def nounish(self) -> bool:
        if self.closed and "names" not in self.kinds:
            return False
        return "n" in self.lemmas or "names" in self.kinds or self.number is not None

    @property
    def modifier(self) -> bool:
        # a closed-class word's rare adjective sense ("in" = fashionable) modifies nothing
        return bool(self.kinds & _MODIFIER_KINDS) or ("a" in self.lemmas and not self.closed)


@dataclass(frozen=True)
class Word:
    """A tagged token of the whole utterance (qualifiers and punctuation included)."""

    text: str
    norm: str
    lemma: str
    pos: Pos
    qualifier: bool = False

    @property
    def punct(self) -> bool:
        return self.pos == "PUNCT"

    def token(self) -> Token:
        return Token(self.text, self.lemma, self.pos)


def word_info(norm: str, words: EnglishWords, lexicon: Lexicon, wn: WordNet) -> Info:
    """Out-of-context facts about a word (the caller caches them)."""
    closed = words.tagged(norm)
    number: int | None = None
    if norm.isascii() and norm.isdigit():
        number = int(norm) if len(norm) <= 7 else None
    elif norm in words.numbers:
        number = words.numbers[norm]
    lemmas: dict[str, str] = {}
    if norm.isascii() and norm.replace("'", "").isalpha():
        for p in WN_TAGS:
            base = wn.morphy(norm, p)
            if base:
                lemmas[p] = base
        if lemmas.get("n") == norm:
            # WordNet lists a few plurals as nouns of their own ("eggs", "glasses"); for objects
            # on a table the plural of the base noun is the reading people mean
            singular = _singular(norm, wn)
            if singular:
                lemmas["n"] = singular
        elif not lemmas:
            # a plural morphy's rules do not undo ("chilies": -ies to -i, not -y) whose singular
            # WordNet has ("chili")
            singular = _singular(norm, wn)
            if singular:
                lemmas["n"] = singular
    kinds = {c.kind for c in lexicon.lookup(norm, "en")}
    if (
        not lemmas
        and not closed
        and not kinds
        and len(norm) >= 3
        and norm.isascii()
        and norm.isalpha()
    ):
        # a word WordNet lacks is, on a table of things, a thing's name ("pompom", "yoyo"), and
        # with a plural ending it is that name said in the plural ("pompoms", "yoyos")
        lemmas["n"] = _unlisted_singular(norm, lexicon)
    if norm in words.location_extra:
        kinds.add("locations")
    if norm in words.size_extra:
        kinds.add("sizes")
    noun = lemmas.get("n")
    others: tuple[str, ...] = ()
    if noun and noun != norm:
        kinds |= {c.kind for c in lexicon.lookup(noun, "en") if c.kind in ("names", "categories")}
        others = tuple(b for b in wn.regular_bases(norm, "n") if b not in (noun, norm))
        if norm.endswith("ies") and noun == norm[:-3] + "y" and norm[:-1] not in others:
            others += (norm[:-1],)  # "onesies" of a "onesie" WordNet lacks: the scene decides
    return Info(frozenset(closed), lemmas, frozenset(kinds), number, others)


def _unlisted_singular(norm: str, lexicon: Lexicon) -> str:
    """The singular of a noun WordNet lacks: a listed name's plural is that name, any other
    plural ending is cut (not "-ss", "-us": "floss", "cactus")."""
    if norm.endswith("ies") and len(norm) > 4:
        return norm[:-3] + "y"
    if norm.endswith("es") and lexicon.lookup(norm[:-2], "en"):
        return norm[:-2]
    if norm.endswith("s") and not norm.endswith(("ss", "us")) and len(norm) > 3:
        return norm[:-1]
    return norm


def _singular(norm: str, wn: WordNet) -> str | None:
    candidates = []
    if norm.endswith("ies"):
        candidates.append(norm[:-3] + "y")
    if norm.endswith("es"):
        candidates.append(norm[:-2])
    if norm.endswith("s") and not norm.endswith("ss"):
        candidates.append(norm[:-1])
    return next((c for c in candidates if len(c) > 1 and wn.morphy(c, "n") == c), None)


def tag(
    tokens: tuple[RawToken, ...],
    infos: list[Info],
    words: EnglishWords,
    names: frozenset[str] = frozenset(),
    asides: frozenset[int] = frozenset(),
) -> tuple[Word, ...]:
    """Tag every token; ``infos[i]`` is :func:`word_info` of ``tokens[i].norm``; ``names`` are
    the scene's names (a name that ends a noun phrase is its noun: "the soldering iron in");
    ``asides`` are more words that say nothing about the task (qualifiers)."""
    qualifiers = _named_here(_qualifiers(tokens, words), tokens, infos, names) | asides
    qualifiers |= _about_oneself(tokens, infos, qualifiers, names, words)
    infos = _scene_nouns(_modals(tokens, infos, names), names)
    tags: list[Pos] = []
    prev: tuple[Pos, str] | None = None  # context skips qualifiers: "could you | grab"
    last: int | None = None  # the token ``prev`` was
    # this clause has a noun and no verb yet: "the tomato at the back | goes"
    noun, verb = False, False
    wanting = False  # a verb of wanting in this clause: "I'd like | the cookie put away"
    for i, t in enumerate(tokens):
        subject = noun and not verb
        j = i + 1
        while j < len(tokens) and j in qualifiers:
            j += 1
        nxt = infos[j] if j < len(tokens) and not tokens[j].punct else None
        after = infos[j + 1] if nxt is not None and j + 1 < len(tokens) else None
        if after is not None and tokens[j + 1].punct:
            after = None
        tag_i = _tag(t.norm, infos[i], prev, nxt, words, subject, after)
        if tag_i != "VERB" and _object_opens(infos[i], prev, nxt, names, words):
            # "in green box put red brushes", "into bucket grey move tile blue" (a learner's
            # place first, the articles left out): the clause's verb
            tag_i = "VERB"
        place = last is not None and "locations" in infos[last].kinds
        if (
            tag_i == "NOUN"
            and (wanting or subject)
            and _participle(infos[i], prev, nxt, words, place)
        ):
            # ("yellow cartridge put there", as learners order it: the object, then its verb)
            tag_i = "VERB"
        if tag_i == "VERB" and (
            _name_ends_phrase(t.norm, infos[i], i, tags, names)
            or _bare_name_opens(t.norm, infos[i], prev, nxt, names)
        ):
            tag_i = "NOUN"
        tags.append("PUNCT" if t.punct else tag_i)
        # ("I nearly sat on …", "she always keeps …": an adverb between the subject and
        # its verb leaves the subject the verb's context)
        adverb_after_subject = tags[i] == "ADV" and prev is not None and _subject(prev, words)
        if i not in qualifiers and not adverb_after_subject:
            prev, last = (tags[i], t.norm), i
        if tags[i] in ("PUNCT", "CONJ"):
            noun, verb, wanting = False, False, False
        verb = verb or tags[i] == "VERB"
        wanting = wanting or (tags[i] == "VERB" and infos[i].lemmas.get("v") in words.desire_verbs)
        # ("the one on the right | goes": "one" stands for a noun)
        noun = noun or tags[i] == "NOUN" or (tags[i] == "PRON" and t.norm in ("one", "ones"))
    return tuple(
        Word(t.text, t.norm, _lemma(t.norm, infos[i], tags[i], words), tags[i], i in qualifiers)
        for i, t in enumerate(tokens)
    )


def _subject(prev: tuple[Pos, str], words: EnglishWords) -> bool:
    """The word before is a subject pronoun ("I", "she")."""
    return prev[0] == "PRON" and prev[1] in words.subject_pronouns


def _named_here(
    qualifiers: set[int], tokens: tuple[RawToken, ...], infos: list[Info], names: frozenset[str]
) -> set[int]:
    """A filler word that is the name of things the scene has ("robot" on a toy-repair bench)
    is that name where it ends a phrase the article or a modifier opened ("the big robot",
    "the middle blue robot"); said to the robot elsewhere ("hey robot, …") it is a filler."""
    out = set(qualifiers)
    for k in qualifiers:
        if k == 0 or k - 1 in qualifiers or tokens[k - 1].punct or tokens[k].norm not in names:
            continue
        before = infos[k - 1]
        if "DET" in before.closed or before.modifier or before.number is not None:
            out.discard(k)
    return out


def _scene_nouns(infos: list[Info], names: frozenset[str]) -> list[Info]:
    """A colour word that is the name of things the scene has can name them; a plural whose
    irregular base names nothing here and whose regular one is a thing the scene has is that
    thing: "syringes" beside a syringe are syringes, not syrinxes (WordNet
    lists syrinx -> syringes); "axes" beside an axe, "bases" beside a base. A word WordNet has
    only as a verb or an adjective is, where the scene has a thing of that name, that thing ("the
    swaddle", "the gummy")."""
    out = list(infos)
    for i, info in enumerate(infos):
        if info.lemmas.get("n") in names:
            if info.kinds & {"colors"} and "names" not in info.kinds:
                # "the white cream" on a pharmacy counter: a colour word the scene names
                # things by is a name too, and where it stands decides which (_names_thing)
                out[i] = replace(info, kinds=info.kinds | {"names"})
            continue
        other = next((b for b in info.lemmas.values() if b in names), None)
        if "n" not in info.lemmas and other is not None and not info.closed:
            # a thing's name WordNet knows only as a verb or an adjective ("swaddle",
            # "swaddles", "a gummy"): the scene has one, so here it is that thing's noun
            noun = {**info.lemmas, "n": other}
            out[i] = replace(info, lemmas=noun, kinds=info.kinds | {"names"})
            continue
        named = next((b for b in info.other_nouns if b in names), None)
        if named is not None:
            out[i] = replace(info, lemmas={**info.lemmas, "n": named}, kinds=info.kinds | {"names"})
    return out


def _modals(tokens: tuple[RawToken, ...], infos: list[Info], names: frozenset[str]) -> list[Info]:
    """A modal that is also a thing's name ("can") is the modal right before a verb in its
    base form ("the mushroom on the counter can go in the basket", "the blue net can stay"),
    unless the scene has a thing of that name: then the noun reading stays open ("the can goes
    in the bin"). As the modal it names nothing, so the word before it ends the phrase and is
    its noun ("counter", not an adjective of a "counter can")."""
    out = list(infos)
    for i, info in enumerate(infos[:-1]):
        t, nxt = tokens[i], tokens[i + 1]
        if "AUX" not in info.closed or "names" not in info.kinds or t.norm in names:
            continue
        after = infos[i + 1]
        base = after.lemmas.get("v") == nxt.norm and not after.closed and nxt.norm not in names
        if base or nxt.norm == "be":
            out[i] = replace(info, lemmas={}, kinds=info.kinds - {"names", "categories"})
    return out


def _tag(
    norm: str,
    info: Info,
    prev: tuple[Pos, str] | None,
    nxt: Info | None,
    words: EnglishWords,
    subject: bool = False,
    after: Info | None = None,
) -> Pos:
    ptag = prev[0] if prev else None
    pnorm = prev[1] if prev else ""
    after_modifier = ptag in ("DET", "ADJ", "NUM")
    next_nounish = nxt is not None and (nxt.nounish or nxt.modifier or _norm_of(nxt) == "one")
    if info.number is not None and not norm.isdigit() and norm == "one":
        noun_next = nxt is not None and nxt.nounish and "v" not in nxt.lemmas
        # "the lime one" (a thing of that colour the scene names): after a noun, too
        after_noun = ptag == "NOUN" and not noun_next and (nxt is None or nxt.number is None)
        return (
            "PRON" if ptag == "ADJ" or (ptag in ("DET",) and not noun_next) or after_noun else "NUM"
        )
    if info.number is not None:
        return "NUM"
    if norm in words.ordinals and (
        ptag == "DET"
        or ((ptag is None or ptag in _CLAUSE_OPENERS or ptag == "VERB") and next_nounish)
    ):
        # "the last orange": an ordinal after the article, then the noun; "second peg from the
        # left, in the bucket", "put second rose from left in the box": a terse ordinal opening
        # the phrase (or right after the verb, the article left out), then the noun
        return "ADJ"
    closed = info.closed
    kinds = info.kinds
    alone = ptag is None and nxt is None
    if kinds & _MODIFIER_KINDS and closed and (ptag == "DET" or next_nounish or alone):
        closed = frozenset()  # "the near basket", "the back one"
    if closed:
        if "AUX" in closed:
            ends_phrase = nxt is None or bool(nxt.closed & {"ADP", "CONJ", "DET"})
            named = "names" in info.kinds
            if named and (after_modifier or (ptag == "NOUN" and ends_phrase)):
                return "NOUN"  # "the can", "the trash can"
            return "VERB"
        if norm == "to":
            # ("put to left basket": a place word after "to" is no infinitive's verb)
            infinitive = nxt is not None and "v" in nxt.lemmas and not nxt.closed
            place = nxt is not None and "locations" in nxt.kinds
            return "PART" if infinitive and not place else "ADP"
        if norm == "like" and (ptag == "VERB" or pnorm in words.subject_pronouns):
            return "VERB"
        if "DET" in closed and (next_nounish or norm in ("a", "an", "the")):
            return "DET"
        for t in _CLOSED_ORDER:
            if t in closed:
                return t
    if kinds & _MODIFIER_KINDS:
        if "names" in kinds and _names_thing(ptag, after_modifier, next_nounish, nxt, after, words):
            return "NOUN"
        after_be = ptag == "VERB" and pnorm in ("is", "are", "be", "have", "has")
        if "locations" in kinds and after_be and norm not in words.location_extra:
            return "VERB"  # "what is left", "that one is right" (not "that's farther away")
        if "locations" in kinds and ptag == "DET" and not next_nounish:
            return "NOUN"  # "on the left"
        if "locations" in kinds and ptag == "DET" and _points_back(nxt, after, words):
            return "NOUN"  # "the yellow tag on the left put it …": no "left put" to modify
        return "ADJ"
    if ("names" in kinds or "categories" in kinds) and not _verb_opening(info, ptag, nxt):
        return "NOUN"
    participle = norm.endswith("ing") and "v" in info.lemmas
    if participle and ptag == "NUM" and (nxt is None or nxt.closed & {"ADP", "ADV", "DET"}):
        return "VERB"  # "the three lying on the table": a count, then where they lie
    ranked = _rank_next(nxt, after, words)
    return _open_tag(info, ptag, pnorm, nxt, after_modifier, words, subject, norm, ranked)


def _participle(
    info: Info,
    prev: tuple[Pos, str] | None,
    nxt: Info | None,
    words: EnglishWords,
    prev_place: bool = False,
) -> bool:
    """ "(I'd like) the cookie put away", "(I want) the mug set down": a put verb right after
    the object of a verb of wanting, ending the clause or followed by a particle or adverb,
    is that object's participle; so is one after the object's place ("the jar at the back
    put away": the place word before it is no adjective of a noun "put")."""
    if prev is None or info.kinds & {"names", "categories"}:
        return False
    place = prev[0] == "ADJ" and prev_place
    if prev[0] not in ("NOUN", "PRON") and not place:
        return False
    if info.lemmas.get("v") not in words.put_verbs:
        return False
    if nxt is None or nxt.closed & {"ADV", "ADP", "DET"}:
        return True
    return "r" in nxt.lemmas and not nxt.kinds & {"names", "categories"}  # "… set aside"


def _name_ends_phrase(
    norm: str, info: Info, i: int, tags: list[Pos], names: frozenset[str]
) -> bool:
    """A scene's name right after the noun of a phrase the article opened ("the soldering
    iron in the tray"): a compound's head, not the clause's verb ("the apples go in")."""
    noun = info.lemmas.get("n")
    if not names or (norm not in names and noun not in names) or i < 2:
        return False
    if tags[i - 1] != "NOUN":
        return False
    j = i - 2
    while j >= 0 and tags[j] in ("ADJ", "NOUN"):
        j -= 1
    return j >= 0 and tags[j] == "DET"


def _bare_name_opens(
    norm: str, info: Info, prev: tuple[Pos, str] | None, nxt: Info | None, names: frozenset[str]
) -> bool:
    """A scene's name that is also a verb, opening a clause with nothing it could act on
    after it ("Stick into the basket.", "Pack, basket", "can on the left into the box"): a
    terse command's object, not the verb ("stick it in the basket" keeps the verb)."""
    noun = info.lemmas.get("n")
    if not names or (norm not in names and noun not in names):
        return False
    if prev is not None and prev[0] not in ("PUNCT", "CONJ"):
        return False
    return nxt is None or "ADP" in nxt.closed


def _names_thing(
    ptag: Pos | None,
    after_modifier: bool,
    next_nounish: bool,
    nxt: Info | None,
    after: Info | None,
    words: EnglishWords,
) -> bool:
    """Whether a word that is both a thing's name and a modifier (a colour) names the thing
    here: "an orange", "the orange goes in the basket", "the lime put …"; "the lime furthest to
    the right", "the orange nearest the box"; "lime into the left bucket" (a terse command)."""
    if after_modifier and (not next_nounish or _placing(nxt, words) or _place_after(nxt, after)):
        return True
    opens = ptag is None or ptag in _CLAUSE_OPENERS
    return opens and nxt is not None and "ADP" in nxt.closed


def _placing(info: Info | None, words: EnglishWords) -> bool:
    """A verb of putting or going that is no thing's name ("put", "moved", "goes"): after a
    word that is both a fruit and a colour it is the verb, and the word the fruit."""
    if info is None or info.kinds & {"names", "categories"}:
        return False
    verb = info.lemmas.get("v")
    return verb is not None and (verb in words.put_verbs or verb in words.placing_verbs)


def _place_after(nxt: Info | None, after: Info | None) -> bool:
    """A place word that relates to something said next ("furthest to …", "nearest the …",
    "closest", ending the phrase): what comes before it is the noun it describes."""
    if nxt is None or "locations" not in nxt.kinds or nxt.kinds & {"colors", "names"}:
        return False
    return after is None or bool(after.closed & {"ADP", "DET", "PART"})


def _points_back(verb: Info | None, nxt: Info | None, words: EnglishWords) -> bool:
    """``verb`` is a sorting or putting verb and a pronoun follows it ("put it", "move them"):
    a command whose object is the phrase said before it."""
    if verb is None or nxt is None or "PRON" not in nxt.closed:
        return False
    going = verb.lemmas.get("v")
    return going is not None and (going in words.sort_verbs or going in words.put_verbs)


def _verb_opening(info: Info, ptag: Pos | None, nxt: Info | None) -> bool:
    """A thing's name that is also a verb opens its clause right before an article or
    another determiner: the command's verb ("scrap the blue one", "tape the box"), no
    thing ("the pink scrap", "scrap in the box")."""
    clause_start = ptag is None or ptag in _CLAUSE_OPENERS
    return clause_start and "v" in info.lemmas and nxt is not None and "DET" in nxt.closed


def _rank_next(nxt: Info | None, after: Info | None, words: EnglishWords) -> bool:
    """An ordinal comes next and counts from a side ("second from the left", "third to
    last"): it ranks the phrase before it, and modifies no noun."""
    if nxt is None or after is None or _norm_of(nxt) not in words.ordinals:
        return False
    return bool(after.closed & {"ADP", "PART"})


def _doing_named(
    info: Info, norm: str, ptag: Pos | None, nxt: Info | None, words: EnglishWords
) -> bool:
    """A putting verb's ``-ing`` form after a preposition, its object next: "how about putting
    the green stove in …" names the doing (no noun "putting", as in a putting green)."""
    verb = info.lemmas.get("v")
    if not norm.endswith("ing") or verb is None or ptag != "ADP" or nxt is None:
        return False
    return (verb in words.sort_verbs or verb in words.put_verbs) and bool(
        nxt.closed & {"DET", "PRON"}
    )


def _object_opens(
    verb: Info,
    prev: tuple[Pos, str] | None,
    nxt: Info | None,
    names: frozenset[str],
    words: EnglishWords,
) -> bool:
    """``verb`` is a listed sorting verb (no thing's name) right after a noun or the
    adjective said after one, and what follows opens an object phrase with no article: a
    colour, size or place, a count, or a thing's name ("put red brushes", "move two tiles",
    "move tile blue")."""
    going = verb.lemmas.get("v")
    if going not in words.sort_verbs or verb.kinds & {"names", "categories"}:
        return False
    if prev is None or prev[0] not in ("NOUN", "ADJ") or nxt is None or nxt.closed:
        return False
    named = nxt.lemmas.get("n") in names or bool(nxt.kinds & {"names"})
    return named or bool(nxt.kinds & _MODIFIER_KINDS) or nxt.number is not None


def _norm_of(info: Info) -> str:
    return info.lemmas.get("n", "")


def _open_tag(
    info: Info,
    ptag: Pos | None,
    pnorm: str,
    nxt: Info | None,
    after_modifier: bool,
    words: EnglishWords,
    subject: bool = False,
    norm: str = "",
    ranked: bool = False,
) -> Pos:
    have = info.lemmas
    going = have.get("v")
    if going in words.placing_verbs and going != norm and nxt is not None and "ADP" in nxt.closed:
        return "VERB"  # "whatever is at the back goes in the box": no noun "goes"
    if (
        going in words.placing_verbs
        and ptag in ("NOUN", "PRON")
        and (nxt is None or not nxt.nounish)
    ):
        # "where does the red cup go?", "where should it go": the clause's verb; so too before a
        # word that names nothing ("might the brown biscuit go somewhere?", "… go away")
        return "VERB"
    if not have:
        if after_modifier or ptag in ("ADP", "VERB"):
            return "NOUN"
        return "X"
    if len(have) == 1:
        return WN_TAGS[next(iter(have))]
    if after_modifier:
        if "n" in have and norm in words.row_words:
            return "NOUN"  # "in the front row in the tray": the row's noun, no verb "row"
        if "n" in have and _placing(nxt, words):
            return "NOUN"  # "the salmon goes on the tray": the thing, not its colour
        if "a" in have and nxt is not None and nxt.nounish and not ranked:
            return "ADJ"  # (not "the pedal second from the left": the rank after the noun)
        verb_next = nxt is not None and bool(nxt.closed & {"ADP", "DET"})
        if "v" in have and subject and ptag != "DET" and verb_next:
            return "VERB"  # "the red tomato at the back goes into the bucket"
        return "NOUN" if "n" in have else WN_TAGS[next(iter(have))]
    if "v" in have and ptag in ("NOUN", "PRON") and nxt is not None and nxt.closed & {"ADP", "DET"}:
        return "VERB"  # "the apples go into ...", "the pear goes on the tray"
    if ptag == "NOUN" and _points_back(info, nxt, words):
        # "the red pruner put it in the back tray" (dictated, no comma): a phrase said first
        # and a sorting verb whose object points back at it; no compound noun "pruner put"
        return "VERB"
    verbal_context = (
        ptag == "PART"
        or pnorm in words.subject_pronouns
        or (ptag == "VERB" and pnorm in words.pos.get("AUX", frozenset()))
        or _doing_named(info, norm, ptag, nxt, words)
    )
    # after an auxiliary a verb is bare or a participle, never its "-s" form: "could I have
    # brooches put in the basket" has the noun's plural, no verb "brooch"
    s_form = "n" in have and norm.endswith("s") and norm != have.get("v")
    after_aux = ptag == "VERB" and pnorm in words.pos.get("AUX", frozenset())
    if "v" in have and verbal_context and not (after_aux and s_form):
        return "VERB"
    clause_start = ptag is None or ptag in _CLAUSE_OPENERS
    if "v" in have and ptag == "ADV" and have["v"] in words.sort_verbs:
        return "VERB"  # "never put …", "now move …", "then take …"
    if "v" in have and clause_start:
        # Commands open with their verb: a listed sorting verb always, any other verb when an
        # object phrase follows ("paint the apple"), not "fruit in the basket".
        if have["v"] in words.sort_verbs and not (nxt is not None and "AUX" in nxt.closed):
            return "VERB"
        if (
            nxt is not None
            and (nxt.closed & {"DET", "PRON"} or nxt.number is not None or nxt.modifier)
            and not nxt.closed & {"AUX", "ADP"}
        ):
            return "VERB"
    for letter in ("n", "v", "a", "r"):
        if letter in have:
            return WN_TAGS[letter]
    return "X"  # pragma: no cover - have is non-empty


def _lemma(norm: str, info: Info, pos: Pos, words: EnglishWords) -> str:
    if pos == "NUM" and info.number is not None:
        return str(info.number)
    if norm in words.lemmas:
        return words.lemmas[norm]
    letter = {"NOUN": "n", "VERB": "v", "ADJ": "a", "ADV": "r"}.get(pos)
    if letter and letter in info.lemmas:
        return info.lemmas[letter]
    return norm


def _qualifiers(tokens: tuple[RawToken, ...], words: EnglishWords) -> set[int]:
    """Indices of global qualifiers: fillers and politeness anywhere, openers at clause start."""
    norms = tuple(t.norm for t in tokens)
    out: set[int] = set()
    for m in words.qualifiers_anywhere.find(norms):
        if m.end - m.start > 1 and m.start > 0 and "DET" in words.tagged(norms[m.start - 1]):
            continue  # "second from the right away": after "the", "right" is the side
        out.update(range(m.start, m.end))
    out.update(k for k, n in enumerate(norms) if _drawn_out_filler(n, words))
    i = 0
    clause_start = True
    while i < len(norms):
        if tokens[i].punct:
            clause_start = True
            i += 1
            continue
        if clause_start:
            lead = words.qualifiers_lead.at(norms, i)
            if lead is not None:
                out.update(range(lead.start, lead.end))
                i = lead.end
                continue
            if i in out:
                i += 1
                continue
        clause_start = False
        i += 1
    for k in range(len(norms) - 1):
        # "the one right in the middle", "dead at the back": emphasis, not the right side
        before = norms[k - 1] if k > 0 else ""
        if (
            norms[k] in words.intensifiers
            and norms[k + 1] in words.intensified
            and "DET" not in words.tagged(before)
            and "ADP" not in words.tagged(before)
        ):
            out.add(k)
    out |= _asides(tokens, norms, out, words)
    return out


def _drawn_out_filler(norm: str, words: EnglishWords) -> bool:
    """A hesitation with its sounds drawn out ("ehh", "ummmm", "errr"): one of the fillers
    once its repeated letters are said once.

    >>> from sortbot.language.en.resources import load_words
    >>> _drawn_out_filler("ehhh", load_words()), _drawn_out_filler("off", load_words())
    (True, False)
    """
    short = "".join(c for k, c in enumerate(norm) if k == 0 or norm[k - 1] != c)
    if short == norm or not short.isalpha():
        return False
    found = words.qualifiers_anywhere.at((short,), 0)
    return found is not None and found.end == 1


def _clauses(tokens: tuple[RawToken, ...], out: set[int]) -> list[list[int]]:
    """The token indices of each clause between pauses, those in ``out`` (qualifiers) left out."""
    clauses: list[list[int]] = [[]]
    for i, t in enumerate(tokens):
        if t.punct:
            clauses.append([])
        elif i not in out:
            clauses[-1].append(i)
    return clauses


def _asides(
    tokens: tuple[RawToken, ...], norms: tuple[str, ...], out: set[int], words: EnglishWords
) -> set[int]:
    """The words of whole clauses that are asides ("oh, what is it", "where was i", "..., would
    you."): between pauses or the utterance's edges, qualifiers inside skipped, and only when
    the utterance says something else too (a lone "what is it?" is a question)."""
    clauses = _clauses(tokens, out)
    found = [c for c in clauses if c and tuple(norms[k] for k in c) in words.qualifiers_aside]
    said = sum(len(c) for c in clauses)
    if not found or sum(len(c) for c in found) >= said:
        return set()
    return {k for c in found for k in c}


#: what a word about the scene says: a thing, a colour, a size or a place
SCENE_KINDS = frozenset({"names", "categories", "colors", "sizes", "locations"})


def _about_oneself(
    tokens: tuple[RawToken, ...],
    infos: list[Info],
    out: set[int],
    names: frozenset[str],
    words: EnglishWords,
) -> set[int]:
    """ "The yellow tray, sorry, my eyes aren't what they were": a clause of its own (between
    pauses, before or after another one) whose subject is the speaker's ("my eyes", "my memory") and
    whose verb is "be", saying nothing the scene knows (no thing, colour, size, place or
    number), is a remark about oneself, not a part of the request; its "not" denies nothing
    asked. ("my favourite is the red one" names a colour and stays.)"""
    found: set[int] = set()
    clauses = [c for c in _clauses(tokens, out) if c]
    for c in clauses if len(clauses) > 1 else ():
        norms = [tokens[k].norm for k in c]
        own = norms[0] in words.speaker_possessives
        # the speaker's own part named by a place word is no place ("my back isn't what it
        # was"): only the words after it may say something of the scene
        said = c[2:] if own and len(c) > 1 and infos[c[1]].kinds == {"locations"} else c
        scene = any(
            infos[k].kinds & SCENE_KINDS or infos[k].number is not None or tokens[k].norm in names
            for k in said
        )
        be = any(n in words.be_forms for n in norms[2:])
        if own and len(norms) > 2 and be and not scene:
            found.update(c)
    return found


def sentence(text: str, tagged: tuple[Word, ...], interrogative_at: int | None) -> Sentence:
    """The Fig. 8 sentence: qualifiers and punctuation dropped, central word marked.

    The central word is the interrogative's head for questions (the noun it asks about, or
    the question word itself), else the main verb, else the head noun.
    """
    kept = [w for i, w in enumerate(tagged) if not w.qualifier and not w.punct]
    index_of = {id(w): j for j, w in enumerate(kept)}
    tokens = tuple(w.token() for w in kept)
    central = -1
    if interrogative_at is not None and id(tagged[interrogative_at]) in index_of:
        central = _question_head(kept, index_of[id(tagged[interrogative_at])])
    if central < 0:
        central = next((j for j, w in enumerate(kept) if w.pos == "VERB" and not _aux(w)), -1)
    if central < 0:
        central = _head_noun(kept)
    if central < 0:
        central = next((j for j, w in enumerate(kept) if w.pos in ("ADJ", "NUM", "X")), -1)
    return Sentence(text, tokens, central)


def _aux(w: Word) -> bool:
    return w.lemma in ("be", "do", "have", "can", "will", "shall", "may", "must", "let")


def _question_head(kept: list[Word], j: int) -> int:
    """The noun a question word asks about ("how many *apples*"), else the word itself."""
    k = j + 1
    while (k < len(kept) and kept[k].pos in ("ADJ", "DET", "NUM", "ADV")) or (
        k < len(kept) and kept[k].norm == "many"
    ):
        k += 1
    if k < len(kept) and kept[k].pos == "NOUN":
        while k + 1 < len(kept) and kept[k + 1].pos == "NOUN":
            k += 1
        return k
    return j


def _head_noun(kept: list[Word]) -> int:
    for j, w in enumerate(kept):
        if w.pos == "NOUN":
            while j + 1 < len(kept) and kept[j + 1].pos == "NOUN":
                j += 1
            return j
    return -1
