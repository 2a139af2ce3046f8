"""WAV reading, the fake source, the microphone notice, transcribe_file and `parsec-tui transcribe`."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from parsec_tui.speech import FakeAudioSource, MicrophoneUnavailable, SpeechError, transcribe_file
from parsec_tui.speech.audio import read_wav


def test_wav_in_another_format_is_converted(speak, tmp_path):
    other = tmp_path / "stereo44k.wav"
    subprocess.run(["sox", str(speak("yes")), "-r", "44100", "-c", "2", str(other)], check=True)
    assert abs(len(read_wav(other)) - len(read_wav(speak("yes")))) < 200


def test_missing_or_broken_wav_is_a_clear_error(tmp_path):
    with pytest.raises(SpeechError, match="no such audio file"):
        read_wav(tmp_path / "none.wav")
    junk = tmp_path / "junk.wav"
    junk.write_bytes(b"RIFF1234WAVEjunk")
    with pytest.raises(SpeechError, match="junk.wav"):
        read_wav(junk)


def test_fake_source_plays_the_file_and_stops_on_release(speak, speech):
    source = FakeAudioSource(speak("yes"))
    states = []
    transcript = speech.listen("yes_no", on_state=states.append, source=source)
    assert states == ["listening", "decoding", "done"]
    assert transcript.text == "yes"
    stopped = FakeAudioSource(np.zeros(16000 * 5, dtype=np.int16))
    stopped.stop()  # released before anything was read
    assert speech.listen("yes_no", source=stopped).audio_seconds == 0


def test_no_portaudio_is_a_notice_not_a_crash(monkeypatch, speech):
    import builtins

    real_import = builtins.__import__

    def no_portaudio(name, *args, **kwargs):
        if name == "sounddevice":
            raise OSError("PortAudio library not found")
        return real_import(name, *args, **kwargs)

    monkeypatch.delitem(sys.modules, "sounddevice", raising=False)
    monkeypatch.setattr(builtins, "__import__", no_portaudio)
    notice = speech.microphone_notice()
    assert "PortAudio" in notice and "typed" in notice
    with pytest.raises(MicrophoneUnavailable, match="typed input still works"):
        speech.listen("free")


def test_no_input_device_is_a_notice_not_a_crash(speech):
    # this machine has PortAudio but no microphone; a machine with one passes trivially
    notice = speech.microphone_notice()
    if notice is None:
        pytest.skip("a microphone is present here")
    assert "type" in notice
    with pytest.raises(MicrophoneUnavailable):
        speech.listen("free")


def test_transcribe_file_for_script_turns(speak):
    transcript = transcribe_file(speak("no"), scenario="scenarios/domains/kitchen.yaml", mode="yes_no")
    assert transcript.text == "no"


def test_script_turns_may_name_a_wav_file(speak, tmp_path):
    from parsec_tui.speech import script_turn_text

    (tmp_path / "answer.wav").write_bytes(speak("yes").read_bytes())
    assert script_turn_text("keep the cup upright", tmp_path) == "keep the cup upright"
    assert script_turn_text("answer.wav", tmp_path, mode="yes_no") == "yes"
    with pytest.raises(SpeechError, match="missing.wav"):
        script_turn_text("missing.wav", tmp_path)


def test_transcribe_command_prints_the_json_contract(speak, capsys):
    from parsec_tui.cli import main

    assert main(["transcribe", str(speak("keep the gripper away from the laptop")), "--scenario", "handoff",
                 "--engine", "pocketsphinx", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"text", "engine", "audio_seconds", "decode_seconds"}
    assert data["engine"] == "pocketsphinx" and "laptop" in data["text"]


@pytest.mark.parametrize("argv,message", [
    (["transcribe", "/nonexistent.wav"], "no such audio file"),
    (["transcribe", "x.wav", "--engine", "vosk", "--vosk-model", "/nonexistent-model"], "does not exist"),
])
def test_transcribe_command_errors_are_one_line(argv, message, capsys):
    from parsec_tui.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
