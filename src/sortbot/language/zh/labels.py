"""Token labelling: what role each word plays in an utterance (the first half of ``parse``).

Multi-word expressions (``哪个都行``, ``我说的是``, ``告诉我``, ``在哪``) are matched over the
tokens whatever jieba made of them, before single words; then each remaining word gets one
label. Negated stretches (``不是三个``, ``别放左边``) are marked so that slot filling skips them.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass, replace
from enum import Enum

from sortbot.language.base import Interrogative, Token
from sortbot.language.zh.cilin import Cilin
from sortbot.language.zh.numerals import Reading, read_quantity
from sortbot.language.zh.wordlists import WordLists

#: Longest expression matched, in tokens.
MAX_SPAN = 5
#: Verb endings that keep a sorting verb's meaning (拿起来, 拿走) or add a destination (放到).
#: 掉 is "away" (丢掉, 扔掉: throw away, put somewhere else).
_VERB_ENDINGS = ("起来", "起", "走", "出来", "出", "上", "下", "好", "过来", "一下", "掉")


class L(Enum):
    """Labels."""

    PUNCT = "punct"
    QUAL = "qual"  # politeness, fillers
    ANY = "any"  # any choice
    CORR = "corr"  # correction marker
    ASK = "ask"  # asking cue (想知道, 告诉我)
    Q = "q"  # interrogative
    NEG = "neg"  # negator opening a negated stretch
    NO = "no"  # a no-word (不对, 错了)
    PICK = "pick"  # sorting verb: take (拿, 抓, 要)
    PUT = "put"  # sorting verb: place (放, 装, 移)
    BA = "ba"  # 把 / 将: the object comes next
    TO = "to"  # destination marker (到, 进, 入)
    POST = "post"  # postposition (里, 上, 中)
    DE = "de"  # 的
    DEG = "deg"  # degree (一点, 最, 比较)
    DEM = "dem"  # demonstrative (那个, 这)
    NUM = "num"  # numeral (三个, 两)
    ALL = "all"  # all (都, 全部)
    MW = "mw"  # a lone measure word
    WORD = "word"  # attribute or noun: resolved later
    EXIST = "exist"  # 有
    FUNC = "func"  # function word without slot meaning
    OTHER = "other"  # anything else (other verbs, unknown words)


@dataclass(frozen=True)
class Label:
    label: L
    negated: bool = False
    question: Interrogative | None = None
    quantity: Reading | None = None
    dest: bool = False  # a sorting verb with a destination ending (放到)


def _matches(texts: Sequence[str], start: int, phrases: Collection[str]) -> int:
    """Length in tokens of the longest phrase starting at ``start`` (0: none)."""
    joined = ""
    best = 0
    for length in range(1, min(MAX_SPAN, len(texts) - start) + 1):
        joined += texts[start + length - 1]
        if joined in phrases:
            best = length
    return best


def _sort_verb(word: str, pos: str, lists: WordLists, cilin: Cilin) -> tuple[L, bool] | None:
    """``(PICK|PUT, has destination ending)`` for a sorting verb, else ``None``."""
    if word in lists.put_verbs:
        return L.PUT, False
    if word in lists.pick_verbs:
        return L.PICK, False
    for end in sorted(lists.dest_markers | set(_VERB_ENDINGS), key=len, reverse=True):
        stem = word[: -len(end)]
        if word.endswith(end) and stem:
            found = _sort_verb(stem, pos, lists, cilin)
            if found:
                return found[0], found[1] or end in lists.dest_markers
            if end in lists.dest_markers and _hand_action(stem, cilin):
                return L.PUT, True  # 挂到, 塞进, 摆在: a hand moving a thing to a place
    if pos == "VERB":
        for code in cilin.senses(word):
            for senses, label in ((lists.put_senses, L.PUT), (lists.pick_senses, L.PICK)):
                for sense in senses:  # Cilin synonyms of the seed senses
                    if cilin.code_similarity(code, sense + "=") >= lists.sense_threshold:
                        return label, False
    return None


#: Cilin's class of actions of the hand (挂 hang, 塞 stuff, 摆 set out, 搬 carry): with a
#: destination ending (挂到, 塞进) one puts a thing somewhere. Seeing, walking or finding
#: (看到, 走到, 找到) are other classes.
_HAND_ACTIONS = "Fa"


def _hand_action(verb: str, cilin: Cilin) -> bool:
    return len(verb) == 1 and any(code.startswith(_HAND_ACTIONS) for code in cilin.senses(verb))


def label_tokens(tokens: Sequence[Token], lists: WordLists, cilin: Cilin) -> list[Label]:
    """One :class:`Label` per token."""
    texts = [t.lemma for t in tokens]
    n = len(texts)
    labels: list[Label | None] = [None] * n
    for i, t in enumerate(tokens):
        if t.pos == "PUNCT":
            labels[i] = Label(L.PUNCT)

    def spans(phrases: Collection[str], label: Label, single: bool = True) -> None:
        i = 0
        while i < n:
            length = _matches(texts, i, phrases) if labels[i] is None else 0
            if length and (single or length > 1) and all(x is None for x in labels[i : i + length]):
                labels[i : i + length] = [label] * length
                i += length
            else:
                i += 1

    spans(lists.any_choice, Label(L.ANY))
    spans(lists.corrections, Label(L.CORR))
    spans(lists.asked_again, Label(L.FUNC))  # 咋又问哩: a complaint, before 问 is an ask cue
    spans(lists.ask_cues, Label(L.ASK))
    spans({w for w in lists.pick_verbs if len(w) > 1}, Label(L.PICK), single=False)
    for kind in ("where", "how_many", "what"):  # 什么地方 is where, not what
        words = {w for w, k in lists.interrogatives.items() if k == kind}
        spans(words, Label(L.Q, question=kind), single=False)
    spans(lists.qualifiers - lists.yes - lists.demonstratives, Label(L.QUAL))

    for i, t in enumerate(tokens):
        if labels[i] is None:
            labels[i] = _token_label(t, lists, cilin)
    _all_said_where(labels, texts)
    for i in range(1, n):
        before, after = labels[i - 1], labels[i + 1] if i + 1 < n else None
        measure = texts[i] in lists.ba or texts[i] in lists.noun_measures
        if not (measure and before is not None and before.label is L.DEM):
            continue
        if before.quantity is not None:
            continue
        if after is not None and after.label is L.WORD:
            labels[i] = Label(L.MW)  # 那把叉子, 这盒牛奶: a measure word, not 把 / a box
        elif texts[i] in lists.noun_measures and _ends_phrase(after) and not _placed(labels, i):
            labels[i] = Label(L.MW)  # 左边那盒。: "that one", its noun left out, not a box
    _opening_vessels(labels, texts, lists)
    _few_and_modals(labels, tokens, lists, cilin)
    for i in range(n - 1):
        after = labels[i + 1]
        counted = after is not None and (
            after.label is L.NUM or (after.label is L.Q and after.question == "how_many")
        )
        if texts[i] in lists.counted_pick_verbs and counted:
            labels[i] = Label(L.PICK)  # 来几个茄子, 来两个: "give me", not "come"
    for i in range(1, n):
        before, after = labels[i - 1], labels[i + 1] if i + 1 < n else None
        verb = before is not None and before.label in (L.PICK, L.PUT)
        if texts[i] in _SOFTENERS and verb and labels[i] is not None and _ends_phrase(after):
            labels[i] = Label(L.QUAL)  # 收拾下, 安排下: 收拾一下, no place "below"
    _verdicts(labels, texts, lists)
    final = _free_choice([lab or Label(L.OTHER) for lab in labels], texts, lists)
    final = _universal_questions(final, texts, lists)
    final = _habits_told(final, texts, lists)
    final = _kept_parts(_rejected_parts(final, texts, lists), texts, lists)
    return _mark_negation(_wondered(_either_or(final, texts), texts, lists), texts, lists)


#: The negators of an A-not-A question (会不会, 有没有).
_A_NOT_A = "不没"


def _either_or(labels: list[Label], texts: Sequence[str]) -> list[Label]:
    """会不会太麻烦你…, 方不方便…, 要不要放…: a verb or adjective said, negated and said again
    asks whether, however jieba cuts it (会 | 不 | 会, 要 | 不要, 方不 | 方便); its negator
    negates nothing after it. A question word of its own (有没有) stays one, and a negator
    said again is no A-not-A (不不不，不是这个)."""
    out = list(labels)
    joined = "".join(texts)
    owner = [i for i, t in enumerate(texts) for _ in t]  # the token of each character
    for c in range(1, len(joined) - 1):
        if joined[c] not in _A_NOT_A or joined[c - 1] != joined[c + 1] or joined[c - 1] in _A_NOT_A:
            continue
        k = owner[c]
        if out[k].label is not L.Q and out[k].question is None:
            out[k] = Label(L.QUAL)
    return out


#: Punctuation that ends a sentence: what a wondering word frames runs to it, past commas.
_SENTENCE_ENDS = frozenset("。？！?!；;")


def _wondered(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """不知道桌上有几个茶杯咧？, 不知道能不能帮我拿…: a wondering word before a sentence that
    asks (a question word, an A-not-A such as 能不能, a closing 吗) is its polite frame, "I
    wonder", no negation of what it asks; alone (不知道。) it stays a no."""
    out = list(labels)
    i = 0
    while i < len(texts):
        length = _matches(texts, i, lists.wondering)
        if not length:
            i += 1
            continue
        end = next(
            (k for k in range(i + length, len(texts)) if texts[k] in _SENTENCE_ENDS), len(texts)
        )
        if any(_asks(labels[k], texts[k], lists) for k in range(i + length, end)):
            out[i : i + length] = [Label(L.QUAL)] * length
        i += length
    return out


