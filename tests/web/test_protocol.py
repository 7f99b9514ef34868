from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sortbot.dialogue.reply import Explanation, Reply
from sortbot.web.page import UI_KEYS, load_phrases, render_index
from sortbot.web.protocol import Hear, Refusal, Say, parse_client, reply_message
from sortbot.web.security import MAX_TEXT_BYTES, MAX_TURN_CHARS


def test_a_spoken_turn_is_whole_samples_of_sane_length() -> None:
    assert parse_client(b"\x01\x00" * 16_000) == Hear(b"\x01\x00" * 16_000)
    for raw in (b"\x01\x00" * 100, b"\x01" * 16_001):
        with pytest.raises(Refusal):
            parse_client(raw)


def test_a_turn_is_parsed_and_normalised() -> None:
    assert parse_client(json.dumps({"type": "say", "text": "two\n\tapples "})) == Say("two apples")


@pytest.mark.parametrize(
    ("raw", "kind"),
    [
        ("not json", "malformed"),
        ("[1, 2]", "malformed"),
        ('{"type": "shout", "text": "hi"}', "malformed"),
        ('{"type": "say", "text": 3}', "malformed"),
        ('{"type": "say", "text": "   "}', "empty"),
        (json.dumps({"type": "say", "text": "a" * (MAX_TURN_CHARS + 1)}), "too_long"),
        ("x" * (MAX_TEXT_BYTES + 1), "too_long"),
        (b"\x00\x01" * 16_000 * 13, "too_long"),  # 13 s of audio
        ("[" * 100_000, "too_long"),
        (b"\x00\x01", "malformed"),
    ],
)
def test_bad_messages_are_refused_by_kind(raw: str | bytes, kind: str) -> None:
    with pytest.raises(Refusal) as err:
        parse_client(raw)
    assert err.value.kind == kind


@given(st.one_of(st.text(max_size=300), st.binary(max_size=50)))
def test_any_input_is_a_turn_or_a_refusal(raw: str | bytes) -> None:
    try:
        say = parse_client(raw)
    except Refusal:
        return
    assert isinstance(say, Say) and say.text and len(say.text) <= MAX_TURN_CHARS


def test_reply_carries_the_reasoning_trace() -> None:
    e = Explanation("case-3", 0.82, "sort", (("Obj_color", "green"),), 1.0, ("Des_name",), ("n",))
    m = reply_message(4, Reply("Which basket?", "ask", ("Des_name",), explanation=e), 12.5)
    assert m["reply"]["act"] == "ask" and m["reply"]["slots"] == ["Des_name"]
    assert m["trace"] == {
        "case": "case-3",
        "similarity": 0.82,
        "topic": "sort",
        "filled": [["Obj_color", "green"]],
        "map_match": 1.0,
        "missing": ["Des_name"],
        "notes": ["n"],
    }
    assert m["t"] == 12500.0


@pytest.mark.parametrize("lang", ["en", "zh"])
def test_the_page_speaks_the_session_language(lang: str) -> None:
    book = load_phrases(lang)
    page = render_index(book, lang)
    assert f'<html lang="{lang}">' in page
    assert "{{" not in page
    assert book.say("conversation") in page
    ui = json.loads(page.split('id="ui">', 1)[1].split("</script>", 1)[0])
    assert set(ui) == set(UI_KEYS)


def test_phrases_are_escaped_in_the_page(tmp_path: object) -> None:
    book = load_phrases("en")
    book._templates["title"] = "<script>alert(1)</script>"  # a hostile phrasebook entry
    page = render_index(book, "en")
    assert "<script>alert(1)</script>" not in page
    assert "&lt;script&gt;" in page and "\\u003cscript>" in page
