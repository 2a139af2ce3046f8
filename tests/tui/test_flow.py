"""Pilot tests of the whole TUI flow: explanation → questions → constraint → re-plan."""
from __future__ import annotations

import json

import pytest

from .conftest import SCENARIOS, SIZE, drive, explain_until_asked, make_app, settle, type_text, wait_until
from .fakes import FakePlanner

EXPLANATIONS = {
    "handoff": "you spilled my coffee",
    "pouring": "the water should go into the bowl",
    "cleaning": "you came too close to me",
}


@pytest.mark.parametrize("name", SCENARIOS)
async def test_whole_flow_repairs_the_skill(name, data_dir):
    app = make_app(name, data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS[name])
        assert app.phase == "done", [t.text for t in app.conversation.turns]
        assert [a.constraint.key for a in app.active] == [c.key for c in app.scenario.intended]
        assert app.active[0].constraint == app.scenario.intended[0]  # value included
        assert app.plan_pane.state == "success"
        texts = [t.text for t in app.conversation.turns]
        assert any(t.startswith("Done") for t in texts)
        assert app.tree_pane.tree_view.marked()  # asked nodes are marked in the tree
        # the planner saw no constraint first (the failing run), then the repair
        assert app.planner.calls[0] == [] and app.planner.calls[-1] == [app.active[0].constraint.key]
    records = [json.loads(line) for line in app.transcript.path.read_text().splitlines()]
    events = [r["event"] for r in records]
    assert events[0] == "scenario" and "explanation" in events and "constraint" in events
    assert records[-1]["event"] == "plan" and records[-1]["success"] is True


async def test_first_screen_says_how_the_skill_failed_without_waiting():
    """The failure is told before WordNet or the planner are ready (they load in workers)."""
    import threading

    gate = threading.Event()

    def slow_planner(scenario):
        gate.wait(300)  # stands in for `import pydrake` + building the plant
        return FakePlanner(scenario)

    def slow_scorer(scenario):
        gate.wait(300)  # stands in for loading WordNet
        from .conftest import cached_scorer

        return cached_scorer(scenario)

    app = make_app("handoff", planner=slow_planner)
    app.scorer_factory = slow_scorer
    try:
        async with app.run_test(size=SIZE) as pilot:
            # the gate stays shut: whatever is shown was shown without the planner or WordNet
            await wait_until(pilot, lambda: bool(app.conversation.turns))
            assert app.planner is None and app.scorer is None
            assert "the cup tilted 44°" in app.conversation.turns[0].text.lower()
            assert app.answer_bar.mode == "explain"
            gate.set()
    finally:
        gate.set()


async def test_typed_words_answer_yes_no_questions():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "the cup tilted too much")
        first = app.question
        await type_text(app, pilot, "nope")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.tree_pane.tree_view.marks[id(first.node)] == "no"
        assert app.conversation.turns[-2].text == "nope"


async def test_a_bad_answer_gets_a_friendly_line_and_the_question_stays():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "keep the cup upright")
        while app.question.kind != "value":
            key = "y" if app.question.node.constraint is None or app.question.node.constraint.key == "upright(cup, angle)" else "n"
            await pilot.press(key)
            await settle(app, pilot, until=lambda a: a.phase == "asking")
        value_question = app.question
        await type_text(app, pilot, "banana")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.conversation.turns[-1].who == "error"
        assert app.question is value_question
        await type_text(app, pilot, "a foot")  # a distance for an angle question: also refused
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.conversation.turns[-1].who == "error"
        await type_text(app, pilot, "20°")
        await settle(app, pilot, until=lambda a: a.phase in ("done", "explain"))
        assert app.phase == "done"
        assert app.active[0].constraint.value("angle") == 20.0


async def test_undo_removes_the_constraint_and_plans_again():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        assert app.phase == "done"
        await pilot.press("ctrl+z")
        await settle(app, pilot, until=lambda a: a.phase in ("explain", "done"))
        assert app.active == []
        assert app.planner.calls[-1] == []
        assert app.plan_pane.state == "failed"
        assert app.phase == "explain"
        assert any(r["event"] == "undo" for r in app.transcript.records)


