"""Algorithm 1 end to end, as one repair session: baseline fails, dialogue finds the fix,
re-plan passes verification; a constraint the robot cannot plan with is taken back."""

from __future__ import annotations

import json

import pytest

from parsec_tui.errors import FileError
from parsec_tui.planning import ScenarioPlanner
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import RepairSession, SimulatedResponder, drive
from parsec_tui.session.script import ScriptResponder, parse_script


def repair(problem, scenario, responder, *, scorer=None, on_event=None, **options):
    session = RepairSession(ScenarioPlanner(problem, scenario), scenario, scorer=scorer, **options)
    return drive(session, responder, on_event=on_event)

EXPLANATIONS = {
    "handoff": ("The tea spilled because the cup tilted, keep the cup upright.", "max_cup_tilt_deg", 25, "lower"),
    "pouring": ("You poured next to the bowl, the cup must be above the bowl.", "pour_offset_m", 0.09, "lower"),
    "cleaning": ("The robot arm came too close to me, keep your distance from Alex.", "closest_to_person_m", 0.25,
                 "higher"),
}


@pytest.mark.parametrize("name", sorted(EXPLANATIONS))
def test_full_repair_with_the_simulated_user(problem, scorer_for, name):
    scenario = load_scenario(name)
    explanation, metric, limit, better = EXPLANATIONS[name]
    outcome = repair(problem(name), scenario, SimulatedResponder(scenario, explanation),
                     scorer=scorer_for(scenario))
    record = json.loads(json.dumps(outcome.record))  # JSON-able
    assert record["baseline"]["success"] is False
    assert record["repaired"] is True
    assert len(record["iterations"]) == 1
    iteration = record["iterations"][0]
    assert iteration["constraint"] == scenario.intended[0].key
    assert iteration["plan"]["success"] is True
    before, after = record["baseline"]["metrics"][metric], iteration["plan"]["metrics"][metric]
    if better == "lower":
        assert before > limit >= after
    else:
        assert before < limit <= after
    assert outcome.final.intent_ok and outcome.final.success
    assert record["constraints"] == [{"constraint": scenario.intended[0].key, "mode": "bound",
                                      "values": dict(scenario.intended[0].lifted)}]


def test_a_recorded_simulated_session_replays_from_a_script(problem, scorer_for):
    """Record what the simulated user said as script lines, replay them: same outcome."""
    scenario = load_scenario("cleaning")
    explanation = EXPLANATIONS["cleaning"][0]
    said = []

    def record(kind, data):
        if kind == "question":
            a = data["answer"]
            said.append(f"answer: {a.value * 100:g} cm" if a.kind == "value" else f"answer: {a.kind}")

    simulated = repair(problem("cleaning"), scenario, SimulatedResponder(scenario, explanation),
                       scorer=scorer_for(scenario), on_event=record)
    script = parse_script("\n".join([f"explain: {explanation}", *said]), "session.txt")
    replayed = repair(problem("cleaning"), scenario, ScriptResponder(script), scorer=scorer_for(scenario))
    a, b = simulated.record["iterations"][0], replayed.record["iterations"][0]
    assert b["constraint"] == a["constraint"] == "min_distance(arm, alex, distance)"
    assert b["values"] == {"distance": pytest.approx(0.3)}
    assert (b["yes_no_questions"], b["followups"]) == (a["yes_no_questions"], a["followups"])
    assert replayed.repaired


def test_script_answer_that_does_not_fit_names_its_line(problem, scorer_for):
    scenario = load_scenario("handoff")
    # A weight where a yes or no (or a tilt) is asked. (A bare "12" would be 12°.)
    script = parse_script("# session\nexplain: the cup tilted, keep it upright\nanswer: 12 kg\n", "s.txt")
    with pytest.raises(FileError) as err:
        repair(problem("handoff"), scenario, ScriptResponder(script), scorer=scorer_for(scenario))
    assert "line 3" in str(err.value) and "12" in str(err.value)


def test_running_out_of_script_gives_up_without_repair(problem, scorer_for):
    scenario = load_scenario("pouring")
    script = parse_script("explain: the cup was wrong\n", "s.txt")
    outcome = repair(problem("pouring"), scenario, ScriptResponder(script), scorer=scorer_for(scenario))
    assert outcome.record["repaired"] is False
    assert outcome.record["iterations"][0]["constraint"] is None
    assert outcome.record.get("gave_up") is True
    assert outcome.final is outcome.baseline


def test_a_final_undo_takes_the_constraint_back(problem, scorer_for):
    """A session that repaired the skill and then undid the fix replays as not repaired."""
    scenario = load_scenario("handoff")
    said = []

    def record(kind, data):
        if kind == "question":
            a = data["answer"]
            said.append(f"answer: {a.value:g} degrees" if a.kind == "value" else f"answer: {a.kind}")

    explanation = EXPLANATIONS["handoff"][0]
    repair(problem("handoff"), scenario, SimulatedResponder(scenario, explanation),
           scorer=scorer_for(scenario), on_event=record)
    script = parse_script("\n".join([f"explain: {explanation}", *said, "undo"]), "s.txt")
    outcome = repair(problem("handoff"), scenario, ScriptResponder(script), scorer=scorer_for(scenario))
    assert outcome.record["iterations"][0]["plan"]["success"] is True
    assert outcome.record["undone_at_end"] == 1
    assert outcome.record["repaired"] is False and outcome.active == []
    assert outcome.record["constraints"] == []
