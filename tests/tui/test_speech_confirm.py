"""Push-to-talk answers: a sure reading is used at once, a doubtful one is asked back in one
turn with the readings as choices (fake planner, real WordNet scorer, a scripted recogniser
fed by a fake audio source so the listening path runs as with a microphone)."""
from __future__ import annotations

import numpy as np

from parsec_tui.speech import FakeAudioSource, Transcript
from parsec_tui.speech.audio import collect

from .conftest import SIZE, make_app, ready, settle, type_text, wait_until


class ScriptedSpeech:
    """A SpeechInput stand-in: plays the fake source, then returns ``reply(mode, question)``."""

    engine_name = "scripted"

    def __init__(self, reply):
        self.reply = reply
        self.questions: list[str | None] = []

    def start(self):
        return self

    def stop(self):
        pass

    def close(self):
        pass

    def listen(self, mode, on_state=None, source=None, question=None):
        notify = on_state or (lambda s: None)
        notify("listening")
        collect(source)
        notify("decoding")
        self.questions.append(question)
        text, confident, alternatives = self.reply(mode, question)
        notify("done")
        return Transcript(text=text, engine="scripted", audio_seconds=0.5, decode_seconds=0.1, mode=mode,
                          heard=text, confident=confident, alternatives=tuple(alternatives))


def _button(ptt, name):
    return next(b for b in ptt.query("#ptt-confirm Button") if b.name == name)


def _upright_first(question):
    node = question.node
    return node.constraint is None or node.constraint.key == "upright(cup, angle)"


async def _to_value_question(app, pilot, ptt):
    """Answer every yes/no question by speech, sure of each: they go straight to the dialogue."""
    while app.repair.question.kind != "value":
        asked = app.repair.question
        await pilot.press("f2")
        await settle(app, pilot, until=lambda a: a.repair.question is not asked and a.repair.phase in ("asking", "done"))
    return app.repair.question


async def _at_the_value_question(app, pilot, heard: str, alternatives: list[str]):
    """Explain "keep the cup upright", answer the yes/no questions by sure speech, and stop at
    the value question, where speech will hear ``heard`` unsure, with ``alternatives``."""
    from parsec_tui.tui.widgets.push_to_talk import PushToTalk

    def reply(mode, question):
        if mode == "yes_no":
            return ("yes" if _upright_first(app.repair.question) else "no"), True, []
        return heard, False, alternatives

    speech = ScriptedSpeech(reply)
    ptt = app.query_one(PushToTalk)
    ptt.speech_factory = lambda domain: speech
    ptt.source_factory = lambda: FakeAudioSource(np.zeros(8000, dtype=np.int16))
    await type_text(app, pilot, "keep the cup upright")
    await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
    return ptt, speech, await _to_value_question(app, pilot, ptt)


async def test_a_sure_answer_is_used_and_a_doubtful_one_is_asked_back():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        from parsec_tui.tui.widgets.push_to_talk import CONFIRMING
        ptt, speech, value_question = await _at_the_value_question(
            app, pilot, "twenty degrees", ["twelve degrees", "seventy degrees"])
        assert ptt.confirmations == 0  # sure answers were not asked back
        assert all(q for q in speech.questions)  # the recogniser was told each question

        await pilot.press("f2")
        await wait_until(pilot, lambda: ptt.state == CONFIRMING and "heard" in app.repair.conversation.turns[-1].text)
        assert app.repair.question is value_question and app.repair.phase == "asking"  # nothing used yet
        assert ptt.choices == ("twenty degrees", "twelve degrees", "seventy degrees")
        said = app.repair.conversation.turns[-1]
        assert said.who == "robot" and "twenty degrees" in said.text and "right" in said.text
        assert speech.questions[-1] == value_question.text
        await pilot.press("enter")  # the heard reading (focused first)
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain"))
        assert app.repair.active[0].constraint.value("angle") == 20.0
        assert ptt.confirmations == 1 and ptt.state != CONFIRMING


async def test_an_alternative_can_be_chosen_and_no_asks_again():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        from parsec_tui.tui.widgets.push_to_talk import CONFIRMING, IDLE
        ptt, _, value_question = await _at_the_value_question(app, pilot, "thirteen degrees", ["thirty degrees"])

        await pilot.press("f2")
        await wait_until(pilot, lambda: ptt.state == CONFIRMING)
        _button(ptt, "none").press()
        await wait_until(pilot, lambda: ptt.state == IDLE)
        await pilot.pause()
        assert app.repair.question is value_question and app.repair.phase == "asking"  # "No": nothing was used

        await pilot.press("f2")
        await wait_until(pilot, lambda: ptt.state == CONFIRMING)
        _button(ptt, "choice-1").press()
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain"))
        assert app.repair.active[0].constraint.value("angle") == 30.0
        assert ptt.confirmations == 2


async def test_typing_while_asked_back_drops_the_choices():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        from parsec_tui.tui.widgets.push_to_talk import CONFIRMING
        ptt, _, _ = await _at_the_value_question(app, pilot, "fifteen degrees", ["fifty degrees"])
        await pilot.press("f2")
        await wait_until(pilot, lambda: ptt.state == CONFIRMING)
        # the person reads the choices first (their first one takes the focus), then types
        await wait_until(pilot, lambda: _button(ptt, "choice-0").has_focus)
        await type_text(app, pilot, "25 degrees")
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain"))
        assert app.repair.active[0].constraint.value("angle") == 25.0 and ptt.state != CONFIRMING and ptt.choices == ()


async def test_a_late_refresh_does_not_take_the_box_the_person_types_in():
    # ask_back focuses the first choice after the next refresh; on a loaded machine that came
    # after the person had begun typing, and Enter then took the heard reading instead
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        from parsec_tui.tui.widgets.push_to_talk import CONFIRMING
        ptt, _, _ = await _at_the_value_question(app, pilot, "fifteen degrees", ["fifty degrees"])
        await pilot.press("f2")
        await wait_until(pilot, lambda: ptt.state == CONFIRMING)
        box = app.repair.answer_bar.input
        box.focus()
        await pilot.pause()
        box.value = "25 degrees"
        ptt._focus_first_choice(_button(ptt, "choice-0"))  # the refresh arriving late
        await pilot.pause()
        assert box.has_focus
        box.value = ""
        box.focus()
        await pilot.pause()
        ptt._focus_first_choice(_button(ptt, "choice-0"))  # nothing typed yet: Enter takes the heard one
        await pilot.pause()
        assert _button(ptt, "choice-0").has_focus
