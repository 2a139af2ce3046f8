"""Pilot tests of the whole TUI flow: explanation → questions → constraint → re-plan, with a
fake planner (no Drake) and the real WordNet scorer. The TUI is a view on a RepairSession:
these tests check what the person sees and what the session did."""
from __future__ import annotations

import json
import threading

import pytest

from .conftest import (
    SCENARIOS,
    SIZE,
    answer_as,
    answer_into_a_held_plan,
    drive,
    explain_until_asked,
    make_app,
    ready,
    say_value,
    settle,
    type_text,
    wait_until,
)
from .fakes import FakePlanner

EXPLANATIONS = {
    "handoff": "you spilled my coffee",
    "pouring": "the water should go into the bowl",
    "cleaning": "you came too close to me",
}


def texts(screen) -> list[str]:
    return [t.text for t in screen.conversation.turns]


@pytest.mark.parametrize("name", SCENARIOS)
async def test_whole_flow_repairs_the_skill(name, data_dir):
    app = make_app(name, data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS[name])
        s = app.repair
        assert s.phase == "done", texts(s)
        assert [a.constraint.key for a in s.active] == [c.key for c in s.scenario.intended]
        assert s.active[0].constraint == s.scenario.intended[0]  # value included
        assert s.plan_pane.state == "success"
        assert any(t.startswith("Done") for t in texts(s))
        assert s.tree_pane.tree_view.marked()  # asked nodes are marked in the tree
        # the planner saw no constraint first (the failing run), then the repair
        assert s.planner.calls[0] == [] and s.planner.calls[-1] == [s.active[0].constraint.key]
        assert s.session.repaired  # the session, not the screen, decided it
        log_path = s.session_log.path
    records = [json.loads(line) for line in log_path.read_text().splitlines()]
    events = [r["event"] for r in records]
    assert events[0] == "scenario" and "explanation" in events and "constraint" in events
    assert [r for r in records if r["event"] == "plan"][-1]["success"] is True


async def test_first_screen_says_how_the_skill_failed_without_waiting():
    """The failure is told before WordNet or the planner are ready (they load in the background)."""
    gate = threading.Event()

    def slow_planner(scenario):
        gate.wait(300)  # stands in for starting the planner process
        return FakePlanner(scenario)

    def slow_scorer(scenario):
        gate.wait(300)  # stands in for loading WordNet
        from .conftest import cached_scorer

        return cached_scorer(scenario)

    app = make_app("handoff", planner=slow_planner)
    app.scorer_factory = slow_scorer
    try:
        async with app.run_test(size=SIZE) as pilot:
            s = app.repair
            # the gate stays shut: whatever is shown was shown without the planner or WordNet
            await wait_until(pilot, lambda: bool(s.conversation.turns))
            assert s.planner is None and s.scorer is None
            assert "the cup tilted 44°" in s.conversation.turns[0].text.lower()
            assert s.answer_bar.mode == "explain"
            gate.set()
    finally:
        gate.set()


async def test_an_explanation_typed_before_the_planner_is_ready_is_queued_and_used():
    gate = threading.Event()

    def slow_planner(scenario):
        gate.wait(300)
        return FakePlanner(scenario)

    app = make_app("handoff", planner=slow_planner)
    try:
        async with app.run_test(size=SIZE) as pilot:
            s = app.repair
            await wait_until(pilot, lambda: s.phase == "explain")
            await type_text(app, pilot, "keep the cup upright")
            assert list(s.pending) == ["keep the cup upright"] and s.session is None
            assert "keep the cup upright" in str(s.answer_bar.query_one("#pending").render())
            gate.set()
            await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
            assert not s.pending and "keep the cup upright" in texts(s)
    finally:
        gate.set()


async def test_typed_words_answer_yes_no_questions():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "the cup tilted too much")
        s = app.repair
        first = s.question
        await type_text(app, pilot, "nope")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        assert s.tree_pane.tree_view.marks[id(first.node)] == "no"
        assert s.conversation.turns[-2].text == "nope"


