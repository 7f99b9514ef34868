"""A request told inside a story (heldout45: 阿婆我孙女最喜欢红色的扣子…，桌上那些红扣子全部帮我放进
左边那个盒子啦; 那个针插放去右边那个盒子，我等一下要去喝老爸茶，回来再钉裤脚): of the clauses of an
utterance, those that carry the request are what the user wants; the others are context.

A clause *requests* when it sorts or asks (a sorting verb, a question, a correction, an answer)
and is no one else's doing (我妹妹借去, 阿姐要来拿衣服, Hainan 有+verb: 我孙仔早上有拿东西), and
either names a thing of the scene, names nothing the scene lacks (帮我收起来啦, 拿走啦) or puts
with a destination (放进桶里: the bucket the scene lacks is said back); beside a clause that
names nothing the scene lacks, one that does and puts nowhere is told (那块白布头是给我老姐妹
做围裙剩下的，拿走啦). Once one does, the
other clauses are context. One that is someone's doing or names what the scene lacks is left
out: a person (阿婆, 阿姐), an adjective (红配白好看嘛), a time or a number (下午五点, 下个礼拜) or
a noun said there (裤脚, 黎锦) is no object mention, and a sorting verb there (下个礼拜拿去磨,
今天又拿回来咯) no command; one that does neither (挨着大的那个) is kept. Three kinds of clause stay
all the same:

- one that is only a noun phrase (三粒绿纽扣，中间那粒…; 最左边那块白碎布，…): the topic the
  request picks from;
- one with a word that changes the meaning (不要, 别, 除了, 还是, 留, a correction): said back or
  read, never ignored;
- where no clause that requests names its object (帮我收起来啦, 放去白色的盒子), the noun phrase
  a context clause opens with (那个小黄线轴我妹妹借去 -> 那个小黄线轴; 中间那粒是我侄子…的 ->
  中间那粒), or, opening with none, the whole clause that names a thing of the scene (我有看到
  一个黑色的茶罐，可以帮我把它收起来吗？): what the request points back at.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

#: Pauses a clause may end with (left off where the clause after it was cut).
_PAUSES = ",，、;；:：…—~-"


@dataclass(frozen=True)
class Clause:
    """What one clause of an utterance says, read on its own."""

    text: str
    #: the pause or sentence end after it, as said
    pause: str
    #: it sorts, asks, corrects or answers
    cue: bool
    #: someone else's doing, or the speaker's past (我妹妹借去, 有拿东西)
    told: bool
    #: it names a thing or a container of the scene
    scene: bool
    #: it names a thing the scene lacks (a person, a time, 衣服)
    foreign: bool
    #: it puts, with a destination after the verb (放进桶里)
    placed: bool
    #: it holds a word that changes the meaning (不要, 除了, a correction)
    keeps: bool
    #: it is only a noun phrase
    phrase: bool
    #: it names the object it sorts or asks about
    object_said: bool
    #: the noun phrase it opens with, of the scene ("" when none)
    lead: str


def requests(clauses: Sequence[Clause]) -> tuple[bool, ...]:
    """Which clauses carry the request (see the module's docstring)."""
    said = [c.cue and not c.told and (c.scene or not c.foreign or c.placed) for c in clauses]
    if any(a and not c.foreign for a, c in zip(said, clauses, strict=True)):
        # 那块白布头是给我老姐妹做围裙剩下的，拿走啦: a clause that sorts in words the scene
        # lacks, and puts nowhere, is the story beside the one that sorts in the scene's
        said = [a and (c.placed or not c.foreign) for a, c in zip(said, clauses, strict=True)]
    return tuple(said)


def told_apart(clauses: Sequence[Clause]) -> str | None:
    """The utterance with its context clauses left out; None when no clause requests or none
    is context (then the utterance is read as said).

    >>> def c(text, pause="，", **kw):
    ...     base = dict(cue=False, told=False, scene=False, foreign=False, placed=False,
    ...                 keeps=False, phrase=False, object_said=False, lead="")
    ...     return Clause(text, pause, **{**base, **kw})
    >>> told_apart([c("我要钉四件衫", foreign=True, cue=True),
    ...             c("四粒红扣子放进右边盒子", "。", cue=True, scene=True, object_said=True)])
    '四粒红扣子放进右边盒子。'
    >>> told_apart([c("那个小黄线轴我妹妹借去", told=True, scene=True, lead="那个小黄线轴"),
    ...             c("今天又拿回来咯", cue=True, foreign=True), c("帮我收起来啦", "。", cue=True)])
    '那个小黄线轴，帮我收起来啦。'
    """
    asked = requests(clauses)
    if not any(asked) or all(asked):
        return None
    pointed = not any(c.object_said for c, a in zip(clauses, asked, strict=True) if a)
    out: list[str] = []
    for c, a in zip(clauses, asked, strict=True):
        if a or c.keeps or c.phrase or not (c.told or c.foreign):
            out.append(c.text + c.pause)  # (挨着大的那个: nothing the scene lacks, nobody's doing)
        elif pointed and (c.lead or c.scene):
            out.append((c.lead or c.text) + c.pause)
    if not out:
        return None
    last = clauses[-1].pause
    said = "".join(out).rstrip(_PAUSES + " ")
    end = last.strip(_PAUSES + " ")
    return said + end if end and not said.endswith(end) else said