def _asks(label: Label, text: str, lists: WordLists) -> bool:
    """A word that makes its sentence a question: a question word, a question particle, or a
    verb said as A-not-A (能不能, 有没有, 可不可以)."""
    if label.label is L.Q or label.question is not None or text in lists.question_particles:
        return True
    for neg in "不没":
        head, _, rest = text.partition(neg)
        if head and rest.startswith(head):
            return True
    return False


def _universal_questions(
    labels: list[Label], texts: Sequence[str], lists: WordLists
) -> list[Label]:
    """什么也别问, 哪个都不要: a question word with 也 or 都 and a negator after it is "any at
    all", under the negation; it asks nothing."""
    out = list(labels)
    for i in range(len(texts) - 2):
        said = labels[i].label is L.Q and texts[i + 1] in lists.wh_universal
        if said and (texts[i + 2] in lists.negators or labels[i + 2].label in (L.NEG, L.NO)):
            out[i] = Label(L.FUNC)
    return out


def _all_said_where(labels: list[Label | None], texts: Sequence[str]) -> None:
    """梨都在前排: 都 before 在/是 says where or what they all are, not "all of them"; before 在
    and a where-word (粉饼都在什么地方？) it asks where each of them is: all of them."""
    n = len(texts)
    for i in range(n - 1):
        lab = labels[i]
        if lab is None or lab.label is not L.ALL or texts[i + 1] not in _SAYING_WHERE:
            continue
        asked = labels[i + 2] if i + 2 < n else None
        if asked is None or asked.label is not L.Q or asked.question != "where":
            labels[i] = Label(L.FUNC)


