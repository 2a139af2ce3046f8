"""Feedback processing (III-C) against the real WordNet 3.0."""

from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.text import words

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scorer():
    return FeedbackScorer(load_domain(ROOT / "scenarios/domains/kitchen.yaml"))


def test_words_expand_contractions_and_drop_punctuation():
    assert words("Don't tip the CUP's handle!") == ["do", "not", "tip", "the", "cup", "handle"]
    assert words("You're too close, it's bad") == ["you", "are", "too", "close", "it", "bad"]
    # one table for every reader: the answer reader's negations too
    assert words("dont tip it, it cannot spill") == ["do", "not", "tip", "it", "it", "can", "not", "spill"]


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


# ---------------------------------------------------------------- phrases and negation

PHRASES = """\
name: phrases
types:
  objects:
    noun: one of the objects
    values:
      cup: {label: the cup, exact: [cup]}
  humans:
    noun: a person
    values:
      alex: {label: Alex, exact: [me, arm]}
  distance:
    kind: lifted
    unit: m
    exact: [distance, close, keep clear, "at arm's length", "keep one's distance"]
  angle:
    kind: lifted
    unit: deg
    exact: [tilt, wrong side up]
functions:
  - name: upright
    params: [objects, angle]
    question: Should I keep {0} upright?
    followup: How far may {0} tilt?
    render: keep {0} upright
"""


@pytest.fixture(scope="module")
def phrase_scorer(scorer):
    from parsec_tui.core.domain import domain_from_doc
    from parsec_tui.yamlio import parse_yaml

    return FeedbackScorer(domain_from_doc(parse_yaml(PHRASES, "phrases.yaml")), wordnet=scorer.wn)


@pytest.mark.parametrize("text, element", [
    ("keep clear of me", "distance"),
    ("you kept clear of the cup", "distance"),  # through the lemmas
    ("hold it at an arm's length", "distance"),  # a determiner inside is stepped over
    ("keep your distance", "distance"),  # WordNet's "one's" is any possessive
    ("the cup was the wrong side up", "angle"),
    ("the cup was wrong side up", "angle"),  # the phrase's own article may be left out
])
def test_a_phrase_scores_its_element(phrase_scorer, text, element):
    s = phrase_scorer.score(text)
    assert s[element] == 1.0
    assert " " in s.evidence[element]  # the phrase, not one of its words


def test_the_words_of_a_phrase_are_not_scored_again(phrase_scorer):
    # "arm" names Alex in this domain, but "at arm's length" is a distance
    s = phrase_scorer.score("hold the cup at arm's length")
    assert s["distance"] == 1.0 and s["alex"] == 0.0
    assert s.phrases == ("at arm length",)
    assert phrase_scorer.score("my arm")["alex"] == 1.0


def test_a_phrase_needs_its_words_in_order(phrase_scorer):
    assert phrase_scorer.score("clear the table and keep it")["distance"] == 0.0


@pytest.mark.parametrize("negated, plain", [
    ("don't tilt the cup", "tilt the cup"),
    ("dont tilt the cup", "tilt the cup"),
    ("do not keep clear of me", "keep clear of me"),
    ("you cant get so close", "you get so close"),  # "cant" is also a WordNet tilt
    ("it wasnt upright", "it upright"),
])
def test_negation_does_not_change_what_is_meant(scorer, phrase_scorer, negated, plain):
    for s in (scorer, phrase_scorer):
        assert s.score(negated).values == s.score(plain).values


def test_negations_in_the_corpus_never_change_the_scores(scorer):
    import re

    from parsec_tui.evaluation.corpus import load_corpus

    negator = re.compile(r"\b(do not|don't|dont|not|never|no)\b\s*", re.I)
    checked = 0
    for task in ("handoff", "pouring", "cleaning"):
        for e in load_corpus(ROOT / f"scenarios/explanations/{task}.txt"):
            if negator.search(e.text):
                checked += 1
                assert scorer.score(e.text).values == scorer.score(negator.sub("", e.text)).values, e.text
    assert checked >= 10


# ---------------------------------------------------------------- which element a word names


def test_a_word_supports_the_value_it_names_best(scorer):
    s = scorer.score("keep the cup upright")
    assert s["cup"] == 1.0 and s["angle"] == 1.0
    # plate 0.95 and bowl 0.93 under Wu-Palmer: not what "cup" names
    assert s["plate"] == s["bowl"] == 0.0
    assert s["objects"] > 0.9  # types choose apart from values: a cup is an object
    everyone = FeedbackScorer(scorer.domain, assign="all", wordnet=scorer.wn).score("keep the cup upright")
    assert everyone["plate"] >= 0.9 and everyone["bowl"] >= 0.9


def test_a_word_that_names_two_elements_equally_supports_both(scorer):
    s = scorer.score("you were too close to the person")
    assert s["humans"] == 1.0 and s["alex"] == 1.0  # "person": the type exactly, Alex by his N


def test_one_choice_over_all_of_d_lets_a_value_explain_its_type_away(scorer):
    s = FeedbackScorer(scorer.domain, assign="best", wordnet=scorer.wn).score("the cup")
    assert s["cup"] == 1.0 and s["objects"] == 0.0 and s["plate"] == 0.0


def test_a_thing_is_named_by_a_noun(scorer):
    assert scorer.score("keep its opening facing up")["alex_head"] == 0.0  # the verb "face"
    assert scorer.score("my face")["alex_head"] == 1.0
    assert scorer.score("both faces")["alex_head"] == 1.0


def test_a_word_is_read_in_its_most_frequent_senses(scorer):
    # WordNet lists every noun sense first; "hold" as a noun is a grip (the gripper)
    assert scorer.score("hold it")["gripper"] == 0.0
    old = FeedbackScorer(scorer.domain, sense_order="wordnet", things_as_nouns=False, wordnet=scorer.wn)
    assert old._senses("hold")[0].pos() == "n"
    assert scorer._senses("hold")[0].pos() == "v"
