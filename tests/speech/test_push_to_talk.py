"""Push-to-talk widget under Textual's Pilot, with a fake audio source playing a WAV file."""

from __future__ import annotations

import os

import numpy as np
import pytest
from textual.app import App
from textual.widgets import Input

from parsec_tui.speech import FakeAudioSource, MicrophoneUnavailable
from parsec_tui.tui.widgets.answer_bar import AnswerBar, Prompt
from parsec_tui.tui.widgets.push_to_talk import CONFIRMING, IDLE, PushToTalk


class _Question:
    kind, lifted_type, unit, proposed, node, text = "yes_no", None, None, None, None, "Is it about the cup?"


class TalkApp(App):
    """The slice of the parsec app push-to-talk touches: the answer bar it sits in."""

    def __init__(self, speech_factory=None, source_factory=None):
        super().__init__()
        self.speech_factory, self.source_factory = speech_factory, source_factory
        self.heard = []
        self.notices = []
        self.submitted = []

    def compose(self):
        yield AnswerBar(id="answer-bar")

    def on_mount(self):
        widget = self.query_one(PushToTalk)
        widget.speech_factory = self.speech_factory or widget.speech_factory
        widget.source_factory = self.source_factory
        self.query_one(AnswerBar).ask(Prompt("explain"))

    def on_answer_bar_submitted(self, message):
        self.submitted.append(message.text)

    def on_push_to_talk_heard(self, message):
        self.heard.append(message.transcript)

    def on_push_to_talk_notice(self, message):
        self.notices.append(message.text)


async def _wait_idle(pilot, widget, rounds=6000):
    # a hang detector (about 300 s), not a speed check: a loaded machine decodes slowly
    for _ in range(rounds):
        await pilot.pause(0.05)
        if widget.state == IDLE and widget.last_transcript is not None or widget.notice:
            return
    raise AssertionError(f"push-to-talk did not finish: state={widget.state}")


async def _until(pilot, condition, rounds=6000):
    # the widget posts Heard after it turns idle: the app handles it a moment later (a hang
    # detector of about 300 s, as above)
    for _ in range(rounds):
        if condition():
            return
        await pilot.pause(0.05)
    raise AssertionError("the message never arrived")


@pytest.fixture
def shared_speech(speech):
    return lambda domain: speech


async def test_push_to_talk_puts_what_was_heard_in_the_answer_box(speak, shared_speech):
    wav = speak("keep the gripper away from the laptop")
    app = TalkApp(shared_speech, lambda: FakeAudioSource(wav, realtime=True))
    async with app.run_test() as pilot:
        widget = app.query_one(PushToTalk)
        await pilot.press("f2")
        await pilot.pause(0.2)
        assert widget.state in ("listening", "decoding", "starting")  # the visible listening state
        await _wait_idle(pilot, widget)
        box = app.query_one("#answer-input", Input)
        assert "laptop" in box.value  # shown to be confirmed or edited, not submitted
        await _until(pilot, lambda: app.heard)
        assert app.heard[0].engine == "pocketsphinx"
        assert app.focused is box


async def test_push_to_talk_listens_for_answers_while_a_question_is_pending(speak, shared_speech):
    app = TalkApp(shared_speech, lambda: FakeAudioSource(speak("nope")))
    async with app.run_test() as pilot:
        app.query_one(AnswerBar).ask(Prompt("yes_no", _Question()))
        widget = app.query_one(PushToTalk)
        await pilot.press("f2")
        # a grammar reading alone is never sure: it is asked back, the heard reading's button
        # focused (after the buttons are mounted: Enter before that would go to the text box)
        await _until(pilot, lambda: widget.state in (CONFIRMING, IDLE) and widget.last_transcript is not None)
        assert widget.state == CONFIRMING and widget.last_transcript.mode == "yes_no"
        assert widget.choices[0] in ("nope", "no") and app.submitted == []
        await _until(pilot, lambda: getattr(app.focused, "name", None) == "choice-0")
        await pilot.press("enter")
        await _until(pilot, lambda: app.submitted)
        assert app.submitted == [widget.last_transcript.text]


async def test_second_press_stops_listening(speak, shared_speech):
    wav = speak("keep the cup upright and move more slowly near the child please")
    sources = []

    def source():
        sources.append(FakeAudioSource(wav, hold_after=3))  # the speaker is still talking after 3 blocks
        return sources[-1]

    app = TalkApp(shared_speech, source)
    async with app.run_test() as pilot:
        widget = app.query_one(PushToTalk)
        await pilot.press("f2")
        for _ in range(3000):  # a hang detector, not a speed check
            if widget.state == "listening":
                break
            await pilot.pause(0.1)
        await pilot.press("f2")  # released early
        await _wait_idle(pilot, widget)
        full = len(sources[0].samples) / 16000
        assert widget.last_transcript.audio_seconds <= 3 * sources[0].block / 16000 < full


async def test_no_microphone_is_a_notice_and_typing_carries_on():
    class NoMic:
        engine_name = "pocketsphinx"

        def start(self):
            pass

        def stop(self):
            pass

        def close(self):
            pass

        def listen(self, mode, on_state=None, source=None):
            raise MicrophoneUnavailable("no microphone found (no default input device); type your answer instead")

    app = TalkApp(lambda domain: NoMic(), None)
    async with app.run_test() as pilot:
        widget = app.query_one(PushToTalk)
        await pilot.press("f2")
        await _wait_idle(pilot, widget)
        await _until(pilot, lambda: app.notices)
        assert "microphone" in app.notices[0]
        assert "type instead" in str(widget.query_one("#speech-status").render())
        await pilot.click("#answer-input")
        await pilot.press("y", "e", "s")
        assert app.query_one("#answer-input", Input).value == "yes"


async def test_keys_are_handled_while_a_decode_is_in_progress(monkeypatch, tmp_path):
    """The decode runs in the speech process: while it is held there, the app takes keys."""
    from pathlib import Path

    from parsec_tui.speech import SpeechInput

    monkeypatch.setenv("PARSEC_TEST_GATE", str(tmp_path))
    monkeypatch.setenv("PYTHONPATH", str(Path(__file__).parent))  # where the child finds held_engine
    speech = SpeechInput("pocketsphinx", builder="held_engine:build")
    app = TalkApp(lambda domain: speech, lambda: FakeAudioSource(np.zeros(8000, dtype=np.int16)))
    try:
        async with app.run_test() as pilot:
            widget = app.query_one(PushToTalk)
            box = app.query_one("#answer-input", Input)
            await pilot.press("f2")
            for _ in range(6000):  # a hang detector (300 s), not a speed check
                if (tmp_path / "started").exists():
                    break
                await pilot.pause(0.05)
            assert (tmp_path / "started").exists(), "the decode never started"
            assert int((tmp_path / "started").read_text()) != os.getpid()  # in the speech process
            box.focus()
            await pilot.press("o", "k")
            await pilot.pause()
            assert box.value == "ok"  # keys were handled ...
            assert widget.state == "decoding" and widget.last_transcript is None  # ... while it decodes
            (tmp_path / "release").write_text("go")
            await _wait_idle(pilot, widget)
            assert widget.last_transcript.text == "keep the cup upright" and box.value == "keep the cup upright"
    finally:
        speech.close()