async def test_still_failing_asks_again_then_an_infeasible_value_is_reported():
    """Algorithm 1's loop: a constraint that does not fix the skill leads to a new question round."""
    app = make_app("cleaning")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.planner is not None)
        await type_text(app, pilot, "you came too close to me")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        while app.question.kind != "value":
            node = app.question.node
            wanted = {"humans", "robots", "distance", "alex", "arm"}
            key = "y" if set(node.params) <= wanted and (node.constraint is None or node.constraint.key == "min_distance(arm, alex, distance)") else "n"
            await pilot.press(key)
            await settle(app, pilot, until=lambda a: a.phase == "asking")
        await type_text(app, pilot, "3 m")  # the fake planner finds no plan farther than 2 m
        await settle(app, pilot, until=lambda a: a.phase in ("explain", "done"))
        assert app.phase == "explain"
        assert app.plan_pane.state == "failed"
        assert "still fails" in app.conversation.turns[-1].text
        assert app.answer_bar.mode == "explain"  # ready for the next explanation


class BrokenPlanner(FakePlanner):
    def plan(self, constraints, **kwargs):
        if constraints:
            raise RuntimeError("SNOPT exited with code 41")
        return super().plan(constraints, **kwargs)


async def test_a_planner_fault_is_one_line_not_a_traceback():
    app = make_app("handoff", planner=lambda s: BrokenPlanner(s))
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        assert app.phase == "explain"
        errors = [t.text for t in app.conversation.turns if t.who == "error"]
        assert errors and "SNOPT exited with code 41" in errors[-1]
        assert app.plan_pane.state == "failed"


async def test_a_planner_that_cannot_load_leaves_the_dialogue_usable():
    def no_planner(scenario):
        raise ImportError("No module named 'pydrake'")

    app = make_app("handoff", planner=no_planner)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.scorer is not None)
        assert any("pydrake" in t.text for t in app.conversation.turns if t.who == "error")
        await type_text(app, pilot, "the cup tilted")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.question is not None
        await answer_as_intended(app, pilot)
        assert app.active and app.phase == "explain"  # the constraint is kept, nothing hangs
        assert "I cannot plan" in [t.text for t in app.conversation.turns if t.who == "error"][-1]


async def answer_as_intended(app, pilot) -> None:
    from parsec_tui.core.simulated_user import SimulatedUser

    from .conftest import say_value

    user = SimulatedUser(app.scenario.domain, app.scenario.intended)
    while app.phase == "asking":
        answer = user.respond(app.question)
        if app.question.kind == "value":
            await type_text(app, pilot, say_value(app.question, answer.value))
        else:
            await pilot.press("y" if answer.kind == "yes" else "n")
        await settle(app, pilot, until=lambda a: a.phase in ("asking", "explain", "done", "planning"))


async def test_a_constraint_found_before_the_planner_is_ready_is_planned_when_it_is():
    import threading

    gate = threading.Event()
    planners = []

    def slow_planner(scenario):
        gate.wait(30)  # `import pydrake` on a slow machine
        planners.append(FakePlanner(scenario))
        return planners[-1]

    app = make_app("handoff", planner=slow_planner)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: app.phase == "explain" and app.scorer is not None)
        await type_text(app, pilot, "keep the cup upright")
        await wait_until(pilot, lambda: app.phase == "asking")
        from parsec_tui.core.simulated_user import SimulatedUser

        from .conftest import say_value

        user = SimulatedUser(app.scenario.domain, app.scenario.intended)
        while app.phase == "asking":
            question = app.question
            answer = user.respond(question)
            if question.kind == "value":
                app.answer_bar.input.value = say_value(question, answer.value)
                await pilot.press("enter")
            else:
                await pilot.press("y" if answer.kind == "yes" else "n")
            await wait_until(pilot, lambda: app.phase in ("asking", "planning") and app.question is not question)
        assert app.phase == "planning" and app.replan_pending
        gate.set()
        await wait_until(pilot, lambda: app.phase == "done")
        assert planners[0].calls == [[], ["upright(cup, angle)"]]


async def test_a_long_plan_can_be_cancelled():
    app = make_app("handoff", planner=lambda s: FakePlanner(s, delay=30.0))
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: app.plan_running and app.planner is not None)
        await pilot.press("escape")
        await wait_until(pilot, lambda: not app.plan_running)
        assert app.plan_pane.state == "idle"
        assert "cancel" in app.conversation.turns[-1].text.lower()
        assert app.phase == "explain"  # the person can still explain while nothing is planned


