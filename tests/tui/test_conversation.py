"""Pilot tests of the TUI as a person talks to it: the "what I noticed" choice question
answered three ways, the nearest-value offer after a failed plan (taken, refused),
values changed in words, and typing ahead while a plan runs. A fake planner (no Drake)
whose plans measure what a failed handoff measures; the real WordNet scorer. Order is
checked, never time."""
from __future__ import annotations

import threading

import pytest

from parsec_tui.core.turns import CHOICE, YES_NO

from .conftest import SIZE, make_app, ready, settle, type_text, wait_until
from .fakes import FakePlanner

# what the failed handoff measured (the fake planner's evidence for every plan)
MEASURED = {"upright(cup, angle)": 62.0, "max_speed(cup, speed)": 0.97, "min_distance(arm, alex, distance)": 0.18}


def texts(screen) -> list[str]:
    return [t.text for t in screen.conversation.turns]


def measuring(scenario, **kwargs):
    return FakePlanner(scenario, measured=dict(MEASURED), **kwargs)


def idle_phase(app) -> bool:
    return app.repair.phase in ("asking", "explain", "done") and not app.repair.planning


async def ask_noticed(app, pilot):
    """Explain vaguely and wait for the choice question."""
    await settle(app, pilot, until=ready)
    await type_text(app, pilot, "that was bad")
    await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
    s = app.repair
    assert s.question.kind == CHOICE, texts(s)
    assert s.answer_bar.mode == "choice"
    return s


def upright_option(question) -> int:
    """The option (from 1) that points at the cup's tilt."""
    return next(i for i, (_, c) in enumerate(question.options, 1) if c is not None and c.key == "upright(cup, angle)")


async def test_the_choice_question_shows_its_options_and_a_digit_key_answers():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await ask_noticed(app, pilot)
        question = s.question
        shown = [str(o.prompt) for o in s.answer_bar.query_one("#choice-list").options]
        assert shown == [f"{i}. {text}" for i, (text, _) in enumerate(question.options, 1)]
        assert shown[-1].endswith("something else")
        await pilot.press(str(upright_option(question)))  # the key, with nothing typed
        await settle(app, pilot, until=lambda a: a.repair.question is not question and idle_phase(a))
        assert s.question.kind == YES_NO and s.question.proposed.key == "upright(cup, angle)"
        assert s.session.dialogue.state.choice_questions == 1


async def test_a_digit_key_and_the_enter_after_it_answer_the_choice_question_once():
    """A person types the option's number and Enter: the digit answers at once, and the
    Enter (the list's highlighted option again) must not answer the next question with it."""
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s, question, _ = await choices_focused(app, pilot)
        await pilot.press(str(upright_option(question)), "enter")
        await settle(app, pilot, until=lambda a: a.repair.question is not question and idle_phase(a))
        nxt = s.question
        assert nxt.kind == YES_NO and nxt.proposed.key == "upright(cup, angle)" and s.phase == "asking"
        assert texts(s).count(str(upright_option(question))) == 1 and not s.pending
        assert s.session.question is nxt and not s.active  # still open: nothing answered it


async def choices_focused(app, pilot):
    """The choice question asked, and its option list holding the focus."""
    s = await ask_noticed(app, pilot)
    listing = s.answer_bar.query_one("#choice-list")
    await wait_until(pilot, lambda: listing.has_focus)
    return s, s.question, listing


async def test_the_choice_question_takes_an_option_picked_in_the_list():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s, question, listing = await choices_focused(app, pilot)
        assert listing.highlighted == 0
        for _ in range(upright_option(question) - 1):
            await pilot.press("down")
        await pilot.press("enter")
        await settle(app, pilot, until=lambda a: a.repair.question is not question and idle_phase(a))
        assert s.question.proposed is not None and s.question.proposed.key == "upright(cup, angle)"


async def test_the_choice_question_takes_words_typed_with_the_options_focused():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s, question, _ = await choices_focused(app, pilot)
        await pilot.press(*"the cup tilted")  # typed keys go to the text box
        assert s.answer_bar.input.value == "the cup tilted"
        await pilot.press("enter")
        await settle(app, pilot, until=lambda a: a.repair.question is not question and idle_phase(a))
        assert "the cup tilted" in texts(s)
        assert s.question.proposed is not None and s.question.proposed.key == "upright(cup, angle)"


