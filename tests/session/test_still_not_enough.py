"""A fix in force that is not enough: the simulated person goes on while the skill fails its
intent and says so ("Still too close."); the session tightens what is in force, halving the
range of limits people ask for, and, when the whole can go no farther, offers the same bound
on one of its parts in its place. A planner without Drake: the arm can stay at most 26 cm
from all of Alex (the hands take the cup), and 40 cm from Alex's head."""

from __future__ import annotations

import math
from dataclasses import dataclass
import pytest

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.core.turns import Question
from parsec_tui.core.value_changes import display_round
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import DialogueEnd, RepairSession
from tests.session.fakes import FakePlan

WHOLE, HEAD, HANDS = ("min_distance(arm, alex, distance)", "min_distance(arm, alex_head, distance)",
                      "min_distance(arm, alex_hands, distance)")
SPEED = "max_speed(arm, speed)"


@dataclass(kw_only=True)
class Plan(FakePlan):
    head: float
    hands: float


class Measured:
    def __init__(self, plan):
        self.plan = plan

    def measured(self, c):
        return {WHOLE: min(self.plan.head, self.plan.hands), HEAD: self.plan.head, HANDS: self.plan.hands}.get(c.key)

    def violated(self, c):
        return None

    def preview(self, c):
        return None

    def quantity(self, c):
        return "closest distance" if c.key in (WHOLE, HEAD, HANDS) else None


class HandoverPlanner:
    """Alex's head can be kept up to ``head_limit`` away; his hands (and so all of him) up to
    ``whole_limit``; the skill works once the head is 28 cm away."""

    def __init__(self, whole_limit=0.26, head_limit=0.40):
        self.whole_limit, self.head_limit = whole_limit, head_limit

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        value = lambda key: max([a.constraint.value("distance") for a in active if a.key == key] or [0.0])  # noqa: E731
        whole, head, hands = value(WHOLE), value(HEAD), value(HANDS)
        if max(whole, hands) > self.whole_limit or head > self.head_limit:
            return Plan(False, head=0.0, hands=0.0, solver_success=False, fault="I could not find a motion.")
        head_kept, hands_kept = max(head, whole, 0.20) + 0.01, max(hands, whole, 0.05) + 0.01
        return Plan(head_kept >= 0.28, head=head_kept, hands=hands_kept)

    def grounding(self, plan):
        return Measured(plan)

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return self.grounding(baseline)


def session_with(scorer_for, value, planner=None, speed=None):
    scenario = load_scenario("tea_and_face")
    s = RepairSession(planner or HandoverPlanner(), scenario, method="eig-multi", scorer=scorer_for(scenario))
    s.start()
    whole = s.tree.by_key[WHOLE].constraint.with_value("distance", value)
    s.active.append(ActiveConstraint(whole))
    s._pending.append(s.active[-1])
    if speed is not None:
        s.active.append(ActiveConstraint(s.tree.by_key[SPEED].constraint.with_value("speed", speed)))
        s._pending.append(s.active[-1])
    step = s.replan()
    assert step.kept and not step.repaired
    return s


def value_of(session, key):
    return next(a for a in session.active if a.key == key).constraint.value("distance")


def test_still_too_close_halves_the_range_past_what_the_plan_keeps(scorer_for):
    # without it "Still too close." took 1.5 times the value in force (14 -> 21 -> 32 cm),
    # one round each, and three rounds ended short of what the person wanted
    s = session_with(scorer_for, 0.14, HandoverPlanner(whole_limit=0.9, head_limit=0.9))
    end = s.explain("Still too close.")
    assert isinstance(end, DialogueEnd) and end.changed
    kept = 0.15  # what the plan in force keeps of all of Alex
    assert value_of(s, WHOLE) == pytest.approx(display_round("distance", math.sqrt(kept * 1.0)))  # 1 m: the farthest asked
    assert s.replan().repaired
    # "a bit" says how much: the step read is kept
    s = session_with(scorer_for, 0.14, HandoverPlanner(whole_limit=0.9, head_limit=0.9))
    s.explain("Still a bit too close.")
    assert value_of(s, WHOLE) < 0.2


def test_the_same_complaint_again_tightens_without_asking(scorer_for):
    # "Still too close." read as a change, said again after its re-plan, asks the same change
    # again: it was answered with "More of the same: shall I ...?", one more question
    s = session_with(scorer_for, 0.05, HandoverPlanner(whole_limit=0.9, head_limit=0.9))
    s.explain("Still a bit too close.")
    first = value_of(s, WHOLE)
    s.replan()
    turn = s.explain("Still a bit too close.")
    assert isinstance(turn, DialogueEnd) and turn.changed and value_of(s, WHOLE) > first


def test_a_whole_that_goes_no_farther_offers_its_part_in_its_place(scorer_for):
    s = session_with(scorer_for, 0.26)
    end = s.explain("Still too close.")
    assert end.changed
    step = s.replan()
    assert step.dropped and value_of(s, WHOLE) == pytest.approx(0.26)  # the value before stays
    offer = step.offer
    assert isinstance(offer, Question) and offer.proposed.key == HEAD  # the hands cannot go farther
    assert "in place of: keep the robot arm at least 26 cm from Alex" in offer.text
    assert 0.27 < offer.suggested <= 0.40
    end = s.answer("yes")
    assert isinstance(end, DialogueEnd) and [a.key for a in s.active] == [HEAD]
    assert s.replan().repaired


