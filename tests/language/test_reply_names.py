"""Reply naming through CC-CEDICT (issue 9, the robot's own wording): the word a speaker would
say for a scene object the lexicon (concepts.json) does not know, in both directions, and the
user saying that word back meaning the same object."""

from __future__ import annotations

import json

import pytest

from sortbot import data_dir
from sortbot.language.bridge import Bridge
from sortbot.language.cedict import gloss_phrases, usage
from sortbot.language.zh.dictionary import load_table

#: English scene names -> the Chinese words a native speaker accepts for them.
_ZH = {
    "compass": {"指南针", "罗盘", "圆规"}, "feather": {"羽毛"}, "pinecone": {"松果", "松球"},
    "stamp": {"邮票"}, "envelope": {"信封"}, "shampoo": {"洗发水"}, "mirror": {"镜子"},
    "kite": {"风筝"}, "cheese": {"奶酪"}, "teddy_bear": {"泰迪熊"}, "acorn": {"橡子"},
    "ladle": {"勺子"}, "spatula": {"铲子", "刮刀"}, "thermos": {"暖瓶", "保温瓶", "热水瓶"},
    "candlestick": {"烛台"}, "lamp": {"灯"}, "pillow": {"枕头"}, "blanket": {"毯子"},
    "scarf": {"围巾"}, "umbrella": {"雨伞", "伞"}, "cushion": {"坐垫", "垫子"},
    "broom": {"扫帚"}, "mop": {"拖把"}, "chalk": {"粉笔"}, "pushpin": {"图钉", "大头钉"},
    "magnet": {"磁铁"}, "zipper": {"拉链"}, "padlock": {"挂锁", "锁"}, "bolt": {"螺栓"},
    "chisel": {"凿子"}, "shovel": {"铲子", "铁锹"}, "rake": {"耙子"}, "funnel": {"漏斗"},
    "thermometer": {"温度计"}, "stethoscope": {"听诊器"}, "bandage": {"绷带"},
    "syringe": {"注射器"}, "pill": {"药丸", "药片"}, "tweezers": {"镊子"},
    "lipstick": {"口红"}, "perfume": {"香水"}, "necklace": {"项链"}, "earring": {"耳环"},
    "sunglasses": {"墨镜", "太阳镜"}, "harmonica": {"口琴"}, "drum": {"鼓"},
    "violin": {"小提琴"}, "guitar": {"吉他"}, "robot": {"机器人"},  # rattle: the lexicon's (摇铃)
    "skateboard": {"滑板"}, "raisin": {"葡萄干"}, "almond": {"杏仁"}, "hazelnut": {"榛子"},
    "dumpling": {"饺子"}, "sausage": {"香肠"}, "ham": {"火腿"}, "cracker": {"饼干"},
    "muffin": {"松饼"}, "pancake": {"煎饼", "薄饼", "烙饼"}, "jam": {"果酱"}, "honey": {"蜂蜜"},
    "butter": {"黄油"}, "yogurt": {"酸奶"}, "tofu": {"豆腐"}, "trumpet": {"喇叭", "小号"},
    "noodle": {"面条"},  # CEDICT has "noodles" only
    "slipper": {"拖鞋"},  # "slippers": WordNet has no plural thing of its own
    "bacon": {"培根"},  # not 腊肉 "bacon; cured meat", a kind of its own in Chinese
    "hanger": {"衣架"},  # "clothes hanger", WordNet's kind of hanger, not 吊钩 "...; hanger"
    "protractor": {"量角器"},  # Cilin's word, not 分角器 (jieba counts both 3)
    "cashew": {"腰果"}, "pistachio": {"开心果"},  # "cashew nuts": WordNet's {cashew, cashew nut}
    "sprayer": {"喷雾器", "喷壶"},  # WordNet's {atomizer, ..., sprayer}, not 喷子 "...; hater"
}  # fmt: skip
#: Known misses: CEDICT's only gloss for the usual word names a kind WordNet files three
#: steps below (放大镜 "magnifying glass": a light microscope, a microscope, a magnifier) or a
#: sibling (打蛋器 "egg beater"; its "whisk" is 笤帚 "whisk broom", a broom's); a commoner word
#: of a figurative sense ranks first (傀儡 "(lit. and fig.) puppet" over 木偶 "puppet"; 资料夹
#: "(file) folder" over 文件夹 "folder; file (paper)": its "file" reads as the record).
_ZH_MISSES = {
    "folder": "文件夹", "magnifier": "放大镜", "puppet": "木偶", "whisk": "打蛋器",
}  # fmt: skip
#: Things whose name has a common word for another sense (issue 9): the word for the thing
#: on the table, not 枢纽 "hub; hinge", 文件 "document; file", 钳子 "pliers; ...; clamp",
#: 比赛 "match" (a game), 舞会 "ball" (a dance), 线路 "wire; circuit", 螺旋 "spiral; screw".
_THINGS = {
    "hinge": {"铰链", "合页", "合叶"}, "file": {"锉刀"}, "clamp": {"夹具", "夹子"},
    "match": {"火柴"}, "ball": {"球", "皮球"}, "wire": {"电线"}, "screw": {"螺丝", "螺钉"},
    "wheelbarrow": {"独轮车"}, "wallet": {"钱包", "皮夹"}, "slipper": {"拖鞋"},
}  # fmt: skip
#: Chinese scene names -> the English words a speaker accepts.
_EN = {
    "指南针": {"compass"}, "羽毛": {"feather"}, "松果": {"pine cone"}, "邮票": {"stamp"},
    "信封": {"envelope"}, "镜子": {"mirror"}, "风筝": {"kite"}, "奶酪": {"cheese"},
    "橡子": {"acorn"}, "枕头": {"pillow"}, "毯子": {"blanket"}, "围巾": {"scarf"},
    "雨伞": {"umbrella"}, "扫帚": {"broom"}, "拖把": {"mop"}, "粉笔": {"chalk"},
    "磁铁": {"magnet"}, "拉链": {"zipper"}, "漏斗": {"funnel"}, "温度计": {"thermometer"},
    "绷带": {"bandage"}, "镊子": {"tweezers"}, "口红": {"lipstick"}, "香水": {"perfume"},
    "项链": {"necklace"}, "耳环": {"earring"}, "口琴": {"harmonica"},
    "小提琴": {"violin", "fiddle"}, "吉他": {"guitar"}, "葡萄干": {"raisin"},
    "杏仁": {"almond"}, "饺子": {"dumpling"}, "香肠": {"sausage"}, "火腿": {"ham"},
    "果酱": {"jam"}, "蜂蜜": {"honey"}, "黄油": {"butter"}, "酸奶": {"yogurt"},
    "豆腐": {"tofu"}, "毛笔": {"writing brush"}, "算盘": {"abacus"}, "扇子": {"fan"},
    "灯笼": {"lantern"}, "月饼": {"mooncake"},
    "图钉": {"thumbtack"}, "挂锁": {"padlock"}, "烛台": {"candlestick"},
    "滑板": {"skateboard"}, "拖鞋": {"slippers"}, "衣架": {"clothes hanger"},
    "放大镜": {"magnifying glass"}, "面条": {"noodles"}, "木偶": {"puppet"},
}  # fmt: skip


