"""What every language layer reads: the user's text with terminal noise removed, Unicode
digits made plain, and code-like fragments set aside (never read as words or numbers).

- Terminal control sequences (ANSI CSI such as ``ESC[31m``, OSC titles, other escapes) and
  control characters are removed: their digits are no quantity.
- Every Unicode decimal digit outside Chinese script (fullwidth ``２``, circled ``⑧``,
  dingbat ``❽``, superscript ``²``, other scripts' digits) becomes its ASCII digit; a number form
  with no digit value (``½``, roman numerals) stays a word the layer does not know.
- A space between two Chinese characters is a pause: it becomes a comma (:func:`pauses`).
- A run of characters that mixes digits with symbols (``{{7*7}}``, ``-2``, ``3/4``, ``#5``) is
  no number the user gives the robot: it is cut out of the text and kept in ``junk``, so the
  robot can say it did not understand it.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

#: ANSI/ECMA-48 escape sequences: CSI, OSC (ended by BEL or ST), DCS/SOS/PM/APC, 2-byte escapes.
_ESCAPES = re.compile(
    r"\x1b\[[0-?]*[ -/]*[@-~]"
    r"|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?"
    r"|\x1b[PX^_][^\x1b]*(?:\x1b\\)?"
    r"|\x1b[ -/]*[0-~]"
    r"|\x9b[0-?]*[ -/]*[@-~]"
)
#: Characters that may touch a number in ordinary writing ("2,", "(3)", "2个", "two-3" aside).
_PLAIN = r"\w\s.,!?;:'\"()\[\]（）。，！？；：、“”‘’"
#: Chinese script and punctuation: a code-like run stops there (Chinese has no spaces).
_CJK = "\u3400-\u9fff\uf900-\ufaff\u3000-\u303f\uff00-\uffef"
#: A run (up to a space or Chinese text) with a digit next to a symbol.
_CODE = re.compile(rf"[^\s{_CJK}]*(?:[^{_PLAIN}{_CJK}]\d|\d[^{_PLAIN}{_CJK}])[^\s{_CJK}]*")
_TRAILING = ".,!?;:。，！？；："
#: Spaces between two Chinese characters (Chinese is written without spaces).
_PAUSE = re.compile(r"(?<=[\u3400-\u9fff\uf900-\ufaff])\s+(?=[\u3400-\u9fff\uf900-\ufaff])")


@dataclass(frozen=True)
class Prepared:
    """Text ready for a language layer, and the fragments set aside from it."""

    text: str
    junk: tuple[str, ...] = ()


def strip_controls(text: str) -> str:
    """Terminal escape sequences removed, other control characters turned into spaces.

    >>> strip_controls("put \\x1b[31m3\\x1b[0m apples\\x07 left")
    'put 3 apples  left'
    """
    text = _ESCAPES.sub("", text)
    return "".join(" " if unicodedata.category(ch) in ("Cc", "Cf") else ch for ch in text)


def is_han(text: str) -> bool:
    """True for a non-empty run of Chinese characters only (CJK unified ideographs).

    >>> is_han("扣子"), is_han("button"), is_han("红button"), is_han("")
    (True, False, False, False)
    """
    return bool(text) and all("\u3400" <= ch <= "\u9fff" for ch in text)


def _is_han(ch: str) -> bool:
    return "\u3400" <= ch <= "\u9fff" or "\uf900" <= ch <= "\ufaff"


def plain_digits(text: str) -> str:
    """Every Unicode decimal digit outside Chinese script as its ASCII digit.

    >>> plain_digits("２ ⑧ ❽ ² ٣ 三")
    '2 8 8 2 3 三'
    """
    text = unicodedata.normalize("NFKC", text)
    out = []
    for ch in text:
        if ch.isascii() or _is_han(ch):
            out.append(ch)
            continue
        value = unicodedata.digit(ch, None)
        out.append(str(value) if value is not None else ch)
    return "".join(out)


def pauses(text: str) -> str:
    """A space between two Chinese characters as the comma it stands for: Chinese is written
    without spaces, so a space there is a pause that a phone's speech-to-text or a hurried
    typist left in place of punctuation (嗯 那个粉色的 放到盒子里头嘛), a clause boundary.

    >>> pauses("除了黄的 其他都放左边 ok"), pauses("put it left")
    ('除了黄的，其他都放左边 ok', 'put it left')
    """
    return _PAUSE.sub("，", text)


def prepare(text: str, limit: int) -> Prepared:
    """The user's text as a language layer should read it (see the module's docstring).

    >>> prepare("put {{7*7}} apples, -2 of them, right?", 100)
    Prepared(text='put apples, of them, right?', junk=('{{7*7}}', '-2'))
    >>> prepare("把-2个苹果放到左边", 100)
    Prepared(text='把个苹果放到左边', junk=('-2',))
    """
    clean = plain_digits(strip_controls(text[: limit * 2]))[:limit]
    junk: list[str] = []

    def cut(m: re.Match[str]) -> str:
        run = m.group()
        core = run.rstrip(_TRAILING)
        if core and core not in junk:
            junk.append(core)
        return run[len(core) :]

    kept = _CODE.sub(cut, clean)
    return Prepared(pauses(" ".join(kept.split())), tuple(junk))
