"""Bad text: whatever a person (or a cat on the keyboard) types, the robot answers with a known
act, never crashes, and an intention only ever names objects of the scene."""

from __future__ import annotations

import typing

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sortbot.dialogue.reply import Act, Reply
from sortbot.dialogue.session import Session
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import SemanticMap, read_map
from tests.hostile.conftest import SCENE, sortbot

ACTS = set(typing.get_args(Act))
SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# Every digit and number class (Nd decimal, Nl letter-like, No other: ², ❽, ½, 〇, Ⅷ),
# control and format characters (Cc, Cf: ANSI escapes, BiDi overrides), and ordinary words.
digits = st.characters(categories=["Nd", "Nl", "No"])
controls = st.characters(categories=["Cc", "Cf"])
words = st.sampled_from(
    [
        "put", "the", "two", "small", "green", "apples", "into", "right", "basket", "no", "yes",
        "not", "instead", "and", "all", "left", "big", "red", "把", "两个", "苹果", "放到", "篮子",
        "里", "不", "是的", "右边", "{{7*7}}", "-2", "\x1b[31m", "right away", "❽", "三",
    ]
)  # fmt: skip
pieces = st.one_of(words, digits, controls, st.text(max_size=8), st.just(" "))
utterances = st.one_of(
    st.lists(pieces, max_size=25).map(" ".join),
    st.text(max_size=300),
    st.integers(1, 8).map(lambda n: "apple " * n * 50),  # very long lines
)


def check(reply: Reply, scene: SemanticMap) -> None:
    ids = {o.id for o in scene}
    assert reply.act in ACTS
    assert isinstance(reply.text, str) and reply.text.strip()
    if reply.intention is not None:
        assert set(reply.intention.objects) <= ids and reply.intention.to in ids
        assert reply.act in ("confirm", "execute")
    reply.to_json()  # serialisable, as contracts §2 says


@pytest.fixture(scope="module")
def scene() -> SemanticMap:
    return read_map(SCENE)


@pytest.fixture(scope="module", params=["en", "zh"])
def session_factory(request: pytest.FixtureRequest, scene: SemanticMap):  # type: ignore[no-untyped-def]
    language = load_language(request.param)
    cases = CaseBase.load(language)
    return lambda: Session(scene, language, cases, learn=False)


@SETTINGS
@given(turns=st.lists(utterances, min_size=1, max_size=3))
def test_any_text_gets_a_known_act(session_factory, scene: SemanticMap, turns: list[str]) -> None:  # type: ignore[no-untyped-def]
    session = session_factory()
    for text in turns:
        check(session.step(text), scene)
    check(session.step("yes"), scene)


def test_chat_reads_a_hostile_stream() -> None:
    # Invalid UTF-8 arrives as replacement characters; every line is a turn; exit 0.
    blob = "\x1b[2J\x00❽ apples\n" + "²³ into ½ basket\u202e\n" + "x" * 100_000 + "\nyes\n"
    for lang in ("en", "zh"):
        ran = sortbot(["chat", "--scene", str(SCENE), "--lang", lang, "--no-learn"], blob)
        assert ran.code == 0 and not ran.err, ran.err
        assert ran.out.count("Robot:") == 5
