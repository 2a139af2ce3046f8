"""PocketSphinx on synthesized speech: keywords of explanations, and answers right in meaning."""

from __future__ import annotations

import pytest

from parsec_tui.core.answers import parse_answer


class _Question:
    def __init__(self, kind, lifted_type=None, unit=None):
        self.kind, self.lifted_type, self.unit = kind, lifted_type, unit
        self.proposed = None
        self.node = None


@pytest.mark.parametrize("text,keywords", [
    ("keep the gripper away from the laptop", {"gripper", "away", "laptop"}),
    ("you spilled the water", {"spilled", "water"}),
    ("keep the mug level", {"mug", "level"}),
    ("move the bottle slowly", {"bottle", "slowly"}),
])
def test_explanation_keywords_survive_recognition(speech, speak, text, keywords):
    transcript = speech.transcribe_wav(speak(text), "free")
    assert transcript.engine == "pocketsphinx"
    heard = set(transcript.text.split())
    # noisy by nature: most, not all, of the words that matter must come through
    assert len(heard & keywords) >= max(1, len(keywords) - 1), transcript


@pytest.mark.parametrize("spoken,meaning", [
    ("yes", "yes"), ("yeah", "yes"), ("no", "no"), ("nope", "no"), ("not sure", "unsure"),
])
@pytest.mark.parametrize("voice", ["en-us", "en-gb"])
def test_yes_no_answers_are_right_in_meaning(speech, speak, spoken, meaning, voice):
    transcript = speech.transcribe_wav(speak(spoken, voice=voice), "yes_no")
    assert parse_answer(transcript.text, _Question("yes_no")).kind == meaning, transcript


# The pipeline on answers it gets right; bench.py measures the rate over more voices
# (it misses e.g. "ten" -> "two", "fifteen" -> "fifty", "a foot" -> "no" on espeak-ng speech).
@pytest.mark.parametrize("spoken,lifted,si", [
    ("thirty centimetres", "distance", 0.30),
    ("two feet", "distance", 0.6096),
    ("twenty degrees", "angle", 20.0),
    ("five centimetres per second", "speed", 0.05),
])
def test_value_answers_are_right_in_meaning(speech, speak, spoken, lifted, si):
    from parsec_tui.speech import mode_for

    question = _Question("value", lifted)
    transcript = speech.transcribe_wav(speak(spoken), mode_for(question))
    answer = parse_answer(transcript.text, question)
    assert answer.kind == "value" and answer.value == pytest.approx(si, rel=0.02), transcript


def test_unknown_mode_is_a_clear_error(speech, speak):
    from parsec_tui.speech import SpeechError

    with pytest.raises(SpeechError, match="unknown listening mode"):
        speech.transcribe_wav(speak("yes"), "shout")


def test_transcript_json_has_the_contract_fields(speech, speak):
    data = speech.transcribe_wav(speak("you spilled it"), "free").as_json()
    assert set(data) == {"text", "engine", "audio_seconds", "decode_seconds"}
    assert data["audio_seconds"] > 0.3 and data["decode_seconds"] >= 0
    answer = speech.transcribe_wav(speak("yes"), "yes_no").as_json()  # answers also say how sure
    assert set(answer) == {"text", "engine", "audio_seconds", "decode_seconds", "mode", "confident", "alternatives"}
    assert answer["confident"] is False  # a grammar alone always hears one of its phrases


def test_partial_grammar_paths_are_completed_to_an_answer():
    from parsec_tui.speech.engines import PocketSphinxEngine
    from parsec_tui.speech.vocabulary import load_domain_words

    snapper = PocketSphinxEngine(load_domain_words()).snappers["yes_no"]
    assert snapper.snap("not") in ("nope", "no", "not sure")
    assert snapper.snap("yes") == "yes"
    assert snapper.snap("") == ""


def test_mode_for_questions():
    from parsec_tui.speech import mode_for

    assert mode_for(None) == "free"
    assert mode_for(_Question("yes_no")) == "yes_no"
    assert mode_for(_Question("value", "angle")) == "value:angle"
    assert mode_for(_Question("value", None)) == "value"
