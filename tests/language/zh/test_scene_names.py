"""A scene's own Chinese names segment as units, whatever jieba's frequencies say (issue 9)."""

from __future__ import annotations

from tests.language.zh.conftest import vocab

from sortbot.language.base import Vocabulary
from sortbot.language.bridge import Bridge
from sortbot.language.cedict import build_index, parse_entries
from sortbot.language.zh import ChineseLanguage
from sortbot.language.zh.dictionary import Segmenter, build_table

#: A snack table with Chinese-valued names jieba cuts apart: 毛毡球 (毛毡 + 球),
#: 肉松卷 (肉松 + 卷放 before a verb), 牛角面包 (牛角 + 面包).
SNACKS = vocab("毛毡球 肉松卷 牛角面包 盘子 篮子", "盘子 篮子")


def words(zh: ChineseLanguage, text: str) -> list[str]:
    return [t.text for t in zh._tagger_for(SNACKS).tokens(text)]


def test_without_the_scene_jieba_cuts_the_names(zh: ChineseLanguage) -> None:
    """The failure the scene tagger fixes (if jieba ever learns these words, pick others)."""
    assert "毛毡球" not in [t.text for t in zh.tokens("蓝色毛毡球")]
    assert "肉松卷" not in [t.text for t in zh.tokens("肉松卷放盘子上")]


def test_scene_names_stay_whole_inside_longer_runs(zh: ChineseLanguage) -> None:
    assert words(zh, "蓝色毛毡球") == ["蓝色", "毛毡球"]
    assert words(zh, "肉松卷放盘子上") == ["肉松卷", "放", "盘子", "上"]
    assert words(zh, "把牛角面包放到篮子里") == ["把", "牛角面包", "放到", "篮子", "里"]
    assert words(zh, "毛毡球，红色的。")[0] == "毛毡球"


def test_parse_finds_the_scene_names(zh: ChineseLanguage) -> None:
    p = zh.parse("肉松卷放盘子上", SNACKS)
    assert (p.obj.name, p.dest.name, p.unknown) == ("肉松卷", "盘子", ())
    p = zh.parse("把两个粉色的毛毡球都放到篮子里", SNACKS)
    assert (p.obj.name, p.obj.color, p.qty, p.dest.name) == ("毛毡球", "pink", 2, "篮子")


def test_names_of_another_scene_do_not_leak(zh: ChineseLanguage) -> None:
    """The units belong to the scene: on a table without 肉松卷 jieba's split stands."""
    other = vocab("苹果 盘子", "盘子")
    assert "肉松卷" not in [t.text for t in zh._tagger_for(other).tokens("肉松卷放盘子上")]
    assert words(zh, "肉松卷放盘子上")[0] == "肉松卷"


def test_segmenter_units_beat_a_frequent_split() -> None:
    """A unit wins over pieces the table rates far higher, and across its own edges."""
    table = build_table(["红 900 a", "豆 800 n", "红豆 5 n", "豆沙 900 n", "沙 10 n", "包 700 n"])
    seg = Segmenter(table, {})
    assert [w for w, _ in seg.cut("红豆沙包")] != ["红豆沙包"]
    unit = seg.with_units(["红豆沙包", "x"])
    assert unit.cut("红豆沙包") == [("红豆沙包", "n")]
    assert [w for w, _ in unit.cut("红红豆沙包")] == ["红", "红豆沙包"]
    assert [w for w, _ in seg.cut("红豆沙包")] != ["红豆沙包"]  # the original is unchanged


def test_a_chinese_synonym_of_a_scene_name_means_it(zh: ChineseLanguage) -> None:
    """A word CC-CEDICT gives the scene name's main sense names it (松果 and 松球 "pine cone";
    铁锹 "spade; shovel" and 铲子 "shovel; spade; ...")."""
    garden = vocab("松球 铲子 禾苗 篮子", "篮子")
    assert zh.parse("把松果放到篮子里", garden).obj.name == "松球"
    assert zh.parse("拿那把铁锹", garden).obj.name == "铲子"
    assert zh.parse("把两棵秧苗放到篮子里", garden).obj.name == "禾苗"


