"""Slot extraction on varied utterances: commands, questions, answers, corrections.

Each row is (utterance, scene vocabulary, expected slots). Fields a row does not mention must
keep their default (no cue, no question, empty mentions...), so a parse that says too much
fails as surely as one that says too little.
"""

from __future__ import annotations

from typing import Any

import pytest
from tests.language.zh.conftest import APPLES, DESK, FRUIT, GARAGE, LEMONS, TOYS, VEG

from sortbot.language.base import Mention, Parse, Vocabulary
from sortbot.language.zh import ChineseLanguage

S = {"sort": True}
M = dict[str, Any]


def obj(**kw: Any) -> M:
    return {"obj": kw}


ROWS: list[tuple[str, Vocabulary, M]] = [
    # -- the paper's dialogue (Section IV-F), in Chinese ---------------------------------
    ("生产线上是什么？", APPLES, {"q": "what", "ask": {"name": "platform"}}),
    ("我要小的青苹果", APPLES, {**S, **obj(name="apple", color="green", size="small")}),
    ("拿三个", APPLES, {**S, "qty": 3}),
    (
        "平台上有几个小青苹果？",
        APPLES,
        {
            "q": "how_many",
            "ask": {"name": "platform"},
            **obj(name="apple", color="green", size="small"),
        },
    ),
    ("拿两个小青苹果", APPLES, {**S, "qty": 2, **obj(name="apple", color="green", size="small")}),
    ("把它们放到右边的篮子里", APPLES, {**S, "dest": {"name": "basket", "location": "right"}}),
    ("是的", APPLES, {"affirm": True}),
    # -- commands, complete ------------------------------------------------------------
    (
        "抓两个小青苹果放到右边的篮子里",
        APPLES,
        {
            **S,
            "qty": 2,
            **obj(name="apple", color="green", size="small"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    (
        "把大红苹果放到左边的篮子里",
        APPLES,
        {
            **S,
            **obj(name="apple", color="red", size="big"),
            "dest": {"name": "basket", "location": "left"},
        },
    ),
    (
        "把所有红苹果都放进左边的篮子里",
        APPLES,
        {
            **S,
            "qty": "all",
            **obj(name="apple", color="red"),
            "dest": {"name": "basket", "location": "left"},
        },
    ),
    (
        "把两个小红苹果都放到右边的篮子里",
        APPLES,
        {
            **S,
            "qty": 2,
            **obj(name="apple", color="red", size="small"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    (
        "把左边的苹果拿起来放到左边的篮子里",
        APPLES,
        {**S, **obj(name="apple", location="left"), "dest": {"name": "basket", "location": "left"}},
    ),
    (
        "把最近的苹果放到右边的篮子里",
        APPLES,
        {
            **S,
            "qty": 1,  # the nearest one: a superlative picks one
            **obj(name="apple", location="nearest"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    (
        "麻烦你把那个大苹果放进右边的筐里，谢谢",
        APPLES,
        {
            **S,
            "qty": 1,
            **obj(name="apple", size="big"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    (
        "请帮我拿一个红苹果放到左边的篮子里吧",
        APPLES,
        {
            **S,
            "qty": 1,
            **obj(name="apple", color="red"),
            "dest": {"name": "basket", "location": "left"},
        },
    ),
    (
        "嗯，那个，帮我把青苹果都装进右边的篮子",
        APPLES,
        {
            **S,
            "qty": "all",
            **obj(name="apple", color="green"),
            "dest": {"name": "basket", "location": "right"},
            "affirm": True,
        },
    ),
    (
        "把2个绿苹果移到左侧的篮子里",
        APPLES,
        {
            **S,
            "qty": 2,
            **obj(name="apple", color="green"),
            "dest": {"name": "basket", "location": "left"},
        },
    ),
    (
        "将三颗红苹果搬到右边的篓子里",
        APPLES,
        {
            **S,
            "qty": 3,
            **obj(name="apple", color="red"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    (
        "你能把小绿苹果放到右边那个篮子里吗",
        APPLES,
        {
            **S,
            **obj(name="apple", color="green", size="small"),
            "dest": {"name": "basket", "location": "right"},
        },
    ),
    ("捡起两个香蕉放进盒子", FRUIT, {**S, "qty": 2, **obj(name="banana"), "dest": {"name": "box"}}),
    (
        "把黄色的方块扔进垃圾桶",
        TOYS,
        {**S, **obj(name="cube", color="yellow"), "dest": {"name": "bin"}},
    ),
    (
        "拿一个蓝色的球放到托盘上",
        TOYS,
        {**S, "qty": 1, **obj(name="ball", color="blue"), "dest": {"name": "tray"}},
    ),
    (
        "把柠檬都放到碗里",
        LEMONS,
        {**S, "qty": "all", **obj(name="lemon"), "dest": {"name": "bowl"}},
    ),
    (
        "把水果都放进篮子里",
        FRUIT,
        {
            **S,
            "qty": "all",
            **obj(name="fruit", names={"apple", "banana", "orange", "pear"}),
            "dest": {"name": "basket"},
        },
    ),
    (
        "把桌上的东西全部放到箱子里",
        FRUIT,
        {
            **S,
            "qty": "all",
            **obj(name="object", names={"apple", "banana", "orange", "pear"}),
            "dest": {"name": "box"},
        },
    ),
    (
        "拣两个梨子放到右边的箱子里",
        FRUIT,
        {**S, "qty": 2, **obj(name="pear"), "dest": {"name": "box", "location": "right"}},
    ),
    (
        "挑个大一点的橙子给我",
        FRUIT,
        {**S, "qty": 1, **obj(name="orange", size="big")},
    ),  # 挑个 = 挑一个
    (
        "把靠左的那个苹果放到桌子上",
        APPLES,
        {**S, "qty": 1, **obj(name="apple", location="left"), "dest": {"name": "platform"}},
    ),
    # -- commands, incomplete -------------------------------------------------------------
    ("帮我拿一下那个红的吧", APPLES, {**S, "qty": 1, **obj(color="red")}),
    ("给我两个大一点的", APPLES, {**S, "qty": 2, **obj(size="big")}),
    ("我想要那两个红的", APPLES, {**S, "qty": 2, **obj(color="red")}),
    ("抓一个苹果", APPLES, {**S, "qty": 1, **obj(name="apple")}),
    ("分拣一下青苹果", APPLES, {**S, **obj(name="apple", color="green")}),
    ("拿起最大的那个", APPLES, {**S, "qty": 1, **obj(size="big")}),
    ("把苹果拿走", APPLES, {**S, **obj(name="apple")}),
    ("递给我左边那个苹果", APPLES, {**S, "qty": 1, **obj(name="apple", location="left")}),
    ("把小个的放右边", APPLES, {**S, **obj(size="small"), "dest": {"location": "right"}}),
    ("来个红的", APPLES, {**S, **obj(color="red")}),
    # -- questions -----------------------------------------------------------------------
    ("大红苹果在哪里？", APPLES, {"q": "where", **obj(name="apple", color="red", size="big")}),
    ("左边的篮子里有什么？", APPLES, {"q": "what", "ask": {"name": "basket", "location": "left"}}),
    (
        "右边的篮子里有几个苹果？",
        APPLES,
        {"q": "how_many", "ask": {"name": "basket", "location": "right"}, **obj(name="apple")},
    ),
    (
        "告诉我桌子上有几个红苹果",
        APPLES,
        {"q": "how_many", "ask": {"name": "platform"}, **obj(name="apple", color="red")},
    ),
    ("我想知道传送带上都有哪些东西", APPLES, {"q": "what", "ask": {"name": "platform"}}),
    (
        "桌子上有多少个苹果",
        APPLES,
        {"q": "how_many", "ask": {"name": "platform"}, **obj(name="apple")},
    ),
    ("青苹果在什么地方", APPLES, {"q": "where", **obj(name="apple", color="green")}),
    ("请问香蕉在哪儿", FRUIT, {"q": "where", **obj(name="banana")}),
    (
        "平台上有橙子吗？",
        FRUIT,
        {"q": "how_many", "ask": {"name": "platform"}, **obj(name="orange")},
    ),
    ("那个大苹果的位置呢", APPLES, {"q": "where", **obj(name="apple", size="big")}),
    ("桌上是啥", APPLES, {"q": "what", "ask": {"name": "platform"}}),
    ("碗里有几个柠檬", LEMONS, {"q": "how_many", "ask": {"name": "bowl"}, **obj(name="lemon")}),
    # -- answers to the robot's questions -------------------------------------------------
    ("三个", APPLES, {"qty": 3}),
    ("两个都", APPLES, {"qty": "all"}),
    ("全部", APPLES, {"qty": "all"}),
    ("就要一个吧", APPLES, {**S, "qty": 1}),
    ("右边的篮子", APPLES, {"dest": {"name": "basket", "location": "right"}}),
    ("放右边", APPLES, {**S, "dest": {"location": "right"}}),
    # alone, it names an object or a container alike (the slot asked decides); 那个 is one
    ("左边那个", APPLES, {"qty": 1, **obj(location="left"), "dest": {"location": "left"}}),
    ("右边", APPLES, {"dest": {"location": "right"}}),
    ("放到左边的篓子里", APPLES, {**S, "dest": {"name": "basket", "location": "left"}}),
    ("小的", APPLES, {**obj(size="small")}),
    ("青的", APPLES, {**obj(color="green")}),
    ("随便", APPLES, {"any": True}),
    ("哪个都行", APPLES, {"any": True}),
    ("无所谓，你决定吧", APPLES, {"any": True}),
    ("随便拿一个", APPLES, {**S, "any": True, "qty": 1}),
    # -- confirmations and corrections ------------------------------------------------------
    ("对", APPLES, {"affirm": True}),
    ("好的，谢谢", APPLES, {"affirm": True}),
    ("嗯嗯", APPLES, {"affirm": True}),
    ("没错，就这样", APPLES, {"affirm": True}),
    ("可以", APPLES, {"affirm": True}),
    ("不对", APPLES, {"affirm": False}),
    ("不是", APPLES, {"affirm": False}),
    ("错了", APPLES, {"affirm": False}),
    ("取消", APPLES, {"affirm": False}),
    (
        "不对，左边的篮子",
        APPLES,
        {"affirm": False, "corr": True, "dest": {"name": "basket", "location": "left"}},
    ),
    ("不是三个，是两个", APPLES, {"affirm": False, "corr": True, "qty": 2}),
    ("我说的是三个", APPLES, {"corr": True, "qty": 3}),
    ("应该是左边的篮子", APPLES, {"corr": True, "dest": {"name": "basket", "location": "left"}}),
    ("不要红的，要绿的", APPLES, {**S, "affirm": False, "corr": True, **obj(color="green")}),
    (
        "别放左边，放右边",
        APPLES,
        {**S, "affirm": False, "corr": True, "dest": {"location": "right"}},
    ),
    ("换成右边的篮子", APPLES, {"corr": True, "dest": {"name": "basket", "location": "right"}}),
    ("错了，应该是大的", APPLES, {"affirm": False, "corr": True, **obj(size="big")}),
    # "all of them, the X one too": the one said with 也 is among all, not the only one
    ("苹果全拿走，青的那个也要", APPLES, {**S, "qty": "all", **obj(name="apple")}),
    ("青的那个也要", APPLES, {**S, "qty": 1, **obj(color="green")}),
    # a thing said to be somewhere (在, no placing verb) is placed there, not sent there
    ("小的在左边", APPLES, {**obj(size="small", location="left")}),
    ("青苹果在右边", APPLES, {**obj(name="apple", color="green", location="right")}),
    (
        "把苹果放在右边的篮子里",
        APPLES,
        {**S, **obj(name="apple"), "dest": {"name": "basket", "location": "right"}},
    ),
    # -- names the scene does not have; off-topic ----------------------------------------------
    ("拿两个猕猴桃", APPLES, {**S, "qty": 2, **obj(unknown_name="猕猴桃")}),
    ("把香蕉放进篮子", APPLES, {**S, **obj(unknown_name="香蕉"), "dest": {"name": "basket"}}),
    ("今天天气怎么样", APPLES, {}),
    ("你好", APPLES, {}),
    # -- measure words of every kind in counts and answers -----------------------------------
    ("两辆", GARAGE, {"qty": 2}),
    ("就要一根吧", VEG, {**S, "qty": 1}),
    ("那就拿这俩吧", VEG, {**S, "qty": 2}),
    # the platform is where they are (as in 桌子上那六颗), not a destination
    ("就桌上那六颗", VEG, {"qty": 6, "ask": {"name": "platform"}}),
    ("桌子上这两根都拿走", VEG, {**S, "qty": "all"}),
    ("两个，靠左的那两个", APPLES, {"qty": 2, **obj(location="left")}),
    ("两个，最左边的", APPLES, {"qty": 2, **obj(location="left")}),  # which ones
    ("两个，放左边", APPLES, {**S, "qty": 2, "dest": {"location": "left"}}),  # where to
    # -- a singular demonstrative with a measure word is one object ----------------------------
    (
        "把这根胡萝卜放进碗里",
        VEG,
        {**S, "qty": 1, **obj(name="carrot"), "dest": {"name": "bowl"}},
    ),
    ("那辆蓝的", GARAGE, {"qty": 1, **obj(color="blue")}),
    ("拿那只小的", APPLES, {**S, "qty": 1, **obj(size="small")}),
    ("这辆车放进盒子", GARAGE, {**S, "qty": 1, **obj(name="car"), "dest": {"name": "box"}}),
    ("那俩绿的", GARAGE, {"qty": 2, **obj(color="green")}),
    ("这种苹果", APPLES, obj(name="apple")),  # a kind, not one
    ("那堆土豆", VEG, obj(name="potato")),  # a heap, not one
    ("桌上那个红的在哪", GARAGE, {"q": "where", "ask": {"name": "platform"}, **obj(color="red")}),
    # -- household, vegetable and toy nouns; a word of two concepts means the scene's one ------
    ("把洋葱放到碗里", VEG, {**S, **obj(name="onion"), "dest": {"name": "bowl"}}),
    ("车子在哪儿", GARAGE, {"q": "where", **obj(name="car")}),
    ("红色的积木块", GARAGE, obj(name="cube", color="red")),
    ("把萝卜放进桶里", VEG, {**S, **obj(name="carrot"), "dest": {"name": "bucket"}}),
    ("把易拉罐扔进垃圾桶", DESK, {**S, **obj(name="can"), "dest": {"name": "bin"}}),
    ("把玻璃杯放进桶里", DESK, {**S, **obj(name="cup"), "dest": {"name": "bin"}}),
    # -- colour / size with a demonstrative, no noun ---------------------------------------------
    ("那蓝色的吧", GARAGE, obj(color="blue")),  # 那 = "then": no count
    ("红色那辆", GARAGE, {"qty": 1, **obj(color="red")}),
    ("绿的那个", APPLES, {"qty": 1, **obj(color="green")}),
    ("小的那颗", VEG, {"qty": 1, **obj(size="small")}),
    # -- self-repairs: what follows the dash or the retraction wins -----------------------------
    (
        "把红色的球——不对，绿色的球放到托盘上",
        GARAGE,
        {**S, **obj(name="ball", color="green"), "dest": {"name": "tray"}},
    ),
    ("拿大的——呃，大的红苹果", APPLES, {**S, **obj(name="apple", color="red", size="big")}),
    ("拿苹果——哦不，拿梨", FRUIT, {**S, **obj(name="pear")}),
    ("拿三个——不，两个", APPLES, {**S, "qty": 2}),
    # -- containers pointed at, not named; stative verbs in questions -----------------------------
    ("里头装着什么？", DESK, {"q": "what", "ask": {"word": "里头"}}),
    ("那里面呢，有什么", DESK, {"q": "what", "ask": {"word": "那里面"}}),
    ("盒子里放的是什么", DESK, {"q": "what", "ask": {"name": "box"}}),
    ("嗯……篮子里有什么", APPLES, {"q": "what", "ask": {"name": "basket"}}),  # no yes
    # -- where-questions after a mismatch (那 + attribute glued by jieba) -------------------------
    ("那小的红杯子在哪儿", DESK, {"q": "where", **obj(name="cup", color="red", size="small")}),
    ("那大的在哪", APPLES, {"q": "where", **obj(size="big")}),
]


def _check_mention(got: Mention | None, want: M | None, what: str) -> None:
    if want is None:
        assert got is None or (got.empty and not got.names), f"{what}: expected none, got {got}"
        return
    assert got is not None, f"{what}: expected {want}, got none"
    for key in ("name", "color", "size", "location", "unknown_name"):
        assert getattr(got, key) == want.get(key), f"{what}.{key}: {got}"
    if "word" in want:
        assert got.word == want["word"], f"{what}.word: {got}"
    if "names" in want:
        assert got.names == frozenset(want["names"]), f"{what}.names: {got}"
    elif want.get("name") and want["name"] != "platform":
        assert got.names == {want["name"]}, f"{what}.names: {got}"


def check(p: Parse, want: M) -> None:
    assert p.sort_cue is want.get("sort", False), f"sort_cue: {p.sort_cue}"
    assert p.interrogative == want.get("q"), f"interrogative: {p.interrogative}"
    assert p.qty == want.get("qty"), f"qty: {p.qty}"
    assert p.affirm == want.get("affirm"), f"affirm: {p.affirm}"
    assert p.any_choice is want.get("any", False), f"any_choice: {p.any_choice}"
    assert p.correction is want.get("corr", False), f"correction: {p.correction}"
    _check_mention(p.obj, want.get("obj"), "obj")
    _check_mention(p.dest, want.get("dest"), "dest")
    _check_mention(p.ask_location, want.get("ask"), "ask_location")


def test_table_is_big_enough() -> None:
    assert len(ROWS) >= 60
    assert len({text for text, _, _ in ROWS}) == len(ROWS)


@pytest.mark.parametrize(("text", "vocab", "want"), ROWS, ids=[r[0] for r in ROWS])
def test_parse(zh: ChineseLanguage, text: str, vocab: Vocabulary, want: M) -> None:
    check(zh.parse(text, vocab), want)