@pytest.fixture(scope="module")
def bridge() -> Bridge:
    return Bridge()


def _lexicon_words() -> set[str]:
    found: set[str] = set()

    def walk(node: object) -> None:
        if isinstance(node, dict):
            for k, v in node.items():
                found.add(k)
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
        elif isinstance(node, str):
            found.add(node)

    walk(json.loads((data_dir() / "lexicon" / "concepts.json").read_text("utf-8")))
    return found


def test_the_lists_are_beyond_the_lexicon() -> None:
    known = _lexicon_words()
    assert not known & (set(_ZH) | set(_ZH_MISSES) | set(_EN))


@pytest.mark.parametrize("name", sorted(_ZH))
def test_chinese_reply_word_is_the_common_word(bridge: Bridge, name: str) -> None:
    word = bridge.chinese_word(name)
    assert word in _ZH[name]
    assert load_table().freq(word) > 0  # a word jieba's dictionary knows
    # the user saying it back means the same scene object
    assert bridge.english_names(word, [name, "box"]) == (name,)


@pytest.mark.parametrize("name", sorted(_ZH_MISSES))
@pytest.mark.xfail(strict=True, reason="CEDICT glosses the usual word otherwise")
def test_chinese_reply_word_known_misses(bridge: Bridge, name: str) -> None:
    assert bridge.chinese_word(name) == _ZH_MISSES[name]