def _few_and_modals(
    labels: list[Label | None], tokens: Sequence[Token], lists: WordLists, cilin: Cilin
) -> None:
    """这几个, 那几个 point at "these few" and ask nothing; 要 (想要…) before a verb of some
    other doing is "going to" (我要写电话号码, 小朋友要画画), no thing asked for."""
    for i in range(1, len(tokens)):
        before, lab = labels[i - 1], labels[i]
        few = lab is not None and lab.label is L.Q and lab.question == "how_many"
        pointed = before is not None and before.label is L.DEM
        if few and pointed and tokens[i].lemma.startswith("几"):
            labels[i] = Label(L.FUNC)
    for i in range(len(tokens) - 1):
        lab, after = labels[i], labels[i + 1]
        modal = lab is not None and lab.label is L.PICK and tokens[i].lemma in lists.modal_verbs
        other = after is not None and after.label in (L.WORD, L.FUNC)
        if modal and other and _doing(tokens[i + 1], cilin):
            labels[i] = Label(L.FUNC)


def _verdicts(labels: list[Label | None], texts: Sequence[str], lists: WordLists) -> None:
    """拿错了, 放错, 放对了: a sorting verb judged wrong or right is no request to sort; the
    wrong one says no (what was done is to change), the right one says nothing new."""
    for i, text in enumerate(texts):
        lab = labels[i]
        if lab is None or lab.label not in (L.PICK, L.PUT, L.OTHER, L.WORD):
            continue
        judged = [(text[: -len(w)], w) for w in (*lists.misdone, *lists.well_done)]
        glued = [(v, w) for v, w in judged if text.endswith(w) and v and _is_sort_verb(v, lists)]
        if glued:  # 放错, 搞对: one token
            labels[i] = Label(L.NO) if glued[0][1] in lists.misdone else Label(L.FUNC)
        elif lab.label in (L.PICK, L.PUT) and i + 1 < len(texts):
            after = texts[i + 1]
            if after in lists.misdone or after in lists.well_done:
                labels[i] = Label(L.FUNC)
                labels[i + 1] = Label(L.NO) if after in lists.misdone else Label(L.FUNC)