async def offered(app, pilot):
    """Ask for a distance the fake planner cannot do (over 2 m) and wait for the offer."""
    await settle(app, pilot, until=ready)
    s = app.repair
    await type_text(app, pilot, "robot arm, stay 3 m away from me")
    await settle(app, pilot, until=idle_phase)
    while s.phase == "asking" and s.session.offer is None:
        await pilot.press("y")
        await settle(app, pilot, until=idle_phase)
    assert s.session.offer is not None, texts(s)
    return s


async def test_a_failed_plan_shows_the_nearest_value_offer_and_yes_takes_it():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await offered(app, pilot)
        offer = s.session.offer
        assert s.question is offer and s.phase == "asking" and s.answer_bar.mode == "yes_no"
        assert texts(s)[-1] == offer.text and offer.text.startswith("I can keep the robot arm at least")
        assert "took it back" in texts(s)[-2]
        await pilot.press("y")
        await settle(app, pilot, until=lambda a: idle_phase(a) and a.repair.session.offer is None)
        value = s.active[0].constraint.value("distance")
        assert value == pytest.approx(offer.suggested) and 0.18 < value <= 2.0
        said = "\n".join(texts(s))
        assert "(3.00 m was more than I could plan)" in said and "Planning again" in said


async def test_a_refused_offer_is_answered_with_advice():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await offered(app, pilot)
        await pilot.press("n")
        await settle(app, pilot, until=lambda a: idle_phase(a) and a.repair.session.offer is None)
        assert s.active == [] and s.phase == "explain"
        assert texts(s)[-1].startswith("Then I will not keep the robot arm at least 3.00 m from Alex.")
        assert "in other words" in texts(s)[-1]



class CostHelps(FakePlanner):
    """As FakePlanner, but the distance as a cost plans: the arm then keeps 1.2 m from Alex."""

    def plan(self, active, **kwargs):
        record = super().plan([a for a in active if a.mode == "bound"], **kwargs)
        self.cost_plan = record if any(a.mode == "cost" for a in active) else getattr(self, "cost_plan", None)
        return record

    def grounding(self, plan):
        grounding = super().grounding(plan)
        if grounding is not None and plan is getattr(self, "cost_plan", None):
            grounding.values["min_distance(arm, alex, distance)"] = 1.2
        return grounding


async def test_after_a_refused_offer_the_fix_is_offered_as_a_cost_and_yes_adds_it():
    app = make_app("handoff", planner=lambda scenario, **kw: CostHelps(scenario, measured=dict(MEASURED), **kw))
    async with app.run_test(size=SIZE) as pilot:
        s = await offered(app, pilot)
        await pilot.press("n")
        await settle(app, pilot, until=lambda a: idle_phase(a) and a.repair.question is not None
                     and "as a cost" in a.repair.question.text)
        assert texts(s)[-1] == ("Then I will not keep the robot arm at least 3.00 m from Alex. I can plan it as a "
                                "cost instead: preferred, not promised, and the closest distance becomes 1.20 m. "
                                "Shall I add it that way?")
        assert s.answer_bar.mode == "yes_no"
        await pilot.press("y")
        await settle(app, pilot, until=lambda a: idle_phase(a) and a.repair.session.offer is None and a.repair.active)
        assert [(a.key, a.mode) for a in s.active] == [("min_distance(arm, alex, distance)", "cost")]
        assert any(t.startswith("I will try to keep the robot arm at least 3.00 m from Alex as far as the task "
                                "allows (a cost, not promised). Planning again") for t in texts(s))

async def test_a_new_explanation_typed_to_the_offer_starts_a_new_dialogue():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await offered(app, pilot)
        offer = s.question
        await type_text(app, pilot, "keep the cup upright")  # not a reply to the offer
        await settle(app, pilot, until=lambda a: idle_phase(a) and a.repair.question is not offer)
        assert s.session.offer is None and s.session.dialogue is not None
        assert s.question.proposed is not None and s.question.proposed.key == "upright(cup, angle)"


@pytest.mark.parametrize("said, expected", [("20 degrees is enough", 20.0), ("make it 15", 15.0),
                                            ("a bit less", None), ("halve that", 15.0)])
