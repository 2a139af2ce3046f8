"""Values are conversation: the repair session changes the value of the constraint in play
("30 cm is enough", "a bit less", "make it 25"), re-plans and says what changed; a plan
that fails offers the nearest value the planner can do, found by bisection. A planner
without Drake: keeping the arm more than 38 cm from Alex is impossible here."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from parsec_tui.core.turns import Question
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import DialogueEnd, RepairSession, SimulatedResponder, drive
from tests.session.fakes import FakePlan

KEY = "min_distance(arm, alex, distance)"
LIMIT = 0.38  # the farthest the arm can stay from Alex and still do the handoff
BASELINE_CLOSEST = 0.09


@dataclass(kw_only=True)
class Plan(FakePlan):
    closest: float | None


class Measured:
    """The evidence of one plan: its closest distance to Alex."""

    def __init__(self, closest):
        self.closest = closest

    def measured(self, c):
        return self.closest if c.key == KEY else None

    def violated(self, c):
        return None

    def preview(self, c):
        return None

    def quantity(self, c):
        return "closest distance" if c.key == KEY else None


class ClearancePlanner:
    def __init__(self):
        self.probes = 0
        self.plans = 0

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        if remember:
            self.plans += 1
        else:
            self.probes += 1
        wanted = [a.constraint.value("distance") for a in active if a.key == KEY and a.mode == "bound"]
        preferred = [a.constraint.value("distance") for a in active if a.key == KEY and a.mode == "cost"]
        if wanted and wanted[0] > LIMIT:
            return Plan(False, closest=None, solver_success=False, fault="I could not find a motion.")
        closest = max(wanted[0] + 0.01, BASELINE_CLOSEST) if wanted else BASELINE_CLOSEST
        if preferred:  # a cost: as near to it as the task allows, never infeasible
            closest = max(min(preferred[0], LIMIT), closest)
        return Plan(closest >= 0.25, closest=closest)

    def grounding(self, plan):
        return Measured(plan.closest) if plan.closest is not None else None

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return self.grounding(baseline)


@pytest.fixture
def session(scorer_for):
    scenario = load_scenario("handoff")
    s = RepairSession(ClearancePlanner(), scenario, method="eig-multi", scorer=scorer_for(scenario))
    s.start()
    return s


def agree(session, turn):
    while isinstance(turn, Question):
        turn = session.answer("yes")
    return turn


def value_of(session):
    item = next(a for a in session.active if a.key == KEY)
    return item.constraint.value("distance")


def test_a_failed_plan_offers_the_nearest_value_and_yes_takes_it(session):
    end = agree(session, session.explain("robot arm, stay 50 cm away from me"))
    assert [a.key for a in end.added] == [KEY]
    step = session.replan()
    assert step.dropped and session.active == []
    assert step.offer is not None and session.question is step.offer
    assert step.offer.text == "I can keep the robot arm at least 36 cm from Alex here; shall I?"
    assert "took it back" in step.message and session.planner.probes == 4  # bisection, never remembered
    end = session.answer("yes")
    assert isinstance(end, DialogueEnd) and end.changed and value_of(session) == pytest.approx(0.36)
    step = session.replan()
    assert step.kept and step.repaired and session.offer is None
    assert step.message == "With 36 cm, the closest distance becomes 37 cm."  # the change was said at the answer


def test_the_offer_takes_another_value_or_a_no(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    end = session.answer("30 cm then")
    assert value_of(session) == pytest.approx(0.30) and end.changed[0].old is None
    assert "(50 cm was more than I could plan)" in end.message
    assert session.replan().kept and session.offer is None


def test_declining_the_offer_keeps_the_constraint_out(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    cost = session.answer("no")  # then the same fix, as a cost
    assert isinstance(cost, Question) and session.question is cost
    end = session.answer("no")
    assert isinstance(end, DialogueEnd) and not end.added and session.active == []
    assert "in other words" in end.message and session.question is None


def test_a_refused_nearest_value_offers_the_fix_as_a_cost_and_yes_adds_it(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    cost = session.answer("no")
    assert cost.text == ("Then I will not keep the robot arm at least 50 cm from Alex. I can plan it as a cost "
                         "instead: preferred, not promised, and the closest distance becomes 38 cm. Shall I add "
                         "it that way?")
    assert "gets as near to it as it can" in session.why()
    assert session.planner.probes == 5  # the nearest value's four, and the cost once
    end = session.answer("yes")
    assert isinstance(end, DialogueEnd) and [(a.key, a.mode) for a in end.added] == [(KEY, "cost")]
    assert end.message == ("I will try to keep the robot arm at least 50 cm from Alex as far as the task "
                           "allows (a cost, not promised).")
    step = session.replan()
    assert step.kept and step.repaired and [(a.key, a.mode) for a in session.active] == [(KEY, "cost")]
    assert session.record["iterations"][-1]["mode"] == "cost"


def test_the_fix_is_offered_as_a_cost_only_when_it_plans_and_helps(session):
    from parsec_tui.core.domain import ActiveConstraint

    fix = session.scenario.domain.constraint(KEY)
    assert session._cost_offer((ActiveConstraint(fix.with_value("distance", 0.5), "cost"),)) is None  # a cost
    assert session._cost_offer((ActiveConstraint(fix.with_value("distance", 0.5), "bound"),)) is not None
    # as a cost the plan moves nothing a person would see (the arm already keeps 9 cm): no offer
    assert session._cost_offer((ActiveConstraint(fix.with_value("distance", 0.05), "bound"),)) is None


@pytest.mark.parametrize("said, value", [
    ("ok, then 25 cm is enough", 0.25), ("a bit less", 0.29), ("make it 33", 0.33),
    ("keep 30 cm from me then", 0.30), ("halve that", 0.18),
])
def test_after_a_plan_a_value_change_re_plans_instead_of_a_new_search(session, said, value):
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    assert session.replan().kept
    turn = session.explain(said)
    assert isinstance(turn, DialogueEnd), "read as a new search"
    assert turn.changed and value_of(session) == pytest.approx(value)
    assert "(it was 36 cm)" in turn.message
    step = session.replan()
    assert step.kept and step.message.startswith(f"With {round(value * 100)} cm, the closest distance becomes ")


def test_asking_more_of_what_could_not_be_planned_is_a_new_explanation(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    assert session.replan().dropped
    turn = session.explain("you came too close to me")  # not "more than 50 cm"
    assert isinstance(turn, Question) and session.offer is None
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    assert isinstance(session.explain("a bit less"), DialogueEnd)  # towards what can be done: a change
    assert value_of(session) < 0.50


def test_a_new_wish_is_still_a_new_search(session):
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    session.replan()
    assert isinstance(session.explain("stay 30 cm away from the child too"), Question)


def test_a_value_change_the_planner_cannot_do_keeps_the_value_before(session):
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    session.replan()
    session.explain("make it 60")
    step = session.replan()
    assert not step.kept and value_of(session) == pytest.approx(0.36)  # the old value stays
    assert "kept the value before" in step.message
    assert step.offer is None  # 37 cm is already the most: nothing nearer to offer


def test_a_value_change_at_a_question_about_something_else_applies_to_the_last_constraint(session):
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    session.replan()
    q = session.explain("hmm, that was not great")
    while isinstance(q, Question) and q.proposed is not None:
        q = session.answer("no")
    assert isinstance(q, Question) and q.proposed is None  # "Is it about ...?"
    end = session.answer("make it 25")
    assert isinstance(end, DialogueEnd) and value_of(session) == pytest.approx(0.25)
    assert session.dialogue is None and session.question is None


def test_implausible_value_change_is_refused(session):
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    session.replan()
    with pytest.raises(Exception, match="more than any distance"):
        session.explain("make it a million miles")
    assert value_of(session) == pytest.approx(0.36)


def test_drive_answers_the_offer_with_the_simulated_user():
    scenario = load_scenario("handoff")
    wanted = scenario.domain.constraint(KEY).with_value("distance", 0.5)
    responder = SimulatedResponder(scenario, "robot arm, stay 50 cm away from me")
    responder.user.intended = [wanted]
    outcome = drive(RepairSession(ClearancePlanner(), scenario, method="eig-multi"), responder)
    assert outcome.repaired
    assert [a.constraint.value("distance") for a in outcome.active] == [pytest.approx(0.36)]


def test_a_refused_offer_says_what_to_try(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    step = session.replan()
    assert step.offer is not None and "Say what went wrong" not in step.message  # the offer comes first
    session.answer("no")  # the nearest value; then the fix as a cost
    end = session.answer("no")
    assert end.message == ("Then I will not keep the robot arm at least 50 cm from Alex. Say what went wrong "
                           "in other words.")


def test_a_new_explanation_at_the_offer_starts_a_new_dialogue(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    turn = session.answer("keep the cup upright")
    assert session.offer is None and isinstance(turn, Question)
    assert turn.proposed is not None and turn.proposed.key == "upright(cup, angle)"


def test_stopping_at_the_offer_declines_it(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    end = session.stop_dialogue()
    assert isinstance(end, DialogueEnd) and not end.added and session.question is None and session.active == []


def test_why_at_a_question_is_the_dialogues_reason_and_the_question_stays(session):
    from parsec_tui.session.repair import Reason

    q = session.explain("you came too close to me")
    reason = session.answer("why?")
    assert isinstance(reason, Reason) and reason.question is q and session.question is q
    assert "“close” (a distance)" in reason.text and "% of my belief" in reason.text
    assert session.dialogue.state.turns == []  # not an answer, no question counted
    assert [r["event"] for r in session.log.records][-1] == "why"


def test_why_at_the_offer_says_how_its_value_was_found(session):
    agree(session, session.explain("robot arm, stay 50 cm away from me"))
    session.replan()
    reason = session.answer("why do you ask?")
    assert reason.question is session.offer
    assert reason.text == ("I could not plan a motion that can keep the robot arm at least 50 cm from Alex. The plan "
                           "in force has 9 cm; I planned 4 values between that and 50 cm: 36 cm worked and 40 cm did "
                           "not, so 36 cm is the nearest I can do.")
    assert session.answer("yes").changed  # the offer is still answerable


def test_why_after_a_fix_says_what_changed_with_the_measurements(session):
    agree(session, session.explain("robot arm, stay 30 cm away from me"))
    assert session.replan().repaired
    assert session.why() == ("I added: keep the robot arm at least 30 cm from Alex. The closest distance was 9 cm, "
                             "now 31 cm. The skill works now.")


def test_a_script_may_ask_why_and_run_says_the_reason(session):
    from parsec_tui.session.script import ScriptResponder, parse_script

    scenario = session.scenario
    s = RepairSession(ClearancePlanner(), scenario, method="eig-multi", scorer=session.scorer)
    script = parse_script("explain: robot arm, stay 30 cm away from me\nanswer: why?\nanswer: yes\nanswer: yes\n",
                          "s.txt")
    said = []
    outcome = drive(s, ScriptResponder(script), on_event=lambda kind, data: said.append((kind, data)))
    assert outcome.repaired
    reasons = [d["message"] for k, d in said if k == "said" and "belief" in d["message"]]
    assert len(reasons) == 1


class Offsets:
    """The evidence of one plan: how far the cup pours from the bowl's centre."""

    def __init__(self, offset):
        self.offset = offset

    def measured(self, c):
        return self.offset if c.function.name == "above" else None

    def violated(self, c):
        return None

    def preview(self, c):
        return None

    def quantity(self, c):
        return "largest horizontal offset from the centre" if c.function.name == "above" else None

    def noticed(self, c):
        return f"largest horizontal offset from the centre {self.offset * 100:.0f} cm" if c.function.name == "above" \
            else None