def _upright(question) -> bool:
    return question.node.constraint is None or question.node.constraint.key == "upright(cup, angle)"


async def ask_until_the_value_question(app, pilot):
    """Explain the tilt and say yes to what leads to it, until its value is asked."""
    await explain_until_asked(app, pilot, "keep the cup upright")
    s = app.repair
    while s.question.kind != "value":
        await pilot.press("y" if _upright(s.question) else "n")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
    return s


async def test_a_bad_answer_gets_a_friendly_line_and_the_question_stays():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        s = await ask_until_the_value_question(app, pilot)
        value_question = s.question
        await type_text(app, pilot, "banana")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        assert s.conversation.turns[-1].who == "error"
        assert s.question is value_question and s.session.question is value_question
        await type_text(app, pilot, "a foot")  # a distance for an angle question: also refused
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        assert s.conversation.turns[-1].who == "error"
        await type_text(app, pilot, "20°")
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain"))
        assert s.phase == "done"
        assert s.active[0].constraint.value("angle") == 20.0


async def test_undo_takes_the_constraint_back_and_plans_again():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        s = app.repair
        assert s.phase == "done"
        await pilot.press("ctrl+z")
        await settle(app, pilot, until=lambda a: a.repair.phase in ("explain", "done") and not a.repair.planning)
        assert s.active == []
        assert s.planner.calls[-1] == []
        assert s.plan_pane.state == "failed"
        assert s.phase == "explain"
        assert any(r["event"] == "undo" for r in s.session_log.records)


async def test_undo_during_a_question_closes_it_and_plans_again():
    """ctrl+z while a question is open: the question was about the plan before the change,
    so it is set aside, the constraint is taken back, and the skill is planned again."""
    app = make_app("cleaning")
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, "you came too close to me", user=_wants(app, "upright(cup, angle)", angle=20.0))
        s = app.repair
        assert [a.key for a in s.active] == ["upright(cup, angle)"] and s.phase == "explain"  # still failing
        calls = len(s.planner.calls)
        await type_text(app, pilot, "you came too close to me")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        stale = s.question
        await pilot.press("ctrl+z")
        await settle(app, pilot, until=lambda a: a.repair.phase == "explain" and not a.repair.planning)
        assert s.active == [] and s.question is None and s.session.question is None
        assert s.planner.calls[calls:] == [[]]  # re-planned without the constraint
        assert s.answer_bar.mode == "explain" and s.answer_bar.prompt.question is None
        assert any("set the open question aside" in t for t in texts(s))
        assert stale.text in texts(s)
        events = [r["event"] for r in s.session_log.records]
        assert events[-3:] == ["outcome", "undo", "plan"] or events[-4:-1] == ["outcome", "undo", "plan"]


def _wants(app, key: str, **values):
    from parsec_tui.core.simulated_user import SimulatedUser
    from parsec_tui.scenario import load_scenario

    from .conftest import scenario_file

    scenario = load_scenario(scenario_file("cleaning"))
    c = scenario.domain.constraint(key)
    for lifted, v in values.items():
        c = c.with_value(lifted, v)
    return SimulatedUser(scenario.domain, [c])


async def test_an_infeasible_constraint_is_taken_back_as_run_does():
    """The one infeasible-constraint policy (the session's): taken back, the last plan that
    worked is kept and shown, said in the session's own sentence."""
    from parsec_tui.core.simulated_user import SimulatedUser

    app = make_app("cleaning")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        far = s.scenario.intended[0].with_value("distance", 3.0)  # the fake planner finds no plan beyond 2 m
        await drive(app, pilot, "you came too close to me", user=SimulatedUser(s.scenario.domain, [far]))
        assert s.phase == "explain" and s.active == []  # taken back
        assert s.current is s.baseline  # the plan shown is the one in force
        said = [t.text for t in s.conversation.turns if "took it back" in t.text]
        assert said and "the last plan that worked is kept" in said[0]
        assert any(r["event"] == "dropped" for r in s.session_log.records)
        assert s.plan_pane.state == "failed" and "did not work" in s.plan_pane.status_text


