"""Feedback processing (III-C) against the real WordNet 3.0."""

from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer, normalise

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scorer():
    return FeedbackScorer(load_domain(ROOT / "scenarios/domains/kitchen.yaml"))


def test_normalise_expands_contractions_and_drops_punctuation():
    assert normalise("Don't tip the CUP's handle!") == ["do", "not", "tip", "the", "cup", "handle"]
    assert normalise("You're too close, it's bad") == ["you", "are", "too", "close", "it", "bad"]


def test_exact_words_score_one_through_their_lemmas(scorer):
    s = scorer.score("The mugs were tilted")
    assert s["cup"] == 1.0  # mugs -> mug ∈ E(cup)
    assert s["angle"] == 1.0  # tilted -> tilt ∈ E(angle)


def test_domain_words_survive_the_stop_word_list(scorer):
    # "me" and "over" are English stop words, but the domain lists them in E.
    assert "me" in scorer.content_words("too close to me")
    assert scorer.score("too close to me")["alex"] == 1.0
    assert "the" not in scorer.content_words("the cup")


def test_wordnet_similarity_finds_unlisted_words(scorer):
    # "tumbler" (a drinking glass) is in no E list; WordNet relates it to the cup's N.
    s = scorer.score("the tumbler")
    assert 0.8 <= s["cup"] < 1.0
    assert s.evidence["cup"] == "tumbler"


def test_unrelated_words_score_zero_under_the_threshold(scorer):
    s = scorer.score("yesterday was a holiday")
    assert all(v == 0.0 for v in s.values.values())
    assert set(s.unknown) == {"yesterday", "holiday"}


def test_empty_and_nonsense_explanations_score_nothing(scorer):
    assert scorer.score("").values == {}
    assert scorer.score("qwzx blorf !!!").values == {}


@pytest.mark.parametrize("old, new, words", [
    ("similar: [cup.n.01, mug.n.04", "similar: [cup.n.99, mug.n.04", "'cup.n.99' is not a WordNet 3.0 synset"),
    ("similar: [cup.n.01, mug.n.04", "similar: [cupp, mug.n.04", "'cupp' is not a word WordNet knows"),
])
def test_a_similar_word_wordnet_lacks_is_a_file_error_at_its_line(tmp_path, scorer, old, new, words):
    # a typo in N used to be skipped silently, so the value just never scored
    from parsec_tui.yamlio import FileError

    text = (ROOT / "scenarios/domains/kitchen.yaml").read_text()
    assert old in text
    path = tmp_path / "kitchen.yaml"
    path.write_text(text.replace(old, new, 1))
    line = next(i for i, l in enumerate(path.read_text().splitlines(), 1) if new in l)
    typo = FeedbackScorer(load_domain(path), wordnet=scorer.wn)
    with pytest.raises(FileError) as err:
        typo.score("the tumbler spilled")  # a word that needs WordNet, not an exact match
    message = str(err.value)
    assert words in message and f"line {line}" in message
    assert "field 'types.objects.values.cup.similar'" in message
