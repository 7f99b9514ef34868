"""Chinese words for things a scene names in English and the lexicon does not know (issue 9):
a lexicon word's rarer CC-CEDICT sense, a compound CC-CEDICT lacks, said part by part."""

from __future__ import annotations

from tests.language.zh.conftest import vocab

from sortbot.language.bridge import Bridge
from sortbot.language.zh import ChineseLanguage

#: A workbench: clamps, hinges and files the lexicon has no words for, and a can it has.
BENCH = vocab("clamp hinge file bolt can tray box", "tray box", "blue orange silver grey")
#: A bakery and a kitchen shelf with compounds CC-CEDICT lacks.
BAKERY = vocab("cupcake muffin cookie matchbox tray box", "tray box", "pink white yellow brown")


def test_a_lexicon_word_names_a_thing_the_lexicon_lacks_by_a_rarer_sense(
    zh: ChineseLanguage,
) -> None:
    # 夹子 is the lexicon's clip and peg; CC-CEDICT: "clip; clamp; tongs; folder; wallet"
    p = zh.parse("把橙色的夹子放进托盘", BENCH)
    assert (p.obj.name, p.obj.color, p.dest.name) == ("clamp", "orange", "tray")


def test_a_rarer_sense_never_takes_a_thing_the_lexicon_words_itself(zh: ChineseLanguage) -> None:
    # 桶 "bucket; can; barrel": the lexicon's can is 罐子, so 桶 names no can
    p = zh.parse("把桶放进盒子", BENCH)
    assert p.obj is None or p.obj.name != "can"


def test_a_compound_names_what_its_parts_name(zh: ChineseLanguage) -> None:
    # jieba cuts 纸杯 + 蛋糕: the head, "cake", is then the cupcakes' kind (and the cookies',
    # WordNet's "small flat sweet cakes"); white tells them apart on this table
    for said in ("纸杯蛋糕", "杯子蛋糕"):
        p = zh.parse(f"把白色的{said}放进托盘", BAKERY)
        assert p.obj is not None and p.obj.color == "white", said
        assert "cupcake" in (p.obj.names or {p.obj.name}), said
        assert "muffin" not in (p.obj.names or {p.obj.name}), said


def test_compounds_need_both_parts() -> None:
    bridge = Bridge()
    assert bridge.english_composed("纸杯蛋糕", ["cupcake", "muffin", "box"]) == ("cupcake",)
    assert bridge.english_composed("纸杯蛋糕", ["pancake"]) == ()  # the modifier says no pan
    assert bridge.english_composed("红苹果", ["apple"]) == ()  # not a compound of a name
    assert bridge.english_composed("信封", ["envelope"]) == ()  # a CEDICT word: its glosses


def test_replies_word_a_compound_part_by_part() -> None:
    bridge = Bridge()
    assert bridge.chinese_word("cupcake") == "杯子蛋糕"  # WordNet: a cupcake is a cake
    assert bridge.chinese_word("matchbox") == "火柴盒子"  # the thing sense of "match"
    assert bridge.english_composed("杯子蛋糕", ["cupcake"]) == ("cupcake",)  # said back


#: A shed and a kitchen drawer: tools English names by what they do.
TOOLS = vocab("sprayer sprinkler opener funnel padlock box", "box", "green white red")


def test_a_tool_is_named_by_its_action_then_the_thing_that_does_it(zh: ChineseLanguage) -> None:
    # 喷壶 "spray bottle": 喷 "to spray" + 壶 "pot", a vessel (Cilin Bp) -> the sprayer
    for said, name in [("喷壶", "sprayer"), ("开瓶器", "opener")]:
        p = zh.parse(f"把绿色的{said}放进盒子", TOOLS)
        assert p.obj is not None and (p.obj.name, p.obj.color) == (name, "green"), said


def test_the_thing_that_does_it_must_be_a_tool() -> None:
    bridge = Bridge()
    assert bridge.english_agents("喷壶", ["sprayer", "funnel"]) == ("sprayer",)
    assert bridge.english_agents("洒水壶", ["sprinkler"]) == ("sprinkler",)  # 洒 "to sprinkle"
    assert bridge.english_agents("喷泉", ["sprayer"]) == ()  # 泉, a spring, is no tool: a fountain
    assert bridge.english_agents("红壶", ["sprayer"]) == ()  # 红 does nothing
    assert bridge.english_agents("喷壶", ["funnel"]) == ()  # a funnel is named by no action


def test_a_wordnet_synonym_of_the_name_names_it() -> None:
    bridge = Bridge()
    assert bridge.english_synonyms("矮人", ["gnome", "box"]) == ("gnome",)  # {gnome, dwarf}
    assert bridge.english_synonyms("家", ["plate", "box"]) == ()  # {home plate, home, plate}
    assert bridge.english_synonyms("信封", ["envelope"]) == ()  # its own gloss, not a synonym