async def test_a_planner_fault_is_one_line_not_a_traceback():
    app = make_app("handoff", planner=lambda sc: FakePlanner(sc, raise_on_constraints="SNOPT exited with code 41"))
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        s = app.repair
        assert s.phase == "explain"
        errors = [t.text for t in s.conversation.turns if t.who == "error"]
        assert errors and "SNOPT exited with code 41" in errors[-1] and "Traceback" not in errors[-1]
        assert s.plan_pane.state == "failed"


async def test_a_planner_that_cannot_load_leaves_the_dialogue_usable():
    def no_planner(scenario):
        raise ImportError("No module named 'pydrake'")

    app = make_app("handoff", planner=no_planner)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        s = app.repair
        assert any("pydrake" in t.text for t in s.conversation.turns if t.who == "error")
        await type_text(app, pilot, "the cup tilted")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        from parsec_tui.core.simulated_user import SimulatedUser

        await answer_as(app, pilot, SimulatedUser(s.scenario.domain, s.scenario.intended))
        assert s.phase == "explain"  # nothing hangs; the plan says why it failed
        assert any("pydrake" in t for t in texts(s)[-2:])


async def test_a_long_plan_can_be_cancelled():
    gate = threading.Event()
    app = make_app("handoff", planner=lambda sc: FakePlanner(sc, gate=gate))
    try:
        async with app.run_test(size=SIZE) as pilot:
            await answer_into_a_held_plan(app, pilot, EXPLANATIONS["handoff"])
            s = app.repair
            assert s.planning and s.planner.waiting.is_set()
            await pilot.press("escape")
            await wait_until(pilot, lambda: not s.planning)
            assert s.plan_pane.state == "idle"
            assert "cancel" in s.conversation.turns[-1].text.lower()
            assert s.phase == "explain"  # the person can still explain while nothing is planned
            assert len(s.active) == 1  # a cancelled plan takes nothing back
    finally:
        gate.set()


async def test_a_broken_scenario_file_is_explained_and_another_can_be_picked():
    app = make_app("broken")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.repair.phase == "broken")
        s = app.repair
        error = s.conversation.turns[-1]
        assert error.who == "error" and "broken.yaml" in error.text and "ctrl+o" in error.text
        await pilot.press("ctrl+o")
        await pilot.pause()
        from parsec_tui.tui.screens.scenario_picker import ScenarioPicker

        assert isinstance(app.screen, ScenarioPicker)
        picker = app.screen
        index = [p.stem for p in picker.files].index("pouring")
        picker.query_one("OptionList").highlighted = index
        await pilot.press("enter")
        await settle(app, pilot, until=ready)
        assert s.scenario.name == "pouring"


async def test_restart_forgets_constraints(data_dir):
    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        s = app.repair
        first = s.session_log.path
        old = s.planner
        await pilot.press("ctrl+r")
        await settle(app, pilot, until=lambda a: ready(a) and a.repair.plan_pane.state == "failed")
        assert s.active == [] and s.session_log.path != first
        assert [t.who for t in s.conversation.turns] == ["robot"] * len(s.conversation.turns)  # a new start
        assert old.closed  # the old planner was let go


async def test_save_writes_a_script_and_a_plain_transcript(data_dir):
    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        await pilot.press("ctrl+s")
        await pilot.pause()
        s = app.repair
    saved = [r for r in s.session_log.records if r["event"] == "saved"][0]
    from pathlib import Path

    script = Path(saved["script"]).read_text()
    assert f"explain: {EXPLANATIONS['handoff']}" in script
    assert "answer: yes" in script
    assert "Robot:" in Path(saved["text"]).read_text()
    assert any("--script" in t and t.startswith("Saved") for t in texts(s))  # the whole path, unbroken