#: What a noun phrase said as the topic of a verdict is made of (花瓶, 红的那个, 左边那个盒子).
_TOPIC = frozenset({L.WORD, L.DE, L.DEM, L.MW, L.NUM, L.DEG, L.POST, L.ALL})


def _rejected_parts(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """花瓶不行, 红的不要, 左边那个不对: a noun phrase said first and then judged with a no-word
    (a negator that is one, 不要, only where it closes its clause) is what the user rules out;
    its words are negated as those after 不要 are (不要红的), not a new thing or place asked
    for. So is one said with 都 and then a placing or using verb that closes the clause
    (俩托盘都别用, 哪个篮子都别搁: neither, none of them). 红的没有 says what there is not,
    and stays as it is."""
    out = list(labels)
    for i, lab in enumerate(labels):
        if lab.negated or lab.label not in (L.NO, L.NEG) or texts[i] not in lists.no:
            continue
        after = [k for k in range(i + 1, len(labels)) if labels[k].label is not L.QUAL]
        closes = not after or labels[after[0]].label is L.PUNCT or texts[after[0]] == "了"
        start = i
        while start > 0 and labels[start - 1].label in (*_TOPIC, L.ANY, L.QUAL):
            start -= 1
        topic = range(start, i)
        every = any(labels[k].label is L.ALL for k in topic)
        if every and after and labels[after[0]].label in (L.PUT, L.FUNC):
            rest = after[1:]
            closes = not rest or labels[rest[0]].label is L.PUNCT or texts[rest[0]] == "了"
        if lab.label is L.NEG and not closes:
            continue  # 不要红的: the negator governs what follows it
        if any(labels[k].label is L.WORD for k in topic):
            for k in topic:
                if labels[k].label is not L.QUAL:
                    out[k] = replace(out[k], negated=True)
    return out


def _kept_parts(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """盒子没错，要黄色那把 / 盒子放对了: a clause that names a part of the proposal and ends by
    saying it is right keeps that part as it was; its words name nothing new (they are no
    destination said again, to be asked about when two boxes fit). Said right only instead
    (放进碗里面才对, 蓝的才是对的), what it names is the correction, read as said."""
    out = list(labels)
    start = 0
    for end in [*(i for i, lab in enumerate(labels) if lab.label is L.PUNCT), len(labels)]:
        said = [i for i in range(start, end) if labels[i].label not in (L.QUAL, L.FUNC)]
        words = [i for i in said if labels[i].label is L.WORD]
        closing = [i for i in range(start, end) if labels[i].label is not L.QUAL]
        last = closing[-1] if closing else None
        if last is not None and texts[last] in ("了", "的") and len(closing) > 1:
            last = closing[-2]  # 放对了, 是对的
        right = last is not None and (
            texts[last] in lists.part_right
            or any(texts[last].endswith(w) for w in lists.well_done if len(texts[last]) > len(w))
        )
        instead = [k for k in closing[-4:] if k != last and texts[k] in lists.right_instead]
        if right and instead:
            for k in range(instead[0], end):  # (才是对的: the verdict, no thing called 是对的)
                out[k] = Label(L.FUNC)
        elif right and words and not any(labels[i].negated for i in range(start, end)):
            for i in range(start, end):
                out[i] = Label(L.FUNC)
        start = end + 1
    return out


def _is_sort_verb(word: str, lists: WordLists) -> bool:
    return word in lists.pick_verbs or word in lists.put_verbs or word in lists.judged_verbs


def _opening_vessels(labels: list[Label | None], texts: Sequence[str], lists: WordLists) -> None:
    """碟肠粉放入碗, 笼烧卖: a vessel's noun opening a phrase before the noun of what it holds
    is its measure word (the Cantonese classifier said for "the"), "the plate of", not a
    plate; after a placing verb it stays the container (放入碟)."""
    for i in range(len(texts) - 1):
        before, after = labels[i - 1] if i else None, labels[i + 1]
        opens = before is None or before.label in (L.PUNCT, L.QUAL, L.BA, L.PICK)
        if (
            texts[i] in lists.noun_measures
            and opens
            and after is not None
            and after.label is L.WORD
            and not _placed(labels, i)
        ):
            labels[i] = Label(L.MW)


def _ends_phrase(after: Label | None) -> bool:
    """Nothing follows in the clause but a particle (the end, punctuation, 吧)."""
    return after is None or after.label in (L.PUNCT, L.QUAL)


def _placed(labels: Sequence[Label | None], i: int) -> bool:
    """A placing verb or marker comes before token ``i`` in its clause (放进那盒: the box)."""
    for lab in reversed(labels[:i]):
        if lab is None:
            continue
        if lab.label is L.PUNCT:
            return False
        if lab.label in (L.PUT, L.TO):
            return True
    return False


#: Said after a sorting verb that ends its clause, 一下 shortened (收拾下, 整下): softening it.
_SOFTENERS = frozenset({"下"})
#: After 都, a statement of where or what things are (都在前排, 都是红的), not a request.
_SAYING_WHERE = frozenset({"在", "是"})
#: Words that make a wh-word a free choice: 随便哪个, 不管哪个, 无论哪两个, Beijing 甭管.
_FREE = ("不管", "无论", "不论", "甭管", "别管")


def _free_choice(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """A wh-word with 都/随便 is a free choice, not a question (哪个橙子都行, 随便哪两个,
    哪两个都可以): the 哪 words of such a clause become "any"; a count stays a count. So is
    什么 before an attribute after 不管 (甭管啥颜色, 不管什么颜色: whatever colour, as 颜色无所谓
    says), no question about what there is."""
    out = list(labels)
    start = 0
    for end in [*(i for i, lab in enumerate(labels) if lab.label is L.PUNCT), len(labels)]:
        clause = range(start, end)
        free = any(out[i].label is L.ANY or texts[i] in _FREE for i in clause)
        if free:
            for i in clause:
                # 放哪儿都行: a place after a placing verb is any destination
                placed = i > 0 and out[i - 1].label in (L.PUT, L.TO)
                place_ok = texts[i] not in _PLACES or placed
                which = texts[i].startswith("哪") and place_ok
                if out[i].label is L.Q and (which or _whatever_attribute(texts, i, lists)):
                    out[i] = Label(L.ANY)
        start = end + 1
    return out


def _habits_told(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """A clause that opens with the speaker and a word of habit (我习惯这样放啦, 我一般放那里)
    tells the speaker's own ways: its sorting verbs ask for nothing."""
    out = list(labels)
    start = 0
    for end in [*(i for i, lab in enumerate(labels) if lab.label is L.PUNCT), len(labels)]:
        said = [i for i in range(start, end) if out[i].label is not L.QUAL]
        habit = (
            len(said) > 1
            and texts[said[0]] in lists.first_person
            and texts[said[1]] in lists.habits
        )
        for i in said if habit else ():
            if out[i].label in (L.PICK, L.PUT, L.TO):
                out[i] = Label(L.FUNC)
        start = end + 1
    return out


def _whatever_attribute(texts: Sequence[str], i: int, lists: WordLists) -> bool:
    """``texts[i]`` is 什么 right after a 不管 word and before an attribute (不管什么颜色)."""
    before, after = texts[i - 1] if i > 0 else "", texts[i + 1] if i + 1 < len(texts) else ""
    what = lists.interrogatives.get(texts[i]) == "what"
    return what and before in _FREE and after in lists.attribute_nouns


#: 哪 words that ask where, even beside 都 (哪里都找了: a place, not a choice of objects).
_PLACES = frozenset({"哪里", "哪儿", "哪边"})


def _token_label(t: Token, lists: WordLists, cilin: Cilin) -> Label:
    if _without_measure(t.lemma, lists.measure_words) in lists.many_or_how_many:
        # 好多(个): "many", or "how many" where the sentence asks (read by the slots)
        return Label(L.NUM, question="how_many", quantity="vague")
    if _which_count(t.lemma, lists):
        return Label(L.Q, question="what")  # 哪俩, 哪两个: which two
    return _word_label(t, lists, cilin)


def _word_label(t: Token, lists: WordLists, cilin: Cilin) -> Label:
    w = t.lemma
    if w in lists.interrogatives:
        return Label(L.Q, question=lists.interrogatives[w])
    if w in lists.negators:
        return Label(L.NEG)
    if w in lists.no and w not in lists.yes:
        return Label(L.NO)
    if w in lists.ba:
        return Label(L.BA)
    if w in lists.dest_markers:
        return Label(L.TO)
    verb = _sort_verb(w, t.pos, lists, cilin)
    if verb:
        return Label(verb[0], dest=verb[1])
    if w in lists.postpositions:
        return Label(L.POST)
    if w == "的":
        return Label(L.DE)
    if w in lists.all:
        return Label(L.ALL)
    if w in lists.demonstratives:
        return Label(L.DEM, quantity=demonstrative_count(w, lists))
    if w in lists.degree:
        return Label(L.DEG)
    if w in lists.existence_verbs:
        return Label(L.EXIST)
    measures = lists.measure_words | lists.noun_measures
    quantity = read_quantity(w, measures) if t.pos in ("NUM", "NOUN", "X") else None
    if quantity is None and t.pos in ("NOUN", "VERB", "X") and _verb_one(w, lists):
        quantity = 1  # 换个, 挑个: a verb with 个 is 换一个
    if quantity == "question":
        return Label(L.Q, question="how_many")
    if quantity is not None:
        return Label(L.NUM, quantity=quantity)
    if w in lists.measure_words:
        return Label(L.MW)
    if w in lists.stopwords or w in lists.greetings or w in lists.yes or w in lists.qualifiers:
        return Label(L.FUNC)
    if w in lists.modal_verbs:
        return Label(L.FUNC)  # 帮 "help", 希望: no thing of the table (Cilin's 帮 is a gang)
    if t.pos in ("NOUN", "ADJ", "X", "PRON", "NUM", "VERB", "ADV"):
        return Label(L.WORD)
    return Label(L.FUNC)


#: Cilin's major classes of doing (F actions, H activities: 泡茶, 画画) and of things (B).
_DOING = frozenset({"F", "H"})
_THINGS = "B"


def _doing(t: Token, cilin: Cilin) -> bool:
    """``t`` is a verb of doing: tagged a verb, or filed by Cilin under doings and no thing
    (泡茶, 画画, which the tagger takes for nouns)."""
    classes = set(cilin.classes(t.lemma))
    return t.pos == "VERB" or (bool(classes & _DOING) and _THINGS not in classes)


def _which_count(word: str, lists: WordLists) -> bool:
    """``word`` is 哪 with a count (哪俩, 哪两个, 哪三支): "which two", asked or, beside 都,
    left to the robot (随便哪俩都成)."""
    rest = word[1:]
    found = read_quantity(rest, lists.measure_words) if rest else None
    return word.startswith("哪") and isinstance(found, int)


def _without_measure(word: str, measure_words: Collection[str]) -> str:
    """``word`` without the measure word it ends with (好多个 -> 好多)."""
    return word[:-1] if len(word) > 1 and word[-1] in measure_words else word


#: First characters of X个 words that are no "verb + one" (整个, 每个, 某个, 半个 …).
_NOT_VERB = frozenset("整每各某半单几哪这那多零一二两三四五六七八九十百千俩仨")


def _verb_one(word: str, lists: WordLists) -> bool:
    """换个 / 挑个 / 选个: a one-character verb with 个 and no numeral (口语 for 换一个); the
    tagger's adjectives and adverbs (小个, 大个, 真个) are not."""
    return (
        len(word) == 2
        and word[1] == "个"
        and word[0] not in _NOT_VERB
        and word[0] not in lists.demonstratives
        and not word[0].isdigit()
    )


def demonstrative_count(word: str, lists: WordLists) -> int | None:
    """How many a demonstrative points at: 那个, 这一个 -> 1; 这俩 -> 2; 这, 那些, 这种 -> None."""
    rest = word[1:]
    if rest in lists.measure_words:
        return None if rest in lists.collective_measures else 1
    found = read_quantity(rest, lists.measure_words) if rest else None
    return found if isinstance(found, int) else None


def _mark_negation(labels: list[Label], texts: Sequence[str], lists: WordLists) -> list[Label]:
    """Mark what a negator governs: up to punctuation, a re-assertion (是, 要) or the end. A
    modal right after the negator is part of it (不应该放, 不想放, 不需要放): the verb after the
    modal is what is negated, no re-assertion."""
    out = list(labels)
    i = 0
    while i < len(out):
        if out[i].label is not L.NEG:
            i += 1
            continue
        j = i + 1
        first = j
        while first < len(out) and texts[first] in lists.modal_verbs:
            first += 1
        while j < len(out) and out[j].label not in (L.PUNCT, L.CORR, L.ANY):
            if texts[j] in lists.reassert and j > first:
                break
            out[j] = Label(out[j].label, True, out[j].question, out[j].quantity, out[j].dest)
            j += 1
        i = j
    return out