def test_a_synonym_jieba_lacks_is_one_word_on_the_scene(zh: ChineseLanguage) -> None:
    """牛角面包 (CEDICT: "croissant", as for 羊角包) is one word where the map
    has a 羊角包, and names it."""
    bakery = vocab("羊角包 盘子", "盘子")
    assert "牛角面包" in [t.text for t in zh._tagger_for(bakery).tokens("牛角面包放盘子上")]
    p = zh.parse("牛角面包放盘子上", bakery)
    assert (p.obj.name, p.dest.name) == ("羊角包", "盘子")


def test_synonymy_needs_the_main_sense_of_one_side() -> None:
    """Made-up entries: 甲物 and 乙物 share only a minor sense (no synonyms); 丙物's main
    sense is a minor one of 甲物 (synonyms, either way round)."""
    lines = [
        "甲物 甲物 [jia3 wu4] /bucket/can/",
        "乙物 乙物 [yi3 wu4] /jar/can/",
        "丙物 丙物 [bing3 wu4] /can/",
    ]
    index = build_index(parse_entries(lines), lambda w: 0)
    bridge = Bridge(index=lambda: index, wordnet=lambda: None)
    assert bridge.synonyms("甲物", ["乙物", "丙物", "甲物"]) == ("丙物",)
    assert bridge.synonyms("乙物", ["甲物"]) == ()
    assert bridge.synonyms("丙物", ["乙物", "甲物"]) == ("乙物", "甲物")
    assert bridge.synonyms("丁物", ["甲物"]) == ()  # no entry


def test_a_main_sense_the_other_has_beside_its_own_is_no_synonymy() -> None:
    """Made-up entries: 戊器's main sense is a minor one of 己器, whose own main sense 戊器
    lacks (a measuring cup is no cylinder); 庚器 and 辛器 each have the other's main sense."""
    lines = [
        "戊器 戊器 [wu4 qi4] /graduated cylinder/volumetric cylinder/",
        "己器 己器 [ji3 qi4] /measuring cup/graduated cylinder/",
        "庚器 庚器 [geng1 qi4] /spade/shovel/",
        "辛器 辛器 [xin1 qi4] /shovel/spade/trowel/",
    ]
    index = build_index(parse_entries(lines), lambda w: 0)
    bridge = Bridge(index=lambda: index, wordnet=lambda: None)
    assert bridge.synonyms("己器", ["戊器"]) == ()
    assert bridge.synonyms("戊器", ["己器"]) == ()
    assert bridge.synonyms("庚器", ["辛器", "戊器"]) == ("辛器",)


def test_chinese_words_of_english_scene_names_stay_whole(zh: ChineseLanguage) -> None:
    """On an English-valued table the CC-CEDICT words for its names are units too (刨丝器
    "grater", jieba: 刨 + 丝器), and a one-character one splits jieba's guess (鸭放)."""
    kitchen = vocab("grater duck peeler box", "box")
    assert words_of(zh, kitchen, "把刨丝器放到盒子里") == ["把", "刨丝器", "放到", "盒子", "里"]
    assert words_of(zh, kitchen, "鸭放盒子里")[:2] == ["鸭", "放"]
    assert zh.parse("两个刨丝器放盒子", kitchen).obj.name == "grater"
    other = vocab("apple box", "box")
    assert "刨丝器" not in words_of(zh, other, "把刨丝器放到盒子里")


def test_a_gloss_that_is_a_category_of_scene_names(zh: ChineseLanguage) -> None:
    """药瓶 "medicine bottle" (WordNet lacks it: its head, bottle) covers the flask and the
    jug, both bottles in WordNet, and names the flask where it is the only bottle; 体温计
    "thermometer" is above none of them and names nothing."""
    bottles = vocab("sneaker flask jug box", "box")
    ref = zh._resolver.resolve("药瓶", bottles)
    assert ref is not None and ref.kind == "category" and ref.names == {"flask", "jug"}
    ref = zh._resolver.resolve("药瓶", vocab("sneaker flask box", "box"))
    assert ref is not None and ref.names == {"flask"}
    ref = zh._resolver.resolve("体温计", bottles)
    assert ref is None or ref.kind == "unknown"