@pytest.mark.parametrize("name", sorted(_THINGS))
def test_the_thing_sense_names_it(bridge: Bridge, name: str) -> None:
    word = bridge.chinese_word(name)
    assert word in _THINGS[name]
    assert load_table().freq(word) > 0
    assert name in bridge.english_names(word, [name, "box"])


def test_rarer_senses_and_bound_characters_lose(bridge: Bridge) -> None:
    assert bridge.chinese_word("ruler") == "尺子"  # not 统治者, a person
    assert bridge.chinese_word("coin") == "硬币"  # not 钱, money
    assert bridge.chinese_word("scissors") == "剪刀"  # not 开刃 "to edge a knife, scissor"
    assert bridge.chinese_word("pen") == "笔"  # a free single character stays
    assert bridge.chinese_word("paperclip") == "回形针"  # "paper clip"
    assert bridge.chinese_word("xyzzy") is None


@pytest.mark.parametrize("name", sorted(_EN))
def test_english_reply_word_is_a_plain_noun(bridge: Bridge, name: str) -> None:
    word = bridge.english_word(name)
    assert word in _EN[name]
    assert word is not None and bridge.chinese_names(word, [name, "盒子"]) == (name,)


def test_no_marked_or_explaining_gloss_is_a_name() -> None:
    assert gloss_phrases("to edge a knife, scissor, sword etc") == ()
    assert gloss_phrases("(formal, honorific) your writing") == ()
    assert gloss_phrases("(literary) feather") == ()
    assert gloss_phrases("surname Li") == ()
    assert gloss_phrases("a small round flat cake made of rice flour") == ()
    assert gloss_phrases("sth used for cutting") == ()


def test_usage_prefers_things_and_free_words() -> None:
    assert usage("硬币", 185, 0, ("枚",)) > usage("铸币", 205, 0, ())
    assert usage("指南针", 177, 0, ()) > usage("规", 2070, 0, ())
    assert usage("笔", 3249, 0, ("支",)) > usage("大笔", 197, 1, ())


#: Household, kitchen, lab and shop things of our own, in no data/ scene and in none of the
#: lists above: the reply word a speaker accepts, and that word said back naming the thing.
_OURS = {
    "telescope": {"望远镜"}, "corkscrew": {"瓶塞钻", "开瓶器", "螺丝锥"}, "colander": {"滤盆", "漏勺"},
    "grater": {"擦子", "擦菜板", "刨丝器"}, "microscope": {"显微镜"},
    "pipette": {"移液器", "移液管", "吸管"}, "crucible": {"坩埚"}, "ashtray": {"烟灰缸"},
    "toaster": {"烤面包机", "多士炉"}, "blender": {"搅拌机", "料理机"}, "saucepan": {"炖锅"},
    "teacup": {"茶杯"}, "doorknob": {"门把", "门把手"}, "hourglass": {"沙漏"},
    "wok": {"炒锅"}, "tripod": {"三脚架"}, "paperweight": {"镇纸"}, "coaster": {"杯垫"},
    "dustpan": {"簸箕"}, "toothpick": {"牙签"}, "helmet": {"头盔"}, "sandpaper": {"砂纸"},
    "calendar": {"日历"}, "detergent": {"清洁剂", "洗涤剂"},
}  # fmt: skip


#: Of our own too, missed: a rarer noun whose main gloss is the name outranks the usual word
#: (夹钳 "tongs" over 夹子 "clip; clamp; tongs", whose main sense is a clip; 夹持 "to clamp;
#: tongs" is first a verb, no longer said). The skewer, missed the same way (丳 "skewer", and
#: CEDICT lacks 签子, so 签子 said of one was read as the drumstick beside it, heldout34), is
#: the lexicon's now (concepts.json).
_OURS_MISSED = {"tongs": "夹子"}


@pytest.mark.parametrize("name", sorted(_OURS_MISSED))
@pytest.mark.xfail(strict=True, reason="a rarer word ranks first")
def test_our_own_things_missed(bridge: Bridge, name: str) -> None:
    assert bridge.chinese_word(name) == _OURS_MISSED[name]


