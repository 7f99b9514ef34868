"""A container told by what is in it (issue 9 §1 fragments): 有李子的那个篮子, 装着鸡蛋的箱子,
李子在的那个, 柠檬所在的篮子. Read before the slots, like the places: the relative clause is cut
out of the text (its 的 stays, so 有李子的那个篮子 is still 的那个篮子) and the names of what the
container holds are put on the destination. So is one told by what is not in it: 空的托盘,
空着的那个, 空桶 (nothing), 没有瓶子的那个桶 (none of those).

A clause is only read so when its noun names an object kind of the scene that is not a
container: 桌上有红的吗 (no noun) and 有篮子的 (a container) are left as they are.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

from sortbot.language.base import Parse

#: 有李子的 / 装着鸡蛋的 / 放了柠檬的 (…的 container): the noun follows the verb.
_HAS = re.compile(r"(?<!没)(?:有|装着|装有|装了|放着|放了|盛着)(?P<n>[^，,。；;的有在]{1,6}?)的")
#: 李子在的 / 柠檬所在的 / 鸡蛋在里面的: the noun precedes 在.
_IN = re.compile(r"(?:所在|在里面|在里头|在里边|在)的")
_LONGEST = 6
#: 没有瓶子的 / 没装鸡蛋的 (…的 container): none of those is in it; not 没有苹果的话 ("if there
#: is no apple")
_LACKS = re.compile(r"(?:没有|没装|没放|没装着|没放着)(?P<n>[^，,。；;的有在]{1,6}?)的(?!话)")
#: 空的 / 空着的 / 空空的 / 空个 (Wu 个 for 的): nothing is in it (not 有空的话 "if you're
#: free", 有空的时候 "when you're free")
_VACANT = re.compile(r"空(?:着|空)?(?:的|个)(?!话|时候|时)")


def read_holds(text: str, names_of: Callable[[str], frozenset[str]]) -> tuple[str, frozenset[str]]:
    """The text without the clause and the names of what the container holds.

    ``names_of`` gives the scene's object names a word refers to (empty when none, or when it
    names a container).

    >>> plum = lambda w: frozenset({"plum"}) if w == "李子" else frozenset()
    >>> read_holds("把猕猴桃放进有李子的那个篮子里", plum)
    ('把猕猴桃放进的那个篮子里', frozenset({'plum'}))
    >>> read_holds("放到李子所在的那个里面", plum)
    ('放到的那个里面', frozenset({'plum'}))
    >>> read_holds("桌上有红的吗", plum)
    ('桌上有红的吗', frozenset())
    """
    for m in _HAS.finditer(text):
        names = names_of(_bare(m.group("n")))
        if names:
            return text[: m.start()] + "的" + text[m.end() :], names
    for m in _IN.finditer(text):
        # the longest word before 在 that names an object kind (李子, not 子)
        for start in range(max(0, m.start() - _LONGEST), m.start()):
            names = names_of(_bare(text[start : m.start()]))
            if names:
                return text[:start] + "的" + text[m.end() :], names
    return text, frozenset()


def read_vacancy(
    text: str, names_of: Callable[[str], frozenset[str]], is_container: Callable[[str], bool]
) -> tuple[str, bool, frozenset[str]]:
    """The text without what says a container is empty (``True``) or lacks some object kinds
    (their names); ``is_container`` tells whether a word names a container of the scene, as
    空 must be said right before one when no 的 follows it (空桶; not 有空, 空调).

    >>> plum = lambda w: frozenset({"plum"}) if w == "李子" else frozenset()
    >>> box = lambda w: w in ("篮子", "桶")
    >>> read_vacancy("把猕猴桃放进空的那个篮子里", plum, box)
    ('把猕猴桃放进的那个篮子里', True, frozenset())
    >>> read_vacancy("放到空桶里", plum, box)
    ('放到桶里', True, frozenset())
    >>> read_vacancy("放到没有李子的篮子里", plum, box)
    ('放到的篮子里', False, frozenset({'plum'}))
    >>> read_vacancy("没有李子的话就放桶里", plum, box)
    ('没有李子的话就放桶里', False, frozenset())
    """
    for m in _LACKS.finditer(text):
        names = names_of(_bare(m.group("n")))
        if names:
            return text[: m.start()] + "的" + text[m.end() :], False, names
    vacant = _VACANT.search(text)
    if vacant is not None:
        return text[: vacant.start()] + "的" + text[vacant.end() :], True, frozenset()
    for k, ch in enumerate(text):
        rest = text[k + 1 : k + 1 + _LONGEST]
        if ch == "空" and any(is_container(rest[:n]) for n in range(1, len(rest) + 1)):
            return text[:k] + text[k + 1 :], True, frozenset()
    return text, False, frozenset()


def with_contents(
    parse: Parse,
    *,
    holds: frozenset[str] = frozenset(),
    vacant: bool = False,
    lacks: frozenset[str] = frozenset(),
) -> Parse:
    """The parse with the destination told by its contents: what is in it (``holds``, from
    :func:`read_holds`), that nothing is (``vacant``) or none of ``lacks`` (from
    :func:`read_vacancy`); a bare answer (的那个, 左边的) that named neither side is the
    destination."""
    dest = replace(parse.dest, holds=holds, vacant=vacant, lacks=lacks)
    if not dest.by_contents:
        return parse
    # still either side: the slot asked decides
    obj = dest if parse.obj == parse.dest else parse.obj
    return replace(parse, obj=obj, dest=dest)


def _bare(word: str) -> str:
    for dem in ("那个", "这个", "那", "这"):
        word = word.removeprefix(dem)
    return word