async def test_help_lists_the_keys_and_closes():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f1")
        await pilot.pause()
        from parsec_tui.tui.screens.help import HelpScreen

        assert isinstance(app.screen, HelpScreen)
        keys = [k for k, _ in app.screen.app_bindings]
        assert {"ctrl+z", "ctrl+r", "ctrl+o", "ctrl+s", "f5", "escape", "ctrl+t"} <= set(keys)
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, HelpScreen)


async def test_the_command_palette_lists_only_what_can_run_now():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        titles = {c.title for c in app.get_system_commands(app.screen)}
        assert {"Help", "Restart", "Switch scenario", "Save session", "Plan again", "Quit"} <= titles
        assert "Cancel plan" not in titles and "Undo last constraint" not in titles  # nothing runs, nothing to undo
        assert not titles & {"Theme", "Keys", "Screenshot", "Maximize"}  # Textual's own entries are not mixed in


async def test_the_saved_script_is_what_run_script_reads(data_dir):
    from parsec_tui.session.script import parse_script

    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        s = app.repair
        s.constraints_pane.query_one("ConstraintTable").focus()
        await pilot.press("m")  # the found constraint becomes a cost
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain") and not a.repair.planning)
        assert s.active[0].mode == "cost"
        await pilot.press("ctrl+s")
        await pilot.pause()
    saved = [r for r in s.session_log.records if r["event"] == "saved"][0]
    script = parse_script(open(saved["script"]).read(), saved["script"])
    assert len(script.iterations) == 1
    iteration = script.iterations[0]
    assert iteration.explanation.text == EXPLANATIONS["handoff"]
    assert iteration.mode == "cost"
    answers = [r["text"] for r in s.session_log.records if r["event"] == "answer"]
    assert [a.text for a in iteration.answers] == answers


async def test_buttons_answer_and_not_sure_is_accepted():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "the cup tilted too much")
        s = app.repair
        first = s.question
        await pilot.click("#btn-unsure")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        assert s.conversation.turns[-2].text == "not sure"
        assert s.question is not first
        second = s.question
        await pilot.click("#btn-no")
        await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
        assert s.tree_pane.tree_view.marks[id(second.node)] == "no"
        await pilot.press("i")  # to the text box, then back to the buttons
        assert app.focused is s.answer_bar.input
        await pilot.press("escape")
        await pilot.pause()
        assert app.focused.id == "btn-yes"


def test_an_unknown_method_is_one_line_and_exit_code_2(capsys):
    from parsec_tui.cli import main

    assert main(["--method", "bogus"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("parsec-tui: unknown method 'bogus' (choose from: ") and "Traceback" not in err


async def test_a_value_the_person_did_not_say_is_said_with_how_to_change_it():
    """"not sure" to a value question: the robot chooses the value and says which, as ask does."""
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        s = await ask_until_the_value_question(app, pilot)
        await type_text(app, pilot, "no idea really")
        await settle(app, pilot, until=lambda a: a.repair.phase in ("done", "explain") and not a.repair.planning)
        chosen = s.active[0].constraint.value("angle")
        said = [t for t in texts(s) if t.startswith("I will use ")]
        assert len(said) == 1 and f"{chosen:.0f}°" in said[0] and "say another value to change it" in said[0]


async def test_an_explanation_with_no_known_word_is_said_and_asked_step_by_step(data_dir):
    from .conftest import asking_or_idle

    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=ready)
        await type_text(app, pilot, "blorf zzkt")
        await settle(app, pilot, until=asking_or_idle)
        s = app.repair
        assert any("did not recognise any of those words" in t for t in texts(s))
        assert s.phase == "asking"  # and the dialogue goes on


async def test_a_value_is_answered_with_its_words():
    app = make_app("cleaning")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "you came too close to me")
        s = app.repair
        from parsec_tui.core.simulated_user import SimulatedUser

        user = SimulatedUser(s.scenario.domain, s.scenario.intended)
        while s.phase == "asking" and s.question.kind != "value":
            await pilot.press("y" if user.respond(s.question).kind == "yes" else "n")
            await settle(app, pilot, until=lambda a: a.repair.phase in ("asking", "explain", "done"))
        assert s.question.kind == "value"
        await type_text(app, pilot, say_value(s.question, 0.5))
        await settle(app, pilot, until=lambda a: a.repair.phase in ("explain", "done") and not a.repair.planning)
        assert s.active[0].constraint.value("distance") == pytest.approx(0.5)


