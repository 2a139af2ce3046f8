"""Bounded cost: one turn is at most 60 s of audio, and Ctrl-C stops a decode that is running."""

from __future__ import annotations

import _thread
import signal
import subprocess
import threading

import numpy as np
import pytest

from parsec_tui.speech import SpeechError
from parsec_tui.speech.audio import MAX_AUDIO_SECONDS, read_wav, write_wav
from parsec_tui.speech.errors import AudioTooLong
from parsec_tui.speech.speech_input import run_interruptible


def test_a_long_wav_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "long.wav"
    write_wav(path, np.zeros(int(16000 * (MAX_AUDIO_SECONDS + 5)), dtype=np.int16))
    with pytest.raises(AudioTooLong, match="at most 60 s"):
        read_wav(path)


def test_a_long_file_in_another_format_is_refused_too(tmp_path, speak):
    import shutil

    if shutil.which("sox") is None:
        pytest.skip("sox not installed")
    path = tmp_path / "long44k.wav"
    subprocess.run(["sox", "-n", "-r", "44100", "-c", "2", str(path), "trim", "0", "75"], check=True)
    with pytest.raises(AudioTooLong):
        read_wav(path)


def test_transcribe_refuses_long_audio_in_one_line(tmp_path, capsys):
    from parsec_tui.cli import main

    path = tmp_path / "long.wav"
    write_wav(path, np.zeros(16000 * 90, dtype=np.int16))
    assert main(["transcribe", str(path), "--engine", "pocketsphinx"]) == 2
    err = capsys.readouterr().err.strip()
    assert "at most 60 s" in err and "\n" not in err and "Traceback" not in err


def test_samples_over_the_cap_are_refused(speech):
    with pytest.raises(SpeechError, match="at most 60 s"):
        speech.transcribe_samples(np.zeros(16000 * 61, dtype=np.int16))


@pytest.fixture
def ctrl_c_raises():
    """Ctrl-C raises KeyboardInterrupt, as in a terminal: a suite started in the background
    by a shell without job control (``make test &`` in a script, a CI runner) inherits
    SIGINT ignored, and then ``interrupt_main`` does nothing."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, before)


def test_ctrl_c_stops_the_wait_while_the_decode_is_still_running(ctrl_c_raises):
    release = threading.Event()
    started = threading.Event()

    def decode():  # stands for a C decoder that does not return to Python for a long time
        started.set()
        release.wait(300)
        return "done"

    def press_ctrl_c():
        started.wait(300)
        _thread.interrupt_main()

    threading.Thread(target=press_ctrl_c, daemon=True).start()
    try:
        with pytest.raises(KeyboardInterrupt):
            run_interruptible(decode)
        assert not release.is_set()  # the wait ended while the decode was still blocked
    finally:
        release.set()


def test_interruptible_returns_and_raises_like_the_call():
    assert run_interruptible(lambda: 42) == 42
    with pytest.raises(ValueError):
        run_interruptible(lambda: (_ for _ in ()).throw(ValueError("x")))
