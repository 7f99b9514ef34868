from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot.speech.ngram import BOS, EOS, to_arpa, train

WORDS = st.sampled_from(["put", "the", "apple", "in", "basket", "red", "two", "yes"])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.lists(WORDS, min_size=1, max_size=6), min_size=1, max_size=8), st.data())
def test_every_history_gives_a_distribution(
    sentences: list[list[str]], data: st.DataObject
) -> None:
    bg = {"hello": 0.5, "world": 0.3, "apple": 0.2}
    m = train(sentences, bg, 0.1)
    vocab = sorted(m.vocabulary | {EOS})
    seen = [tuple(s) for s in sentences]
    sent = data.draw(st.sampled_from(seen))
    for i in range(len(sent) + 1):
        hist = [BOS, *sent][max(0, i - 1) : i + 1]
        total = sum(m.p(w, hist) for w in vocab)
        assert abs(total - 1.0) < 1e-9


def test_background_words_have_a_path_but_domain_words_win() -> None:
    m = train([["put", "the", "apple"]], {"football": 1.0, "apple": 1.0}, 0.05)
    assert 0 < m.p("football", [BOS]) < m.p("put", [BOS])
    arpa = to_arpa(m)
    assert "\\1-grams:" in arpa and "football" in arpa and arpa.rstrip().endswith("\\end\\")