class PouringPlanner(ClearancePlanner):
    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        above = any(a.constraint.function.name == "above" for a in active)
        return Plan(above, closest=0.08 if above else 0.49)

    def grounding(self, plan):
        return Offsets(plan.closest)


def test_why_after_a_fix_without_a_value_says_the_planners_measurements(scorer_for):
    scenario = load_scenario("pouring")
    s = RepairSession(PouringPlanner(), scenario, method="eig-multi", scorer=scorer_for(scenario))
    s.start()
    end = agree(s, s.explain("keep the cup above the bowl"))
    assert end.added and end.added[0].constraint.function.name == "above"
    assert s.replan().repaired
    assert s.why() == (f"I added: {end.added[0].constraint.render(scenario.domain)}. The largest horizontal offset "
                       "from the centre was 49 cm, now 8 cm. The skill works now.")


def test_the_value_in_force_said_again_is_a_new_explanation(session):
    # after "stay 36 cm away", the same sentence (or the same value) again says what still
    # goes wrong: it changes nothing, so it is read as a new explanation, not a value change
    agree(session, session.explain("robot arm, stay 36 cm away from me"))
    assert session.replan().kept
    turn = session.explain("keep 36 cm from me")
    assert isinstance(turn, Question) and value_of(session) == pytest.approx(0.36)


