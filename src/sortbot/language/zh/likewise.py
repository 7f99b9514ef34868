"""Chinese "the same" said of one more thing after a command (issue 9): 那个封口夹放篮子里，标签也
一样 ("the label likewise"), 白的那条跟刚才一样，也放托盘 ("the white one, same as before"). The
thing is one more object of the command before it, read as 标签也要 is (the label too, done as
the command before says), never 刚才 taken for a thing on the table.
"""

from __future__ import annotations

import re

#: (也 / 都) (跟 / 和 / 同 / 像 + 刚才 / 之前 / 那个 … (的)) 一样 / 同样 / 照样, closing a clause.
_LIKEWISE = re.compile(
    r"(?:也|都)?(?:(?:跟|和|同|像)(?:刚才|之前|前面|上面|上一个|那个|那些|它|它们)?的?)?"
    r"(?:一样|同样|照样)的?(?=$|[，。,.？?！!、；;\s])"
)
#: What the thing said the same is of, not a thing: 大小一样 "the same size".
_OF_A_THING = ("大小", "颜色", "样子", "形状", "个头", "尺寸")
_BREAK = "，。,.？?！!、；;"


def likewise(text: str) -> str:
    """``text`` with a clause "X 也一样" said after an earlier clause read as "X 也要".

    >>> likewise("那个封口夹放篮子里，标签也一样，放篮子里")
    '那个封口夹放篮子里，标签也要，放篮子里'
    >>> likewise("两条粉色的鱿鱼放托盘里，白的那条跟刚才一样，也放托盘")
    '两条粉色的鱿鱼放托盘里，白的那条也要，也放托盘'
    >>> likewise("跟刚才一样")
    '跟刚才一样'
    >>> likewise("苹果放篮子里，那两个梨大小一样")
    '苹果放篮子里，那两个梨大小一样'
    """
    out: list[str] = []
    at = 0
    for m in _LIKEWISE.finditer(text):
        start = max(text.rfind(ch, 0, m.start()) for ch in _BREAK)
        said = text[start + 1 : m.start()].strip()
        if start < 0 or not said or said.endswith(_OF_A_THING):
            continue  # the first clause, nothing said the same, or a size said the same
        out.extend((text[at : m.start()], "也要"))
        at = m.end()
    return "".join(out) + text[at:]
