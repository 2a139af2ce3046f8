"""Push-to-talk in the real app (fake planner, real WordNet scorer), fed by a WAV file."""
from __future__ import annotations

import pytest

from .conftest import SIZE, make_app, ready, settle, wait_until


@pytest.fixture(scope="module")
def spoken(tmp_path_factory):
    from parsec_tui.speech.audio import synthesis_available, synthesize

    reason = synthesis_available()
    if reason:
        pytest.skip(f"cannot synthesize test speech: {reason}")
    folder = tmp_path_factory.mktemp("ptt")
    return {
        "explain": synthesize("you spilled the water", folder / "explain.wav"),
        "yes": synthesize("yes", folder / "yes.wav"),
    }


@pytest.fixture(scope="module")
def speech():
    from parsec_tui.speech import SpeechInput

    return SpeechInput("pocketsphinx")


async def test_push_to_talk_explains_and_answers(spoken, speech):
    from parsec_tui.speech import FakeAudioSource
    from parsec_tui.tui.widgets.push_to_talk import CONFIRMING, IDLE, PushToTalk

    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        ptt = app.query_one(PushToTalk)
        ptt.speech_factory = lambda domain: speech
        wav = {"now": spoken["explain"]}
        ptt.source_factory = lambda: FakeAudioSource(wav["now"], realtime=True)

        await pilot.press("f2")  # push to talk while explaining
        await wait_until(pilot, lambda: ptt.state == "listening")  # the visible listening state
        await wait_until(pilot, lambda: ptt.state == IDLE and ptt.last_transcript is not None)
        box = app.repair.answer_bar.input
        assert "water" in box.value  # shown, not yet used: the person confirms or edits
        assert app.repair.phase == "explain"
        await pilot.press("enter")  # confirm what was heard
        await settle(app, pilot, until=lambda a: a.repair.phase in ("asking", "done"))
        assert any(t.text == box.value or "water" in t.text for t in app.repair.conversation.turns)

        assert app.repair.phase == "asking" and app.repair.question.kind == "yes_no"
        wav["now"] = spoken["yes"]
        ptt.last_transcript = None
        await pilot.press("f2")  # answers are heard against the yes/no grammar
        # PocketSphinx's grammar alone is never sure: the reading is asked back before use
        # and the screen says the reading back in the conversation (a message from the widget)
        await wait_until(pilot, lambda: ptt.state == CONFIRMING and "heard" in app.repair.conversation.turns[-1].text)
        assert ptt.last_transcript.mode == "yes_no" and ptt.choices[0] == "yes"
        assert app.repair.conversation.turns[-1].who == "robot" and "yes" in app.repair.conversation.turns[-1].text
        asked = app.repair.question
        assert app.repair.question is asked and app.repair.phase == "asking"
        await pilot.press("enter")  # the heard reading
        await settle(app, pilot, until=lambda a: a.repair.question is not asked)
        assert any(t.text == "yes" for t in app.repair.conversation.turns)