async def test_a_step_of_the_scenario_before_that_ends_after_ctrl_o_is_dropped():
    """The first scenario's planner is still starting when the person opens another
    (ctrl+o); what that step sends when it ends reaches the new screen late and is
    dropped: the session shown is the new scenario's, and the old planner is closed."""
    from .conftest import HANG, scenario_file

    release = threading.Event()
    asked: list[str] = []
    made: dict[str, FakePlanner] = {}

    def planner(scenario):
        asked.append(scenario.name)
        if len(asked) == 1:  # the first scenario's planner: held until the second scenario is open
            release.wait(HANG)
        made[scenario.name] = FakePlanner(scenario)
        return made[scenario.name]

    app = make_app("handoff", planner=planner)
    async with app.run_test(size=SIZE) as pilot:
        s = app.repair
        await wait_until(pilot, lambda: asked == ["handoff"])
        s.start_scenario(scenario_file("pouring"))
        await settle(app, pilot, until=lambda a: ready(a) and a.repair.scenario.name == "pouring")
        new_session = s.session
        release.set()  # the old step ends now: its session and its plan are posted, late
        await wait_until(pilot, lambda: "handoff" in made and made["handoff"].closed)
        await settle(app, pilot)
        assert s.session is new_session and s.session.scenario.name == "pouring"
        assert s.planner is made["pouring"] and not made["pouring"].closed
        assert s.baseline is not None and s.phase == "explain"


async def test_after_a_fix_that_still_fails_enter_alone_hears_the_explanation_again(tmp_path, data_dir):
    # two faults said in one sentence: the first fix is found, the plan still fails, and the
    # person had to type the sentence again for the dialogue to go on with the rest of it
    from pathlib import Path

    from parsec_tui.core.simulated_user import SimulatedUser
    from parsec_tui.tui.app import ParsecApp

    from .conftest import FIXTURES, asking_or_idle, cached_scorer

    kitchen = Path(__file__).resolve().parents[2] / "scenarios" / "domains" / "kitchen.yaml"
    text = (FIXTURES / "handoff.yaml").read_text().replace("domain: ../../../scenarios/domains/kitchen.yaml",
                                                            f"domain: {kitchen}")
    text = text.replace("example_explanation:", "  - constraint: min_distance(arm, alex, distance)\n"
                                                "    values: {distance: 30 cm}\nexample_explanation:")
    path = tmp_path / "two_faults.yaml"
    path.write_text(text)
    app = ParsecApp(path, planner_factory=lambda scenario: FakePlanner(scenario), scorer_factory=cached_scorer,
                    data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        said = "keep the cup upright"
        await drive(app, pilot, said)
        s = app.repair
        assert s.phase == "explain" and len(s.active) == 1, texts(s)  # one fix in force, still failing
        assert texts(s)[-1].endswith("(Enter alone goes on with what you said before.)")
        assert s.answer_bar.input.placeholder == "Enter: use what you said"
        await type_text(app, pilot, "")
        await settle(app, pilot, until=asking_or_idle)
        assert texts(s).count(said) == 2 and s.phase == "asking"
        await answer_as(app, pilot, SimulatedUser(s.scenario.domain, s.scenario.intended))
        assert s.phase == "done" and {a.key for a in s.active} == {c.key for c in s.scenario.intended}
        # a new explanation is not offered again once the skill works
        assert s.answer_bar.input.placeholder != "Enter: use what you said"