def test_our_own_things_are_named_both_ways(bridge: Bridge) -> None:
    assert not _lexicon_words() & (set(_OURS) | set(_OURS_MISSED))
    for name, accepted in _OURS.items():
        word = bridge.chinese_word(name)
        assert word in accepted, name
        assert bridge.english_names(word, [name, "box"]) == (name,), name
        # and on a Chinese-valued map with that word, the English name finds it
        assert bridge.chinese_names(name, [word, "盒子"]) == (word,), name


@pytest.mark.parametrize(
    ("name", "among", "word"),
    [
        ("chip", ["resistor", "capacitor", "fuse", "tray"], "芯片"),
        ("nut", ["bolt", "washer", "screw", "box"], "螺母"),
        ("nut", ["almond", "raisin", "apple", "box"], "坚果"),
        ("bulb", ["lamp", "battery", "switch", "tray"], "电灯泡"),
        ("bulb", ["radish", "seedling", "trowel", "tray"], "鳞茎"),
        ("mouse", ["keyboard", "monitor", "tray"], "鼠标"),
        ("file", ["hammer", "saw", "chisel", "box"], "锉刀"),
        # the scene choosing the commonest sense still chooses: a word whose other glosses
        # are only another sense of the name is that sense's (墩布 "swab; mop", 水龙 "hose;
        # pipe; fire hose", 躯干 "trunk; torso")
        ("swab", ["syringe", "bandage", "thermometer", "tray"], "棉球"),
        ("swab", ["bucket", "broom", "sponge", "box"], "墩布"),
        ("hose", ["rake", "trowel", "watering_can", "box"], "软管"),
        ("trunk", ["suitcase", "bag", "box"], "箱子"),
    ],
)
def test_the_scene_chooses_the_sense_a_name_is_worded_in(
    bridge: Bridge, name: str, among: list[str], word: str
) -> None:
    # the sense nearest the other things (a chip among resistors is the microchip), then a
    # word CEDICT glosses with that sense's own words ("microchip", "light bulb") or, for one
    # gloss alike (坚果, 螺母 "nut"), the one Cilin puts nearest the other things' words
    assert bridge.chinese_word(name, among) == word


def test_the_lexicon_words_a_name_in_the_scene_sense() -> None:
    from sortbot.language.lexicon import Lexicon

    lexicon = Lexicon.load()
    assert lexicon.word("names", "chip", "zh", ["resistor", "capacitor"]) == "芯片"
    assert lexicon.word("names", "chip", "zh") == Bridge().chinese_word("chip")


#: Things CC-CEDICT has no word for at all, said by their WordNet kind's word (a speaker's
#: way with a thing she has no word for): heldout21's tourniquet and our own.
_KINDS = {
    "tourniquet": "绷带", "pretzel": "饼干", "fedora": "帽子", "sombrero": "帽子",
    "carafe": "瓶子", "espadrille": "凉鞋", "kazoo": "管乐器",
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(_KINDS))
def test_a_thing_without_a_word_is_said_by_its_kind(bridge: Bridge, name: str) -> None:
    assert not bridge.index.words_for(name)
    word = bridge.chinese_word(name, [name, "box", "tray"])
    assert word == _KINDS[name]
    # said back, the kind's word names the thing
    assert bridge.english_kinds(word, [name, "box", "tray"]) == (name,)


def test_a_kind_shared_with_another_thing_is_no_word_for_it(bridge: Bridge) -> None:
    # beside a cookie (饼干 too) or another hat, the kind's word would name both: none
    assert bridge.chinese_word("pretzel", ["pretzel", "cookie", "box"]) is None
    assert bridge.chinese_word("fedora", ["fedora", "sombrero", "box"]) is None
    # a kind whose word is no thing's is no word for it (leash: restraint, 克制)
    assert bridge.chinese_word("leash", ["leash", "box"]) is None


@pytest.mark.parametrize("name", ["can", "filter", "lock", "tongs"])
def test_a_word_cedict_gives_first_as_a_verb_is_no_things_word(bridge: Bridge, name: str) -> None:
    # 能够 "to be able to; can", 过滤 "to filter; filter", 锁定 "to lock; lock", 夹持 "to
    # clamp; tongs": the action's words; a noun CEDICT glosses so names the thing
    word = bridge.chinese_word(name)
    assert word is not None
    entry = bridge.entry(word)
    assert entry is not None and entry.positions[0] == 0, word
    assert name in bridge.english_names(word, [name, "box"])
