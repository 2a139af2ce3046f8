"""Decoder processes do not pile up: each holds a model in memory."""

from __future__ import annotations

from parsec_tui.speech import speech_input


class CountingSpeech:
    """Stands in for SpeechInput: counts the ones alive (made and not closed)."""

    alive: list[CountingSpeech] = []

    def __init__(self, engine, domain=None, vosk_model=None):
        self.domain = domain
        CountingSpeech.alive.append(self)

    def transcribe_wav(self, path, mode, question):
        return speech_input.Transcript(text="yes", engine="counting", audio_seconds=1.0, decode_seconds=0.1)

    def close(self):
        CountingSpeech.alive.remove(self)


def test_script_turns_over_many_scenarios_keep_only_the_last_few_engines(monkeypatch):
    monkeypatch.setattr(speech_input, "SpeechInput", CountingSpeech)
    monkeypatch.setattr(speech_input, "_CACHE", type(speech_input._CACHE)())
    CountingSpeech.alive.clear()
    domains = [object() for _ in range(6)]  # six scenarios read in turn, as a test run does
    for domain in domains:
        speech_input.transcribe_file("x.wav", scenario=domain, engine="pocketsphinx")
    assert len(CountingSpeech.alive) == speech_input._CACHE_SIZE
    assert [s.domain for s in CountingSpeech.alive] == domains[-speech_input._CACHE_SIZE:]
    # the newest is reused, not made again
    speech_input.transcribe_file("x.wav", scenario=domains[-1], engine="pocketsphinx")
    assert len(CountingSpeech.alive) == speech_input._CACHE_SIZE


def test_push_to_talk_closes_its_engine_when_it_goes():
    import threading

    from parsec_tui.tui.widgets.push_to_talk import PushToTalk

    closed = threading.Event()

    class Engine:
        def close(self):
            closed.set()

    widget = PushToTalk()
    widget.speech = Engine()
    widget.on_unmount()
    assert closed.wait(300)  # a hang detector, not a timing
    assert widget.speech is None