#: A tea shelf of our own: a name written as one word that CEDICT glosses as two.
TEA = vocab("teabag teapot tin box basket", "box basket", "yellow orange white")


def test_a_word_for_a_name_written_as_one_stays_whole(zh: ChineseLanguage) -> None:
    # 茶包 "tea bag" (jieba lacks it): not 茶 + 包放 before the verb
    p = zh.parse("黄色的茶包放篮子里", TEA)
    assert p.obj is not None and (p.obj.name, p.obj.color, p.dest.name) == (
        "teabag",
        "yellow",
        "basket",
    )


#: A potting bench, an electronics bench and a picnic of our own (issue 9, heldout11/16/17's
#: kind): compounds CC-CEDICT lacks whose head CEDICT glosses.
POTTING = vocab("bulb radish seedling trowel tray bucket", "tray bucket", "brown orange")
BENCH_CABLES = vocab("cable chip charger fuse bin tray", "bin tray", "blue white black")
PICNIC = vocab("baguette sandwich cheese napkin basket tray", "basket tray", "white brown")


def test_a_compound_names_a_scene_thing_by_its_head(zh: ChineseLanguage) -> None:
    # 球根: 根 "root" + 球 "ball": the bulb, a plant organ as a root is, "globular" in WordNet
    # (not the radish, a root the lexicon words itself as 萝卜)
    p = zh.parse("把那个大的球根放到橙色的桶里", POTTING)
    assert p.obj is not None and (p.obj.name, p.obj.size, p.dest.name) == ("bulb", "big", "bucket")
    # 数据线: 线 "thread; string; wire; line", WordNet's {cable, line}
    p = zh.parse("把蓝色的数据线放进托盘", BENCH_CABLES)
    assert p.obj is not None and (p.obj.name, p.obj.color) == ("cable", "blue")
    # 法国 + 面包, two words for jieba, are one compound: bread, of which a baguette is a kind
    p = zh.parse("那个法国面包放到白色的托盘上", PICNIC)
    assert p.obj is not None and (p.obj.name, p.dest.name, p.dest.color) == (
        "baguette",
        "tray",
        "white",
    )


def test_a_compound_head_needs_a_scene_thing_of_its_kind() -> None:
    bridge = Bridge()
    assert bridge.english_headed("法国面包", ["bag", "box"]) == ()  # no shorter head: 包
    assert bridge.english_headed("黑麦面包", ["bagel", "box"]) == ()  # rye bread: no bagel
    assert bridge.english_headed("球根", ["trowel", "tray"]) == ()
    assert bridge.english_headed("信封", ["envelope"]) == ()  # a CEDICT word: its glosses
    # the modifier in the definition ranks first: the bulb, not the radish (a kind of root)
    assert bridge.english_headed("球根", ["bulb", "radish"]) == ("bulb",)


#: Things of our own, in no data/ scene: a compound CC-CEDICT lacks -> the name it means.
_HEADED = {
    "耳机线": ("cable", ["cable", "cup"]), "网线": ("cable", ["cable", "spool"]),
    "麻绳": ("rope", ["rope", "cup"]), "不锈钢勺": ("ladle", ["ladle", "box"]),
    "玻璃罐": ("jar", ["jar", "box"]), "塑料桶": ("pail", ["pail", "box"]),
    "铁锤": ("hammer", ["hammer", "box"]), "钢尺": ("ruler", ["ruler", "box"]),
    "试管架": ("rack", ["rack", "box"]), "铝锅": ("pot", ["pot", "cup"]),
    "皮手套": ("glove", ["glove", "box"]),
}  # fmt: skip


def test_compounds_of_our_own_name_their_head_kind() -> None:
    bridge = Bridge()
    for word, (name, names) in _HEADED.items():
        assert bridge.english_headed(word, names) == (name,), word


def test_the_scene_chooses_the_sense_of_a_compound_head() -> None:
    # 球根 names a bulb beside a radish and a trowel (the plant's), not the light bulb of a
    # bench with a lamp and a battery
    bridge = Bridge()
    garden = ["bulb", "radish", "trowel", "tray"]
    bench = ["bulb", "lamp", "battery", "switch", "tray"]
    assert bridge.english_headed("球根", ["bulb"], garden) == ("bulb",)
    assert bridge.english_headed("球根", ["bulb"], bench) == ()


def test_the_definition_saying_more_of_the_modifier_ranks_first() -> None:
    # 手术 "surgery", 外科 "surgery": the scalpel, "a thin straight surgical knife used in
    # dissection and surgery", before the lancet, "a surgical knife with a pointed ... blade"
    bridge = Bridge()
    for word in ("手术刀", "外科刀"):
        assert bridge.english_headed(word, ["lancet", "scalpel", "tray"]) == ("scalpel",), word


