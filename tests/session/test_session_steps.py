"""The repair session step by step (as an event loop drives it), with a planner that
follows the session's Planner protocol and needs no Drake: the infeasible-constraint
policy, undo, the session log, and a replay of the saved script giving the same outcome."""

from __future__ import annotations


from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.turns import Question
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import DialogueEnd, PlanStep, RepairSession, drive
from parsec_tui.session.script import ScriptResponder, parse_script, write_script
from tests.session.fakes import FakePlan

INFEASIBLE = "upright(cup, angle)"  # pouring tips the cup: no motion keeps it upright


Plan = FakePlan


class RulePlanner:
    """Succeeds once every intended constraint is active; any upright constraint is infeasible."""

    def __init__(self, scenario):
        self.intended = {c.key for c in scenario.intended}
        self.calls: list[list[str]] = []

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        keys = [a.key for a in active]
        self.calls.append(keys)
        if INFEASIBLE in keys:
            return Plan(False, solver_success=False, fault="I could not find a motion.", constraints=keys)
        return Plan(self.intended <= set(keys), constraints=keys, violations=[] if self.intended <= set(keys)
                    else ["the pour misses the bowl"])

    def grounding(self, plan):
        return None

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return None


def answer_all(session, turn, user):
    while isinstance(turn, Question):
        turn = session.answer(user.respond(turn))
    return turn


def wanting(scenario, key: str, **values):
    c = scenario.domain.constraint(key)
    for lifted, v in values.items():
        c = c.with_value(lifted, v)
    return SimulatedUser(scenario.domain, [c])


def test_an_infeasible_constraint_is_taken_back_and_said_once():
    scenario = load_scenario("pouring")
    session = RepairSession(RulePlanner(scenario), scenario, method="tree-nlp")
    start = session.start()
    assert isinstance(start, PlanStep) and start.baseline and not start.repaired
    end = answer_all(session, session.explain("keep the cup upright"), wanting(scenario, INFEASIBLE, angle=10.0))
    assert isinstance(end, DialogueEnd) and [a.key for a in end.added] == [INFEASIBLE]
    assert [a.key for a in session.active] == [INFEASIBLE]
    step = session.replan()
    assert not step.kept and [a.key for a in step.dropped] == [INFEASIBLE]
    assert session.active == [] and session.current is session.baseline  # the last plan that worked stays
    assert "took it back" in step.message and "keep the cup upright" in step.message
    # the next dialogue finds the real fix, and the skill is repaired
    end = answer_all(session, session.explain("pour it into the bowl"),
                     SimulatedUser(scenario.domain, scenario.intended))
    step = session.replan()
    assert step.kept and step.repaired and session.repaired
    record = session.finish()
    assert record["iterations"][0]["dropped"] is True and record["repaired"] is True
    assert [c["constraint"] for c in record["constraints"]] == [c.key for c in scenario.intended]


def test_undo_takes_the_last_constraint_back_and_a_cancelled_plan_drops_nothing():
    scenario = load_scenario("pouring")
    session = RepairSession(RulePlanner(scenario), scenario, method="tree-nlp")
    session.start()
    answer_all(session, session.explain("pour it into the bowl"), SimulatedUser(scenario.domain, scenario.intended))
    step = session.replan(cancelled=lambda: True)
    assert step.cancelled and not step.dropped and len(session.active) == 1
    assert session.undo().key == scenario.intended[0].key and session.active == []
    assert session.undo() is None
    assert not session.replan().repaired


def test_a_saved_session_replays_to_the_same_outcome_infeasible_constraint_included():
    scenario = load_scenario("pouring")
    session = RepairSession(RulePlanner(scenario), scenario, method="tree-nlp")
    session.start()
    answer_all(session, session.explain("keep the cup upright"), wanting(scenario, INFEASIBLE, angle=10.0))
    session.replan()  # taken back
    answer_all(session, session.explain("pour it into the bowl"), SimulatedUser(scenario.domain, scenario.intended))
    session.replan()
    live = session.finish()

    text = write_script(session.log.records, scenario.path)
    assert "method: tree-nlp" in text and text.count("explain:") == 2
    replay_planner = RulePlanner(scenario)
    replayed = drive(RepairSession(replay_planner, scenario, method="tree-nlp"),
                     ScriptResponder(parse_script(text, "saved.script"))).record
    for key in ("repaired", "constraints"):
        assert replayed[key] == live[key]
    assert [i.get("dropped", False) for i in replayed["iterations"]] == [True, False]
    assert [(i["constraint"], i["yes_no_questions"], i["followups"]) for i in replayed["iterations"]] == \
        [(i["constraint"], i["yes_no_questions"], i["followups"]) for i in live["iterations"]]


class StartedCheck:
    """The evidence of a feasibility check just started: no verdict yet (an empty table)."""

    checking = True
    feasibility: dict = {}

    def feasible(self, constraint):
        return None


class CheckingPlanner(RulePlanner):
    def grounding(self, plan):
        return object()  # the plan in force's evidence (nothing a tree-nlp dialogue reads)

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return StartedCheck()


def test_a_check_still_without_verdicts_is_a_check_the_session_reads_in_later_rounds():
    """A check just started had an empty table, read as 'no check': the session recorded it
    unused (the log's 'used: false' at every fresh TUI open) and later rounds never read it."""
    from parsec_tui.core.grounding import CheckedAlone, carries_check

    assert carries_check(StartedCheck()) and not carries_check(None) and not carries_check(object())
    scenario = load_scenario("pouring")
    session = RepairSession(CheckingPlanner(scenario), scenario, method="tree-nlp")
    session.start()
    answer_all(session, session.explain("keep the cup upright"), wanting(scenario, INFEASIBLE, angle=10.0))
    assert session.feasibility_used is True
    session.replan()  # taken back (infeasible): the check's evidence again
    answer_all(session, session.explain("pour it into the bowl"), SimulatedUser(scenario.domain, scenario.intended))
    assert session.replan().kept and session.active
    later = session.evidence()
    assert isinstance(later, CheckedAlone) and later.feasible(scenario.intended[0]) is None
