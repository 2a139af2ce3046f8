"""Whisper tiny.en (faster-whisper, offline): explanations, answers and their confidence, the
repetition guard, spoken-word normalisation. Keywords and meanings are asserted, not exact text."""

from __future__ import annotations

import json

import pytest

from parsec_tui.speech.answers import fuse_readings, meaning, sound_alike
from parsec_tui.speech.engines import collapse_repeats, repetitive
from parsec_tui.speech.spoken_text import spoken_words


@pytest.mark.parametrize("written, spoken", [
    ("Keep at least 30cm away from Alex.", "keep at least thirty centimetres away from alex"),
    ("1.5 m", "one point five metres"),
    ("1,5 m", "one point five metres"),  # a decimal comma, never "five metres"
    ("1,500 mm", "one thousand five hundred millimetres"),
    ("Tilt it 20° at most!", "tilt it twenty degrees at most"),
    ("25 cm/s", "twenty five centimetres per second"),
    ("Forty-five degrees.", "forty five degrees"),
    ("put 2 in the bowl", "put two in the bowl"),  # "in" after a number is no unit
])
def test_whisper_text_becomes_the_spoken_words_the_dialogue_reads(written, spoken):
    assert spoken_words(written) == spoken


def test_spoken_decimals_keep_their_meaning_through_normalisation():
    assert meaning(spoken_words("1.5 m"), "value:distance") == ("value", 1.5)
    assert meaning(spoken_words("0.25 metres"), "value:distance") == ("value", 0.25)


@pytest.mark.parametrize("text, loops", [
    ("ten ten ten ten ten", True), ("ten centimetres ten centimetres ten centimetres", True),
    ("no no no", False), ("whoa whoa way too close", False), ("keep the cup upright", False),
])
def test_repetition_is_detected(text, loops):
    assert repetitive(text) is loops


def test_repeats_collapse_to_one_copy():
    assert collapse_repeats("ten ten ten ten") == "ten"
    assert collapse_repeats("keep away keep away keep away from alex") == "keep away from alex"


def test_fusion_is_sure_only_when_the_readings_agree():
    text, sure, alternatives = fuse_readings("thirty centimetres", True, ["thirty centimetres"], "value:distance")
    assert (text, sure) == ("thirty centimetres", True)
    text, sure, alternatives = fuse_readings("thirteen centimetres", True, ["thirty centimetres"], "value:distance")
    assert not sure and alternatives[0] == "thirty centimetres"
    text, sure, _ = fuse_readings("thirty centimetres", False, ["thirty centimetres"], "value:distance")
    assert not sure  # Whisper itself unsure
    # a garbled free reading gives way to the grammar's, and is never sure
    text, sure, _ = fuse_readings("thirsty cent metres of", True, ["thirty centimetres"], "value:distance")
    assert text == "thirty centimetres" and not sure


def test_teen_and_ty_are_offered_as_each_others_alternative():
    assert sound_alike("fifteen degrees") == "fifty degrees"
    assert sound_alike("forty degrees") == "fourteen degrees"
    assert sound_alike("forty five degrees") is None  # "forty five" has no "-teen" twin
    _, _, alternatives = fuse_readings("fifteen degrees", False, ["fifteen degrees"], "value:angle")
    assert "fifty degrees" in alternatives


@pytest.mark.slow
def test_whisper_hears_an_explanation(whisper_speech, speak):
    t = whisper_speech.transcribe_wav(speak("keep the cup upright and stay away from alex"))
    assert t.engine == "whisper"
    assert len({"cup", "upright", "away", "alex"} & set(t.text.split())) >= 3, t.text
    # the engine runs in the speech process, told never to reach for a model hub
    pid = whisper_speech.start().pid
    assert b"HF_HUB_OFFLINE=1" in open(f"/proc/{pid}/environ", "rb").read().split(b"\0")


@pytest.mark.slow
def test_whisper_hears_answers_in_the_question_context(whisper_speech, speak):
    t = whisper_speech.transcribe_wav(speak("yes"), "yes_no", "Should I keep the cup upright?")
    assert meaning(t.text, "yes_no") == ("yes",)
    t = whisper_speech.transcribe_wav(speak("one point five metres"), "value:distance",
                                      "How far should the arm stay from Alex, at least?")
    assert meaning(t.text, "value:distance") == ("value", 1.5)


@pytest.mark.slow
def test_transcribe_names_whisper(whisper_speech, speak, capsys):
    from parsec_tui.cli import main

    assert main(["transcribe", str(speak("stay away from alex")), "--engine", "whisper", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["engine"] == "whisper" and "alex" in data["text"]
    assert main(["transcribe", str(speak("no")), "--engine", "whisper", "--mode", "yes_no"]) == 0
    err = capsys.readouterr().err
    assert "whisper" in err  # the engine that heard it is named


def test_a_bad_whisper_model_dir_is_a_clear_error(tmp_path):
    from parsec_tui.speech import SpeechError
    from parsec_tui.speech.engines import WhisperEngine, whisper_model_dir

    if whisper_model_dir() is None:
        pytest.skip("faster-whisper not installed")
    (tmp_path / "model.bin").write_bytes(b"not a model")
    with pytest.raises(SpeechError, match="could not load"):
        WhisperEngine(model_dir=tmp_path)


def test_a_grammar_disagreeing_with_a_phrase_it_cannot_say_is_no_evidence():
    # "i think so" is no phrase of the yes/no grammar: its "no" cannot count against it
    text, sure, _ = fuse_readings("i think so", True, ["i think so"], "yes_no", grammar="no")
    assert (text, sure) == ("i think so", True)
    # "yeah" is one of its phrases: then its "no" is a real disagreement
    text, sure, alternatives = fuse_readings("yeah", True, ["yeah"], "yes_no", grammar="no")
    assert not sure and alternatives == ["no"]
    assert not fuse_readings("i think so", True, ["i think so"], "yes_no", grammar="no", rules=frozenset())[1]


def test_two_other_recognisers_agreeing_are_sure_when_whisper_heard_no_answer():
    text, sure, _ = fuse_readings("and degrees", True, ["ten degrees"], "value:angle", grammar="ten degrees")
    assert (text, sure) == ("ten degrees", True)
    # one of them means something else: asked back
    text, sure, _ = fuse_readings("and degrees", True, ["twenty degrees"], "value:angle", grammar="ten degrees")
    assert not sure
    # Whisper heard another answer: never overruled into sureness
    text, sure, _ = fuse_readings("seven degrees", True, ["seventy degrees"], "value:angle", grammar="seventy degrees")
    assert text == "seven degrees" and not sure
