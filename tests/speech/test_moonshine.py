"""Moonshine tiny-en (free English) fused with PocketSphinx's answer grammar."""

from __future__ import annotations

import json

import pytest

from parsec_tui.speech import FakeAudioSource, ModelDirError
from parsec_tui.speech.answers import fuse_answer, meaning, well_formed


def test_an_explanation_keeps_its_content_words(moonshine_speech, speak):
    t = moonshine_speech.transcribe_wav(speak("you poured the water onto the table instead of the bowl"))
    assert t.engine == "moonshine"
    assert {"poured", "table", "instead"} <= set(t.text.split())


@pytest.mark.parametrize("said,mode,means", [
    ("yes", "yes_no", ("yes",)), ("no", "yes_no", ("no",)),
    ("ten degrees", "value:angle", ("value", 10.0)),
    ("twenty five centimetres", "value:distance", ("value", 0.25)),
])
def test_answers_mean_what_was_said(moonshine_speech, speak, said, mode, means):
    t = moonshine_speech.transcribe_wav(speak(said), mode)
    assert meaning(t.text, mode) == means


def test_push_to_talk_and_listen_work_with_moonshine(moonshine_speech, speak):
    states = []
    t = moonshine_speech.listen("free", on_state=states.append,
                                source=FakeAudioSource(speak("hold the glass level")))
    assert states == ["listening", "decoding", "done"] and {"glass", "level"} <= set(t.text.split())


def test_transcribe_command_with_moonshine(moonshine_speech, speak, capsys):
    from parsec_tui.cli import main

    assert main(["transcribe", str(speak("you came way too close to me")), "--engine", "moonshine", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["engine"] == "moonshine" and "close" in data["text"]


def test_default_engine_prefers_a_set_vosk_model_then_whisper_then_moonshine(monkeypatch, tmp_path):
    from parsec_tui.speech.engines import moonshine_model_dir, whisper_model_dir
    from parsec_tui.speech.speech_input import default_engine

    monkeypatch.setenv("PARSEC_VOSK_MODEL", str(tmp_path))
    assert default_engine() == "vosk"
    monkeypatch.setenv("PARSEC_VOSK_MODEL", "")
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))  # no config file
    expected = "whisper" if whisper_model_dir() else "moonshine" if moonshine_model_dir() else "pocketsphinx"
    assert default_engine() == expected


def test_a_bad_moonshine_model_dir_is_a_clear_error(tmp_path):
    from parsec_tui.speech.engines import MoonshineEngine, moonshine_model_dir

    if moonshine_model_dir() is None:
        pytest.skip("moonshine-voice is not installed")
    with pytest.raises(ModelDirError, match="no Moonshine English model"):
        MoonshineEngine(model_dir=tmp_path)


# fusion rule, no audio
@pytest.mark.parametrize("free,grammar,mode,text,confident", [
    ("thirty centimetres", "thirty centimetres", "value:distance", "thirty centimetres", True),
    ("30 centimetres", "thirty centimetres", "value:distance", "30 centimetres", True),
    ("thirteen centimetres", "thirty centimetres", "value:distance", "thirteen centimetres", False),
    ("maybe santa lincoln", "eighty centimetres", "value:distance", "eighty centimetres", False),
    ("afoot", "a foot", "value:distance", "a foot", False),
    ("nope", "no", "yes_no", "nope", True),
    ("", "yes", "yes_no", "yes", False),
    ("", "", "yes_no", "", False),
])
def test_fusion_takes_a_well_formed_free_reading_and_doubts_disagreement(free, grammar, mode, text, confident):
    assert fuse_answer(free, grammar, mode) == (text, confident)


def test_well_formed_needs_the_asked_kind():
    assert well_formed("ten degrees", "value:angle")
    assert not well_formed("ten degrees", "value:distance")  # an angle to a distance question
    assert not well_formed("the bowl", "yes_no")
    assert well_formed("not sure", "value:distance")