async def test_a_broken_scenario_file_is_explained_and_another_can_be_picked():
    app = make_app("broken")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.phase == "broken")
        error = app.conversation.turns[-1]
        assert error.who == "error" and "broken.yaml" in error.text and "ctrl+o" in error.text
        await pilot.press("ctrl+o")
        await pilot.pause()
        from parsec_tui.tui.screens.scenario_picker import ScenarioPicker

        assert isinstance(app.screen, ScenarioPicker)
        picker = app.screen
        index = [p.stem for p in picker.files].index("pouring")
        picker.query_one("OptionList").highlighted = index
        await pilot.press("enter")
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.scenario is not None)
        assert app.scenario.name == "pouring"


async def test_restart_forgets_constraints(data_dir):
    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        first = app.transcript.path
        await pilot.press("ctrl+r")
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.plan_pane.state == "failed")
        assert app.active == [] and app.transcript.path != first
        assert len(app.conversation.turns) == 1


async def test_save_writes_a_script_and_a_plain_transcript(data_dir):
    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        await pilot.press("ctrl+s")
        await pilot.pause()
    saved = [r for r in app.transcript.records if r["event"] == "saved"][0]
    from pathlib import Path

    script = Path(saved["script"]).read_text()
    assert f"explain: {EXPLANATIONS['handoff']}" in script
    assert "answer: yes" in script
    assert "Robot:" in Path(saved["text"]).read_text()


async def test_help_lists_the_keys_and_closes():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await pilot.press("f1")
        await pilot.pause()
        from parsec_tui.tui.screens.help import HelpScreen

        assert isinstance(app.screen, HelpScreen)
        keys = [k for k, _ in app.screen.app_bindings]
        assert {"ctrl+z", "ctrl+r", "ctrl+o", "ctrl+s", "f5", "escape"} <= set(keys)
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, HelpScreen)


async def test_every_action_is_in_the_command_palette():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.phase == "explain")
        titles = {c.title for c in app.get_system_commands(app.screen)}
        assert {"Help", "Undo last constraint", "Plan again", "Cancel plan", "Restart",
                "Switch scenario", "Save session"} <= titles


async def test_the_saved_script_is_what_run_script_reads(data_dir):
    from parsec_tui.session.script import parse_script

    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await drive(app, pilot, EXPLANATIONS["handoff"])
        app.constraints_pane.query_one("ConstraintTable").focus()
        await pilot.press("m")  # the found constraint becomes a cost
        await settle(app, pilot, until=lambda a: a.phase in ("done", "explain"))
        assert app.active[0].mode == "cost"
        await pilot.press("ctrl+s")
        await pilot.pause()
    saved = [r for r in app.transcript.records if r["event"] == "saved"][0]
    script = parse_script(open(saved["script"]).read(), saved["script"])
    assert len(script.iterations) == 1
    iteration = script.iterations[0]
    assert iteration.explanation.text == EXPLANATIONS["handoff"]
    assert iteration.mode == "cost"
    answers = [r["text"] for r in app.transcript.records if r["event"] == "answer"]
    assert [a.text for a in iteration.answers] == answers


async def test_buttons_answer_and_not_sure_is_accepted():
    app = make_app("handoff")
    async with app.run_test(size=SIZE) as pilot:
        await explain_until_asked(app, pilot, "the cup tilted too much")
        first = app.question
        await pilot.click("#btn-unsure")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.conversation.turns[-2].text == "not sure"
        assert app.question is not first
        second = app.question
        await pilot.click("#btn-no")
        await settle(app, pilot, until=lambda a: a.phase == "asking")
        assert app.tree_pane.tree_view.marks[id(second.node)] == "no"
        await pilot.press("i")  # to the text box, then back to the buttons
        assert app.focused is app.answer_bar.input
        await pilot.press("escape")
        await pilot.pause()
        assert app.focused.id == "btn-yes"


def test_an_unknown_method_is_one_line_and_exit_code_2(capsys):
    from parsec_tui.cli import main

    assert main(["--method", "bogus"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("parsec-tui: unknown method 'bogus' (choose from: ") and "Traceback" not in err


async def test_an_explanation_with_no_known_word_is_said_and_asked_step_by_step(data_dir):
    from .conftest import asking_or_idle

    app = make_app("handoff", data_dir=data_dir)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot, until=lambda a: a.phase == "explain" and a.planner is not None)
        await type_text(app, pilot, "blorf zzkt")
        await settle(app, pilot, until=asking_or_idle)
        texts = [t.text for t in app.conversation.turns]
        assert any("did not recognise any of those words" in t for t in texts)
        assert app.phase == "asking"  # and the dialogue goes on
