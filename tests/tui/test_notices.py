"""What the program could not do that the person should know (a damaged word list, a
damaged feasibility cache) is said in the conversation, plainly and once."""
from __future__ import annotations

from parsec_tui.scenario import load_scenario
from parsec_tui.session.lexicon import UserLexicon

from .conftest import SIZE, make_app, ready, scenario_file, settle, type_text
from .fakes import FakePlanner


async def test_a_damaged_word_list_is_said_once_and_the_dialogue_goes_on(tmp_path):
    lexicon = UserLexicon(user="tester", directory=tmp_path)
    damaged = lexicon.path(load_scenario(scenario_file("handoff")).domain)
    damaged.write_text("{not json", encoding="utf-8")
    app = make_app(lexicon=lexicon)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        await type_text(app, pilot, "keep the cup upright")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        notes = [t.text for t in s.conversation.turns if t.who == "note" and str(damaged) in t.text]
        assert len(notes) == 1 and notes[0].startswith("The words you taught") and "Traceback" not in notes[0]
        assert "go on without them" in notes[0] and s.question is not None  # and the dialogue asks
        lexicon.learned(s.scenario.domain)  # read again by the next dialogue
        s.show_notices()
        await settle(app, pilot)
        assert sum(str(damaged) in t.text for t in s.conversation.turns if t.who == "note") == 1  # said once

class NoticingPlanner(FakePlanner):
    """A planner whose feasibility cache was damaged: it says so (as the planner process
    hands on what its child noticed)."""

    def __init__(self, scenario):
        super().__init__(scenario)
        self.pending = ["The feasibility check cached in /x/handoff-1.json is unusable (bad JSON); "
                        "I ignore it and check again."]

    def take_notices(self):
        out, self.pending = self.pending, []
        return out


async def test_the_planners_notice_is_said_once():
    app = make_app(planner=NoticingPlanner)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        notes = [t.text for t in s.conversation.turns if t.who == "note" and "feasibility check cached" in t.text]
        assert notes == ["The feasibility check cached in /x/handoff-1.json is unusable (bad JSON); "
                         "I ignore it and check again."]
        await pilot.press("f5")
        await settle(app, pilot, until=ready)
        assert sum("feasibility check cached" in t.text for t in s.conversation.turns) == 1