def _said_again(session):
    said = "robot arm, stay a bit farther away from me"
    end = agree(session, session.explain(said))
    assert [a.key for a in end.added] == [KEY]
    before = value_of(session)
    assert session.replan().kept and not session.current.success
    offer = session.explain(said)  # the sentence that found it, said again after the re-plan
    assert isinstance(offer, Question) and session.question is offer and offer.proposed.key == KEY
    assert offer.text.startswith("More of the same: shall I keep the robot arm at least ")
    assert offer.proposed.value("distance") > before and value_of(session) == pytest.approx(before)
    return said, before, offer


def test_the_sentence_that_found_the_constraint_said_again_asks_whether_more_of_it_and_yes_is_more(session):
    # a person who says "stay a bit farther away" again after seeing the re-plan may want
    # farther still, or be saying that something else still goes wrong: one question asks
    _, before, offer = _said_again(session)
    assert "you said this before" in session.why().lower()
    end = session.answer("yes")
    assert isinstance(end, DialogueEnd) and end.changed and session.offer is None
    assert value_of(session) == pytest.approx(offer.proposed.value("distance")) and value_of(session) > before


def test_no_to_more_of_the_same_starts_the_dialogue_on_the_sentence(session):
    said, before, _ = _said_again(session)
    turn = session.answer("no")
    assert isinstance(turn, Question) and session.offer is None and session.dialogue is not None
    assert session.dialogue.explanation == said and value_of(session) == pytest.approx(before)
    entry = session.record["iterations"][-1]
    assert entry["explanation"] == said and entry["note"].startswith("said again; asked 'More of the same")
    session.stop_dialogue()
    assert isinstance(session.explain("a bit farther"), DialogueEnd)  # other words: a change of its value
    assert value_of(session) > before