#: A supply room and a sewing corner (heldout19/21's kind) and things of our own: a compound
#: CC-CEDICT lacks whose head names no scene thing by kind, read in the things' definitions.
SUPPLY = "ampoule syringe scalpel swab tourniquet stethoscope splint lancet bin tray box"
SEWING = "spool button pincushion thimble scissors zipper bobbin box basket"
_DEFINED = {
    "止血带": ("tourniquet", SUPPLY.split()),  # "bandage that stops the flow of blood"
    "针插": ("pincushion", SEWING.split()),  # "a small stiff cushion into which pins are stuck"
    "开罐器": ("can_opener", ["can_opener", "knife", "cup", "box"]),  # "cutting cans open"
    "量雨器": ("rain_gauge", ["rain_gauge", "knife", "cup", "box"]),  # "to measure", rain gauge
    "开信刀": ("letter_opener", ["letter_opener", "knife", "box"]),  # "cut open ... letters"
    "熨衣板": ("ironing_board", ["ironing_board", "towel", "box"]),  # "for ironing clothes"
}


def test_a_compound_names_the_thing_its_characters_define() -> None:
    bridge = Bridge()
    for word, (name, names) in _DEFINED.items():
        assert bridge.english_defined(word, names) == (name,), word
        # and nothing when the scene lacks the thing: no other thing's definition says it
        assert bridge.english_defined(word, [n for n in names if n != name]) == (), word
    assert bridge.english_defined("信封", ["envelope"]) == ()  # a CEDICT word: its glosses


def test_a_defined_compound_names_the_scene_thing(zh: ChineseLanguage) -> None:
    supply = vocab(SUPPLY, "bin tray box", "yellow blue red white silver")
    p = zh.parse("把黄色的止血带放到托盘里", supply)
    assert p.obj is not None and (p.obj.name, p.obj.color, p.dest.name) == (
        "tourniquet",
        "yellow",
        "tray",
    )
    p = zh.parse("那个针插放盒子里", vocab(SEWING, "box basket", "red yellow"))
    assert p.obj is not None and p.obj.name == "pincushion"


def test_a_compound_head_names_a_thing_defined_as_its_gloss_is() -> None:
    # 针 "needle", "a sharp pointed implement": the lancet, "a surgical knife with a pointed
    # double-edged blade" (jieba's 采血 + 针); of our own, the awl, "a pointed tool for marking
    # surfaces or for punching small holes", and 刀 "knife", "has a pointed blade with a sharp
    # edge": the sickle, "an edge tool for cutting grass", and a flint arrowhead
    bridge = Bridge()
    assert bridge.english_headed("采血针", SUPPLY.split()) == ("lancet",)
    assert bridge.english_headed("采血针", ["syringe", "swab", "box"]) == ()  # none is pointed
    for word, name, names in (
        ("皮革针", "awl", ["awl", "hammer", "box"]),
        ("木工针", "awl", ["awl", "chisel", "box"]),
        ("割草刀", "sickle", ["sickle", "rake", "box"]),
        ("石刀", "arrowhead", ["arrowhead", "box"]),
    ):
        assert bridge.english_headed(word, names) == (name,), word
    # a size or a framing word ("used for") is no such feature: nothing "used" is a knife
    assert bridge.english_headed("厨房刀", ["spatula", "cup", "box"]) == ()


def test_a_word_said_back_unknown_and_the_noun_after_it_are_one_compound(
    zh: ChineseLanguage,
) -> None:
    # jieba cuts 采血 + 针; together they name the lancets, 针 alone no scene thing
    supply = vocab(SUPPLY, "bin tray box", "yellow blue red white silver")
    p = zh.parse("两个采血针都放蓝色托盘里", supply)
    assert p.obj is not None and (p.obj.name, p.qty, p.dest.name) == ("lancet", 2, "tray")
    p = zh.parse("三个采血针", supply)
    assert p.obj is not None and (p.obj.name, p.qty) == ("lancet", 3)
    # of our own: jieba's 割草 + 刀, the sickle
    p = zh.parse("把割草刀放进盒子", vocab("sickle rake box", "box", "red"))
    assert p.obj is not None and p.obj.name == "sickle"


def test_a_synonyms_word_jieba_cuts_apart_is_read_whole(zh: ChineseLanguage) -> None:
    # 矮人 "dwarf", WordNet's {gnome, dwarf}: jieba cuts 小矮人 into 小 + 矮 + 人; kept whole
    # on a table with a gnome, 小 is its size and 矮人 the gnome
    shed = vocab("gnome padlock sprayer bucket basket", "bucket basket", "red green")
    for said in ("把小矮人放到篮子里", "把那个矮人放到篮子里"):
        p = zh.parse(said, shed)
        assert p.obj is not None and p.obj.name == "gnome", said
        assert p.dest is not None and p.dest.name == "basket", said
    assert "矮人" in Bridge().synonym_words("gnome", ["gnome", "padlock"])
