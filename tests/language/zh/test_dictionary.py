"""The compact jieba word table: same lookups as jieba's dict, cache round trip, bad caches."""

from __future__ import annotations

from pathlib import Path

import pytest

from sortbot.datafile import cache_files
from sortbot.language.zh.dictionary import Segmenter, _dump, _load, build_table, load_table

LINES = ["苹果 500 n", "苹 10 n", "青苹果 20 nz", "篮子 300 n", "右边 400 f", "的 9000 uj"]


def test_table_lookups() -> None:
    t = build_table(LINES)
    assert t.freq("苹果") == 500 and t.tag("苹果") == "n"
    assert t.freq("苹") == 10 and t.freq("篮") == 0
    assert t.has_prefix("青苹") and t.has_prefix("篮") and not t.has_prefix("香")
    assert t.tag("香蕉") is None
    assert t.total == sum(int(line.split()[1]) for line in LINES)


def test_cache_round_trip_and_stale_key() -> None:
    t = build_table(LINES)
    blob = _dump(t, "k1")
    back = _load(blob, "k1")
    assert back is not None and back.words == t.words and list(back.freqs) == list(t.freqs)
    assert back.tags == t.tags and back.tag_names == t.tag_names
    assert _load(blob, "k2") is None  # another jieba version: rebuilt
    assert _load(blob[: len(blob) // 2], "k1") is None  # truncated file
    assert _load(b"garbage", "k1") is None


def test_load_table_builds_then_reuses_cache(tmp_path: Path) -> None:
    load_table.cache_clear()
    try:
        first = load_table(tmp_path)
        (table,) = cache_files(tmp_path / "dict.table")
        load_table.cache_clear()
        table.write_bytes(b"corrupt")
        again = load_table(tmp_path)  # a damaged cache is rebuilt, not fatal
        assert again.words == first.words
    finally:
        load_table.cache_clear()


def test_segmenter_user_words_are_per_instance() -> None:
    t = build_table([*LINES, "小 800 a", "绿 100 a"])
    plain = Segmenter(t, {})
    custom = Segmenter(t, {"小绿": "x"}, {"小绿": "a"})
    assert [w for w, _ in custom.cut("小绿苹果")] == ["小绿", "苹果"]
    assert ("小绿", "a") in custom.cut("小绿苹果")
    assert custom._tokenizer.FREQ["小绿"] > 0
    assert plain._tokenizer.FREQ["小绿"] == 0  # one instance's user words never leak
    assert plain.cut("右边的篮子") == [("右边", "f"), ("的", "uj"), ("篮子", "n")]


def test_bad_dictionary_line() -> None:
    with pytest.raises(ValueError, match="not a jieba entry"):
        build_table(["苹果 lots n"])


def test_a_barred_word_is_segmented_as_if_the_table_lacked_it() -> None:
    """那朵红 (a name from a novel) is never cut out: 那朵 + 红色, also in a scene's copy."""
    t = build_table(["那朵红 5000 nr", "那 900 r", "朵 50 q", "红色 10 a", "色 10 n", "的 9000 uj"])
    plain = Segmenter(t, {})
    barred = Segmenter(t, {}, barred=["那朵红"])
    assert plain.cut("那朵红色的")[0][0] == "那朵红"
    # 那朵 is jieba's guess of the two single characters (the tagger cuts it apart)
    assert [w for w, _ in barred.cut("那朵红色的")] == ["那朵", "红色", "的"]
    assert [w for w, _ in barred.with_units(["蓝色"]).cut("那朵红色的")] == ["那朵", "红色", "的"]
