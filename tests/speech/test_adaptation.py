"""Domain words, generated corpus, LM + dictionary: fast, complete, and clear of the benchmark."""

from __future__ import annotations

from parsec_tui.speech.adaptation import build_adaptation, normalise
from bench.speech_data import EXPLANATIONS
from parsec_tui.speech.corpus import generate_sentences
from parsec_tui.speech.grammar import answer_jsgf, grammar_words, vosk_grammar
from parsec_tui.speech.vocabulary import load_domain_words


def test_domain_words_come_from_the_domain_file():
    words = load_domain_words()
    assert "cup" in words.objects["cup"] and "mug" in words.objects["cup"]
    assert "alex" in words.humans["alex"]
    assert "gripper" in words.robots["gripper"]
    assert "upright" in words.lifted["angle"]
    assert {"above", "below", "min_distance", "max_speed"} <= set(words.functions)
    assert {"thirty", "centimetres", "degrees", "foot"} <= words.all_words()


def test_domain_words_from_a_core_domain_include_its_vocabulary():
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario("handoff")
    words = load_domain_words(scenario.domain)
    assert "cup" in words.content_words()
    from parsec_tui.speech.vocabulary import words_of

    core_words = {w for item in scenario.domain.vocabulary() for w in words_of(item)}
    assert core_words <= words.all_words()


def test_corpus_is_generated_and_never_contains_benchmark_sentences():
    corpus = {normalise(s) for s in generate_sentences(load_domain_words(), count=4000)}
    assert len(corpus) > 1000
    assert not corpus & {normalise(s) for s in EXPLANATIONS}


def test_adaptation_covers_the_domain(tmp_path):
    # how fast it builds is the speech benchmark's business, not a test's
    adaptation = build_adaptation(load_domain_words(), directory=tmp_path)
    assert adaptation.lm_path.read_text().startswith("\\data\\") or "\\data\\" in adaptation.lm_path.read_text()[:200]
    assert {"cup", "bowl", "alex", "gripper", "upright", "centimetres"} <= adaptation.vocabulary
    # only words nobody can pronounce from the dictionary may be missing, and they are reported
    assert "cup" not in adaptation.missing
    assert grammar_words() <= adaptation.vocabulary


def test_answer_grammars_cover_the_answers():
    yes_no = answer_jsgf("yes_no")
    assert "nope" in yes_no and "not sure" in yes_no and "centimetres" not in yes_no
    value = answer_jsgf("value")
    assert "centimetres" in value and "degrees" in value and "foot" in value
    assert "thirty centimetres" in vosk_grammar("value")