def words_of(zh: ChineseLanguage, scene: Vocabulary, text: str) -> list[str]:
    return [t.text for t in zh._tagger_for(scene).tokens(text)]


def test_everyday_words_of_craft_and_laundry_things(zh: ChineseLanguage) -> None:
    """The lexicon's words that CC-CEDICT lacks or glosses otherwise: 夹子 is a clothes peg on
    a washing line (and a clip on a desk), 亮片 glitter, 毛球/绒球 a pompom, 便签本 a notepad."""
    line = vocab("peg towel basket", "basket")
    assert zh.parse("两个绿夹子放篮子里", line).obj.name == "peg"
    assert zh.parse("夹子放篮子里", vocab("clip ruler basket", "basket")).obj.name == "clip"
    crafts = vocab("glitter pompom notepad box", "box")
    p = zh.parse("把那瓶金色的亮片放进盒子", crafts)
    assert (p.obj.name, p.obj.color, p.qty) == ("glitter", "gold", 1)
    assert zh.parse("小绒球给我放盒子里", crafts).obj.name == "pompom"
    assert zh.parse("黄色的便签本放盒子", crafts).obj.name == "notepad"


def test_a_lexicon_word_is_no_category_over_another_thing(zh: ChineseLanguage) -> None:
    """积木 is the lexicon's block (cube); WordNet files a die under cube, but blocks are no
    dice: on a table of dice 积木 is missing. 回形针 (paperclip) is a kind of clip: the clip."""
    dice = vocab("die top box", "box")
    ref = zh._resolver.resolve("积木", dice)
    assert ref is not None and ref.kind == "unknown"
    ref = zh._resolver.resolve("回形针", vocab("clip die box", "box"))
    assert ref is not None and ref.names == {"clip"}


def test_a_shape_measure_after_a_name_is_part_of_it(zh: ChineseLanguage) -> None:
    """纱布卷 (a roll of gauze), 黏土块 (a lump of clay), 巧克力块 are the gauze, the clay,
    the chocolate, on an English-valued table; on a Chinese-valued one with 绷带卷 the bare 绷带 names
    it. A vessel after a name is the vessel: 茶杯 is no tea, 酒瓶 no wine."""
    first_aid = vocab("gauze clay chocolate cup bottle tea box", "box")
    for word, name in (("纱布卷", "gauze"), ("黏土块", "clay"), ("巧克力块", "chocolate")):
        ref = zh._resolver.resolve(word, first_aid)
        assert ref is not None and ref.names == {name}, (word, ref)
    assert zh.parse("把那个白色的纱布卷放进盒子", first_aid).obj.name == "gauze"
    for word in ("茶杯", "酒瓶"):
        ref = zh._resolver.resolve(word, first_aid)
        assert ref is not None and ref.names != {"tea"}, (word, ref)
    own = vocab("绷带卷 药片 盒子", "盒子")
    assert zh.parse("两个绷带都放盒子里", own).obj.name == "绷带卷"


def test_a_word_whose_own_gloss_is_a_narrower_scene_thing_names_it(zh: ChineseLanguage) -> None:
    """The lexicon files 碟子 under plate, CC-CEDICT glosses it "saucer", and WordNet files a
    saucer under plate: beside a plate and saucers 碟子 is the saucers; with only a plate it is
    still the plate. 勺子 "scoop" stays the spoon beside a scoop (a scoop is no spoon)."""
    crockery = vocab("plate saucer spoon scoop box", "box")
    ref = zh._resolver.resolve("碟子", crockery)
    assert ref is not None and ref.names == {"saucer"}, ref
    assert zh.parse("把两个碟子放进盒子", crockery).obj.name == "saucer"
    ref = zh._resolver.resolve("盘子", crockery)
    assert ref is not None and ref.names == {"plate"}, ref
    ref = zh._resolver.resolve("碟子", vocab("plate spoon box", "box"))
    assert ref is not None and ref.names == {"plate"}, ref
    ref = zh._resolver.resolve("勺子", crockery)
    assert ref is not None and ref.names == {"spoon"}, ref
