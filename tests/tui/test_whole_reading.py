"""Pilot test of the TUI at eig-multi's whole reading: a sentence that names two fixes is
asked as one question ("So: ..., and .... Both right?"), "why?" says what named each,
and "no, not the second" keeps the first and never proposes the second. A fake planner
(no Drake) whose plans measure what a failed handoff measures; the real WordNet scorer.
The sentence is written for the test, not taken from any corpus. Order is checked, never time."""
from __future__ import annotations

from parsec_tui.core.turns import YES_NO

from .conftest import SIZE, explain_until_asked, make_app, settle, type_text
from .fakes import FakePlanner
from .test_conversation import idle_phase, texts

BOTH = "keep the cup upright, no more than 20 degrees, and keep the robot arm at least 30 cm from Alex's head"


def measuring(scenario):
    """A failed run that broke both: the tilt, and the arm near Alex's head."""
    return FakePlanner(scenario, measured={"upright(cup, angle)": 62.0, "min_distance(arm, alex_head, distance)": 0.1})


async def test_two_named_fixes_are_asked_once_and_a_no_may_say_which_is_wrong():
    app = make_app("handoff", planner=measuring)
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, BOTH)
        s = app.repair
        whole = s.question
        assert whole.kind == YES_NO and [p.proposed.key for p in whole.parts] == [
            "upright(cup, angle)", "min_distance(arm, alex_head, distance)"]
        assert any(whole.text in t for t in texts(s)), texts(s)
        await type_text(app, pilot, "why?")
        await settle(app, pilot, until=idle_phase)
        assert s.question is whole and "two fixes" in texts(s)[-1] and "no, not the second" in texts(s)[-1]
        await type_text(app, pilot, "no, not the second")
        await settle(app, pilot, until=lambda a: a.repair.question is not whole and idle_phase(a))
        asked = []
        while s.phase == "asking":
            asked.append(s.question)
            await type_text(app, pilot, "no" if s.question.kind == YES_NO else "20 degrees")
            await settle(app, pilot, until=idle_phase)
        assert s.phase == "done"
        assert [a.constraint.key for a in s.session.active] == ["upright(cup, angle)"]
        assert not any(q.proposed is not None and q.proposed.key == whole.parts[1].proposed.key for q in asked)