async def test_a_value_is_changed_in_words_after_a_plan(said, expected):
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        await type_text(app, pilot, "keep the cup upright, 30 degrees at most")
        await settle(app, pilot, until=idle_phase)
        while s.phase == "asking":
            await pilot.press("y")
            await settle(app, pilot, until=idle_phase)
        assert s.active[0].constraint.value("angle") == pytest.approx(30.0)
        calls = len(s.planner.calls)
        await type_text(app, pilot, said)
        await settle(app, pilot, until=lambda a: idle_phase(a) and len(a.repair.planner.calls) > calls)
        value = s.active[0].constraint.value("angle")
        assert len(s.active) == 1 and (value == pytest.approx(expected) if expected else value < 30.0)
        said_back = "\n".join(texts(s)[-2:])
        assert "; it was 30°)" in said_back and "Planning again" in said_back and ") (" not in said_back
        assert s.session.dialogue is None  # no new search was started


async def test_answers_typed_while_a_slow_plan_runs_are_queued_and_used_in_order():
    gate = threading.Event()
    app = make_app("cleaning", planner=lambda sc: FakePlanner(sc, gate=gate))
    async with app.run_test(size=SIZE) as pilot:
        try:
            await settle(app, pilot, until=ready)
            s = app.repair
            await type_text(app, pilot, "keep the cup upright, 20 degrees at most")
            await wait_until(pilot, lambda: s.phase == "asking")
            while s.phase == "asking":
                await pilot.press("y")
                await wait_until(pilot, lambda: s.phase in ("asking", "planning") and
                                 (s.phase == "asking" or s.planner.waiting.is_set()))
            assert s.planning and s.planner.waiting.is_set()  # the plan is held
            await type_text(app, pilot, "you came too close to me")
            await type_text(app, pilot, "the cup too")
            assert list(s.pending) == ["you came too close to me", "the cup too"]
            assert "you came too close to me" in str(s.answer_bar.query_one("#pending").render())
            gate.set()
            await settle(app, pilot, until=lambda a: not a.repair.pending and idle_phase(a))
            said = texts(s)
            assert said.index("you came too close to me") < said.index("the cup too")
        finally:
            gate.set()


async def test_why_at_any_question_keeps_it_open_and_after_a_fix_says_what_changed():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await ask_noticed(app, pilot)
        choice = s.question
        await type_text(app, pilot, "why?")  # typed, at the choice question
        await settle(app, pilot, until=idle_phase)
        assert s.question is choice and s.phase == "asking" and s.answer_bar.mode == "choice"
        assert "names no relation or quantity" in texts(s)[-1]
        await pilot.press(str(upright_option(choice)))
        await settle(app, pilot, until=lambda a: a.repair.question is not choice and idle_phase(a))
        proposal = s.question
        assert proposal.kind == YES_NO
        await wait_until(pilot, lambda: s.answer_bar.query_one("#btn-yes").has_focus)
        await pilot.press("?")  # the key, at a yes/no question
        await settle(app, pilot, until=idle_phase)
        assert s.question is proposal and texts(s)[-2:] == ["why?", texts(s)[-1]]
        assert "% of my belief" in texts(s)[-1] and "largest tilt 44" in texts(s)[-1]
        await pilot.click("#btn-why")  # the button
        await settle(app, pilot, until=idle_phase)
        assert s.question is proposal and texts(s)[-2] == "why?"
        assert s.session.dialogue.state.yes_no_questions == 0  # no question counted
        while s.phase == "asking":
            if s.question.kind == "value":
                await type_text(app, pilot, "20 degrees")
            else:
                await pilot.press("y")
            await settle(app, pilot, until=idle_phase)
        assert s.phase == "done"
        await type_text(app, pilot, "why?")  # no question open: what the fix changed
        await settle(app, pilot, until=idle_phase)
        assert texts(s)[-1] == ("I added: keep the cup upright (tilt at most 20°). The largest tilt was 44°, now 12°. "
                                "The skill works now.")
        assert s.phase == "done"


async def test_a_digit_and_enter_read_at_once_at_the_choice_question_are_one_answer():
    """The digit chose; the Enter that came with it (on the option list the digit left
    focused, before the screen had taken the answer) chose again, was queued, and answered
    the next yes/no question as '1': 'move the bottle no faster than 1 cm/s' (seen through
    tmux, where both keys arrive in one read). One key answer per shown question."""
    from textual import events

    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        s = await ask_noticed(app, pilot)
        question = s.question
        digit = str(upright_option(question))
        app.post_message(events.Key(digit, digit))  # as a driver posts two keys read at once
        app.post_message(events.Key("enter", "\r"))
        await settle(app, pilot, until=lambda a: a.repair.question is not question and idle_phase(a))
        assert s.question.kind == YES_NO and s.question.proposed.key == "upright(cup, angle)"
        assert not s.pending and s.session.dialogue.state.choice_questions == 1
        assert texts(s).count(digit) == 1