def test_no_to_the_part_leaves_the_whole_in_force(scorer_for):
    s = session_with(scorer_for, 0.26)
    s.explain("Still too close.")
    step = s.replan()
    assert step.offer is not None
    end = s.answer("no")
    while isinstance(end, Question):  # the next part, if any
        end = s.answer("no")
    assert isinstance(end, DialogueEnd) and not end.added and [a.key for a in s.active] == [WHOLE]


def test_words_of_one_dimension_change_the_latest_constraint_of_that_kind(scorer_for):
    # "Still too close." with a speed limit added after the distance: it was read for the
    # speed alone, which "close" does not change, and a new dialogue asked from scratch
    s = session_with(scorer_for, 0.14, HandoverPlanner(whole_limit=0.9, head_limit=0.9), speed=0.25)
    end = s.explain("Still too close.")
    assert isinstance(end, DialogueEnd) and end.changed and end.changed[0].new.key == WHOLE


def test_a_value_the_robot_picked_that_does_not_plan_takes_the_nearest_without_asking(scorer_for):
    # "Still too close." read as 39 cm, which the planner cannot do: the person asked for no
    # amount, so "I can keep ... 29 cm here; shall I?" was one more question to the same wish
    s = session_with(scorer_for, 0.14, HandoverPlanner(whole_limit=0.30, head_limit=0.9))
    end = s.explain("Still too close.")
    assert end.changed and end.changed[0].chosen and end.changed[0].after > 0.30
    step = s.replan()
    assert step.kept and step.offer is None and s.offer is None
    assert "the nearest I can do" in step.message
    assert 0.2 < max(a.constraint.value("distance") for a in s.active) <= 0.30
    # the nearest value replaces the value before, which stayed in force when 39 cm failed:
    # two limits of the one constraint were in force at once (the TUI showed both)
    assert [a.key for a in s.active].count(WHOLE) == 1
    # a value the person said is still offered, not taken
    s = session_with(scorer_for, 0.14, HandoverPlanner(whole_limit=0.30, head_limit=0.9))
    s.explain("Still too close, keep 40 cm.")
    step = s.replan()
    assert step.offer is not None and "shall I?" in step.offer.text


def capped_session(scorer_for, scenario):
    """A started session on a planner that keeps the arm at most 15 cm from Alex."""
    s = RepairSession(HandoverPlanner(whole_limit=0.15, head_limit=0.9), scenario, method="eig-multi",
                      scorer=scorer_for(scenario))
    s.start()
    return s


def test_a_value_left_to_the_robot_that_does_not_plan_takes_the_nearest_without_asking(scorer_for):
    # "no idea, you decide" to "How far ...?": the robot picks the middle of the limits people
    # ask for past what the failed run measured (24 cm past 6 cm); the planner can do 15 cm at
    # most, and "I can keep ... 15 cm here; shall I?" asked the person again for an amount
    # they had left to the robot
    from parsec_tui.core.turns import VALUE

    scenario = load_scenario("tea_and_face")
    s = capped_session(scorer_for, scenario)
    turn = s.explain("keep the robot arm away from Alex")
    asked = []
    while isinstance(turn, Question):
        asked.append(turn.kind)
        turn = s.answer("no idea, you decide" if turn.kind == VALUE else "yes")
    assert VALUE in asked and isinstance(turn, DialogueEnd) and [a.key for a in turn.added] == [WHOLE]
    assert turn.added[0].constraint.value("distance") == pytest.approx(0.24, abs=0.011)
    step = s.replan()
    assert step.kept and step.offer is None and s.offer is None
    assert "the nearest I can do" in step.message
    assert 0.06 < value_of(s, WHOLE) <= 0.15
    # a value the person said is still offered, not taken
    s = capped_session(scorer_for, scenario)
    turn = s.explain("keep the robot arm away from Alex")
    while isinstance(turn, Question):
        turn = s.answer("24 cm" if turn.kind == VALUE else "yes")
    step = s.replan()
    assert step.offer is not None and "shall I?" in step.offer.text


def test_a_value_left_to_the_robot_among_two_found_at_once_takes_the_nearest_without_asking(scorer_for):
    # tea_and_face in the TUI: the cup upright at 20 degrees and the arm from Alex "no idea,
    # you decide" (44 cm); together they did not plan, the upright one was kept, and the arm's
    # nearest value was still asked ("I can keep the robot arm at least 25 cm from Alex here")
    from parsec_tui.core.turns import VALUE

    scenario = load_scenario("tea_and_face")
    s = capped_session(scorer_for, scenario)
    turn = s.explain("keep the cup upright, no more than 20 degrees, and keep the robot arm away from Alex")
    while isinstance(turn, Question):
        turn = s.answer("no idea, you decide" if turn.kind == VALUE else "yes")
    assert isinstance(turn, DialogueEnd) and {a.key for a in turn.added} == {"upright(cup, angle)", WHOLE}
    step = s.replan()
    assert step.kept and step.offer is None and s.offer is None
    assert "I took back" in step.message and "The nearest I can do is" in step.message
    assert sorted(a.key for a in s.active) == sorted(["upright(cup, angle)", WHOLE])
    assert 0.06 < value_of(s, WHOLE) <= 0.15
