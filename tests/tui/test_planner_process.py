"""The planner in its own process: the TUI plans through a pipe, carries on when the planner
process is killed mid-solve or hangs, cancels a stuck solve, and handles keys while a plan
is in progress. Ordering, not timing: a plan is held mid-solve (a file the fake child
waits on) while the test acts, so nothing here depends on how fast the machine is."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from parsec_tui.tui.planner_process import ProcessPlanner
from parsec_tui.tui.planners import PlanRecord

from .conftest import HANG, SIZE, make_app, ready, scenario_file, settle, wait_until
from .fakes import HOLD_ENV, NOTICE, SILENT_ENV, STUCK_ENV, evidence_child, fake_child

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def hold(tmp_path, monkeypatch):
    """While the returned file exists, the fake child holds every plan with a constraint."""
    path = tmp_path / "hold"
    path.touch()
    monkeypatch.setenv(HOLD_ENV, str(path))
    return path


def process_app(name="handoff", **kwargs):
    return make_app(name, planner=lambda scenario: ProcessPlanner(scenario, child=fake_child, **kwargs))


async def hold_a_replan(app, pilot, held=True):
    """Explain and answer until the re-plan is held in the child (its progress says so);
    ``held=False``: until the re-plan has started (a child that may already be gone)."""
    await settle(app, pilot, until=ready)
    s = app.repair
    from parsec_tui.core.simulated_user import SimulatedUser

    from .conftest import say_value, type_text

    user = SimulatedUser(s.scenario.domain, s.scenario.intended)
    await type_text(app, pilot, "you spilled my coffee")
    await settle(app, pilot, until=lambda a: a.repair.phase == "asking")
    while s.phase == "asking":
        question = s.question
        answer = user.respond(question)
        if question.kind == "value":
            await type_text(app, pilot, say_value(question, answer.value))
        else:
            await pilot.press("y" if answer.kind == "yes" else "n")
        if not held:
            await wait_until(pilot, lambda: s.question is not question and s.phase != "thinking")
            continue
        await wait_until(pilot, lambda: s.question is not question and s.phase in ("asking", "planning")
                         and (s.phase == "asking" or "held at the gate" in s.plan_pane.status_text))
    if held:
        assert s.planning and "held at the gate" in s.plan_pane.status_text


@pytest.mark.slow
def test_the_ui_process_plans_with_drake_without_importing_it():
    """The real planner in its child: a plan, its evidence and the intent's limits come back as
    plain data, and the process that asked never imported pydrake."""
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        from parsec_tui.core.domain import ActiveConstraint
        from parsec_tui.scenario import load_scenario
        from parsec_tui.tui.planner_process import ProcessPlanner
        scenario = load_scenario("handoff")
        planner = ProcessPlanner(scenario)
        plan = planner.plan([])
        upright = scenario.domain.constraint("upright(cup, angle)")
        evidence = planner.grounding(plan)
        print(type(plan).__name__, plan.success, round(plan.metrics["max_cup_tilt_deg"]),
              round(evidence.measured(upright)), evidence.violated(upright.with_value("angle", 20.0)),
              [l.metric for l in planner.limits()], "pydrake" in sys.modules)
        print(evidence.quantity(upright), "|", evidence.noticed(upright))
        repaired = planner.plan([ActiveConstraint(upright.with_value("angle", 20.0))])
        print(repaired.success, round(repaired.metrics["max_cup_tilt_deg"]))
        planner.close()
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    first, words, second = out.stdout.strip().splitlines()
    kind, success, tilt, measured, violated, limits, drake = first.split(" ", 6)
    assert kind == "PlanRecord" and success == "False" and int(tilt) > 25 and abs(int(measured) - int(tilt)) <= 2
    assert violated == "True" and "max_cup_tilt_deg" in limits and drake == "False"
    assert second.split()[0] == "True"
    quantity, noticed = words.split(" | ")
    assert "tilt" in quantity and noticed.startswith(quantity) and "°" in noticed  # the session's words, from the child


async def test_killing_the_planner_process_mid_solve_is_said_and_the_session_goes_on(hold):
    app = process_app()
    async with app.run_test(size=SIZE) as pilot:
        await hold_a_replan(app, pilot)
        s = app.repair
        killed = s.planner.pid
        os.kill(killed, signal.SIGKILL)
        await settle(app, pilot, until=lambda a: not a.repair.planning)
        errors = [t.text for t in s.conversation.turns if t.who == "error"]
        assert errors and "The planner stopped unexpectedly" in errors[-1] and "Traceback" not in errors[-1]
        assert "the one in force" in errors[-1]
        assert len(s.active) == 1  # the constraint stays: a crash is not an infeasible constraint
        assert s.session.current is s.session.baseline and s.current is s.baseline  # the last good plan, shown
        assert s.phase == "explain" and s.plan_pane.state == "failed"
        hold.unlink()  # a new child plans the next time
        await pilot.press("f5")
        await settle(app, pilot, until=lambda a: a.repair.phase == "done")
        assert s.planner.pid not in (None, killed) and s.plan_pane.state == "success"


async def test_keys_are_handled_while_a_replan_is_in_progress(hold):
    """Each key is handled while the plan is held in the planner process (the file still
    exists, so the plan cannot have finished): typing, a queued answer, help and back."""
    from parsec_tui.tui.screens.help import HelpScreen

    app = process_app()
    async with app.run_test(size=SIZE) as pilot:
        await hold_a_replan(app, pilot)
        s = app.repair
        box = s.answer_bar.input

        def in_progress() -> bool:
            return s.planning and hold.exists() and "held at the gate" in s.plan_pane.status_text

        for key in "more":
            await pilot.press(key)
            assert in_progress()
        assert box.value == "more"
        await pilot.press("enter")
        assert in_progress() and list(s.pending) == ["more"] and box.value == ""
        await pilot.press("f1")
        assert in_progress() and isinstance(app.screen, HelpScreen)
        await pilot.press("escape")
        assert in_progress() and app.screen is s
        hold.unlink()
        await settle(app, pilot, until=lambda a: not a.repair.planning and not a.repair.pending)
        assert s.plan_pane.state == "success"
        assert [t.text for t in s.conversation.turns if t.who == "user"][-1] == "more"  # used, in order


async def test_cancel_stops_a_solve_stuck_in_the_planner_process(hold, monkeypatch):
    monkeypatch.setenv(STUCK_ENV, "1")  # the held plan ignores the cancel request
    app = process_app()
    async with app.run_test(size=SIZE) as pilot:
        await hold_a_replan(app, pilot)
        s = app.repair
        stuck = s.planner._process
        await pilot.press("escape")
        await settle(app, pilot, until=lambda a: not a.repair.planning)
        assert not stuck.is_alive()  # killed: it did not stop by itself
        assert any("cancelled" in t.text.lower() for t in s.conversation.turns[-2:])
        assert len(s.active) == 1 and s.phase == "explain"
        hold.unlink()
        await pilot.press("f5")
        await settle(app, pilot, until=lambda a: a.repair.phase == "done")


async def test_a_planner_process_that_stops_answering_is_said_and_replaced(hold, monkeypatch):
    monkeypatch.setenv(SILENT_ENV, "1")  # the held plan also stops the heartbeat
    app = process_app(hang_after_s=1.0)  # no word for 1 s while planning: hung (the fake never answers)
    async with app.run_test(size=SIZE) as pilot:
        await hold_a_replan(app, pilot, held=False)  # it may be found hung before the test looks
        s = app.repair
        await settle(app, pilot, until=lambda a: not a.repair.planning)
        errors = [t.text for t in s.conversation.turns if t.who == "error"]
        assert errors and "stopped answering" in errors[-1]
        assert s.planner.pid is None and len(s.active) == 1  # killed; a new one starts with the next plan


def test_a_planner_process_that_cannot_start_says_why_and_plans_fail_with_it():
    from types import SimpleNamespace

    planner = ProcessPlanner(SimpleNamespace(path=scenario_file("broken")))  # the child reads the broken file
    try:
        plan = planner.plan([])
        assert isinstance(plan, PlanRecord) and not plan.success and plan.trajectory is None
        assert plan.fault.startswith("I cannot plan here:") and "broken.yaml" in plan.fault
        assert planner.plan([]).fault == plan.fault and planner.pid is None  # said once, not tried again
        assert planner.grounding(plan) is None
    finally:
        planner.close()


def test_the_evidence_in_the_planner_process_answers_all_the_session_asks():
    """Every method of core.grounding.Grounding and the optional ones the session and the
    questioner call (quantity, noticed, focus) reach the grounding in the child, typed; an
    answer that changes while the feasibility check is being made is asked again until the
    check is complete, then kept."""
    import inspect

    from parsec_tui.core.grounding import Grounding
    from parsec_tui.scenario import load_scenario
    from parsec_tui.tui.planner_process import RemoteGrounding

    wanted = {name for name, _ in inspect.getmembers(Grounding, inspect.isfunction) if not name.startswith("_")}
    assert wanted <= set(dir(RemoteGrounding)) and {"quantity", "noticed"} <= set(dir(RemoteGrounding))
    scenario = load_scenario(scenario_file("handoff"))
    planner = ProcessPlanner(scenario, child=evidence_child)
    try:
        evidence = planner.with_feasibility(planner.plan([]), compute=False)
        cup = scenario.domain.constraint("upright(cup, angle)")
        assert evidence.feasibility is True
        evidence.focus([cup])
        assert evidence.violated(cup) is True and evidence.measured(cup) == 0.25 and evidence.movable(cup) is True
        assert evidence.quantity(cup) == "largest tilt from vertical"
        assert evidence.noticed(cup) == "largest tilt from vertical 62° (focus: upright(cup, angle))"
        assert evidence.preview(cup) == "not checked yet"  # the check is still being made
        assert evidence.feasible(cup) is None  # not known yet: asked again next time
        assert evidence.feasible(cup) is True  # the check completed meanwhile
        assert evidence.preview(cup) == "adding upright(cup, angle) would change the tilt"  # asked again too
        assert planner.take_notices() == [NOTICE] and planner.take_notices() == []  # the child's, handed out once
        # what the motion carries with a value: the scene's, so asked once for all the groundings
        assert evidence.carried_with("cup") == {"arm", "gripper", "cup"} and evidence.carried_with("alex") == set()
        asked = evidence.asked
        later = planner.with_feasibility(planner.plan([]), compute=False)  # another plan's evidence
        assert later.carried_with("cup") == {"arm", "gripper", "cup"} and later.asked == 0
        assert evidence.carried_with("cup") == {"arm", "gripper", "cup"} and evidence.asked == asked
        planner.close()  # settled answers are kept: no child needed for them
        assert evidence.feasible(cup) is True and evidence.measured(cup) == 0.25
        assert evidence.carried_with("alex") == set()
    finally:
        planner.close()


def test_a_running_checks_verdicts_and_focus_go_to_its_files_not_to_the_planner_process(tmp_path, monkeypatch):
    """While the check is being made, a first dialogue asks ``feasible`` of every leaf (~450
    requests, each stopping the planner process's candidate in progress) before it can say
    its focus: both are read and written here, in the check's files, as the child's own
    grounding would (the fake child's answers would differ: it says None, and never writes
    the focus)."""
    from parsec_tui.planning import feasibility_cache
    from parsec_tui.scenario import load_scenario

    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(feasibility_cache, "REFRESH_S", 0.0)
    scenario = load_scenario(scenario_file("handoff"))
    cup = scenario.domain.constraint("upright(cup, angle)")
    verdict = feasibility_cache.Verdict(cup.key, False, cup.key, 62.0, None, 0.5, 20.0, "max")
    planner = ProcessPlanner(scenario, child=evidence_child)
    try:
        evidence = planner.with_feasibility(planner.plan([]), compute=False, running=True)
        assert evidence.feasible(cup) is None  # not checked yet
        feasibility_cache.save(scenario, {cup.key: verdict}, complete=False)
        asked = evidence.asked
        assert evidence.feasible(cup.with_value("angle", 10.0)) is False  # stricter than an infeasible limit
        assert evidence.feasible(cup.with_value("angle", 30.0)) is None  # milder: not covered
        evidence.focus([cup])
        assert feasibility_cache.read_focus(scenario) == (cup.key,)
        assert evidence.asked == asked  # none of it went to the child
        assert evidence.preview(cup) == "not checked yet"  # the child's: it measures
    finally:
        planner.close()


@pytest.mark.slow
def test_the_prefetched_plan_and_evidence_give_the_questions_run_asks(tmp_path, monkeypatch):
    """The TUI's planner process plans the trained skill and makes its evidence before it is
    asked; the session's dialogues then ask exactly what ``run`` (the planner in its own
    process, nothing made ahead) asks, and the prefetched answers spare most trips to the child.
    The next start answers the same from the start cache the first one left (no check cached).
    On a scene where the hand holds the thing whose speed is at fault (bottle_to_sam), the
    same questions need what the motion carries with each value (``carried_with``)."""
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path / "cache"))  # the child inherits it
    from parsec_tui.planning.scenario_planner import ScenarioPlanner
    from parsec_tui.scenario import load_scenario
    from parsec_tui.session.repair import RepairSession, SimulatedResponder, drive

    def questions(scenario, planner, explanation):
        asked = []
        session = RepairSession(planner, scenario, method="eig-multi")
        responder = SimulatedResponder(scenario, explanation)
        drive(session, responder, max_iterations=1,
              on_event=lambda kind, data: asked.append(data["question"].text) if kind == "question" else None)
        return asked, session

    # handoff: a value; the choice question. bottle_to_sam: the hand holds the bottle, so
    # the bottle's, the gripper's and the arm's top speeds are one fix (carried_with), which
    # the questioner weighs as one hypothesis: a vague explanation asks otherwise without it.
    cases = {"handoff": ("keep the cup within 20 degrees of upright", "that was bad"),
             "bottle_to_sam": ("that was bad",)}
    for name, explanations in cases.items():
        scenario = load_scenario(name)
        in_process = ScenarioPlanner.from_scenario(scenario)
        for explanation in explanations:
            in_process.problem.forget_last_good()
            expected, _ = questions(scenario, in_process, explanation)
            for start in ("first", "next"):
                planner = ProcessPlanner(scenario, prefetch=True)
                try:
                    asked, session = questions(scenario, planner, explanation)
                    evidence = session._evidence["feasibility"]
                finally:
                    planner.close()
                assert expected and asked == expected, (name, explanation, start)
                assert evidence.known_ahead > 4 * evidence.asked, (evidence.known_ahead, evidence.asked)  # ahead
                if start == "next":  # from the file the first start's child left
                    assert evidence.settled and planner._start_given, explanation
        if name == "bottle_to_sam":  # what made the questions the same: the one-fix leaves, from the table
            assert planner.carried["bottle"] == {"arm", "gripper", "bottle"} and planner.carried["elbow"] == {"elbow"}


class FakeChild:
    """The child's side of the pipe, for a ``Server`` run in a thread: its requests, what it sent."""

    def __init__(self):
        import queue
        import threading

        self.requests = queue.SimpleQueue()
        self.cancel = threading.Event()
        self.sent = []

    def send(self, message):
        self.sent.append(message)


def test_the_planner_process_helps_a_check_between_requests_and_stops_for_one():
    """While a check is being made, the child checks candidates when it has no request; a
    request stops the candidate in progress (no verdict), is answered, and the help goes on."""
    import queue
    import threading

    from parsec_tui.scenario import load_scenario
    from parsec_tui.tui.planner_process import Server

    from .fakes import FakePlanner

    class Helper:
        def __init__(self):
            self.steps, self.stopped = 0, 0
            self.inside = threading.Event()

        def step(self, cancelled=None):
            self.steps += 1
            self.inside.set()
            while not cancelled():  # a long solve, until a request comes
                threading.Event().wait(0.001)
            self.stopped += 1
            self.inside.clear()
            return self.steps < 3

    child = FakeChild()
    server = Server(FakePlanner(load_scenario(scenario_file("handoff"))), child)
    server.helper = helper = Helper()
    loop = threading.Thread(target=server.loop, daemon=True)
    loop.start()
    for request in (1, 2):
        assert helper.inside.wait(300)
        child.requests.put(("plan", request, [], True))
        end = time.monotonic() + HANG  # a hang detector, not a speed check
        while not any(m[0] == "result" and m[1] == request for m in child.sent):
            assert time.monotonic() < end, f"no result for request {request}"
            threading.Event().wait(0.001)
    assert helper.inside.wait(300)  # helping again after the second request
    child.requests.put(None)
    loop.join(300)
    assert not loop.is_alive() and helper.stopped == helper.steps == 3 and server.helper is None


def test_the_planner_process_helps_only_once_the_requests_are_quiet():
    """A dialogue asks its questions a few milliseconds apart: a candidate started between
    two would be stopped by the next (its work lost, the question waiting for the solver).
    The help starts once no request has come for HELP_QUIET_S (on the server's clock, here
    a fake one that moves a tenth of that at each look)."""
    import queue
    import threading

    from parsec_tui.scenario import load_scenario
    from parsec_tui.tui.planner_process import HELP_QUIET_S, Server

    from .fakes import FakePlanner

    now = [0.0]

    def clock():
        now[0] += HELP_QUIET_S / 10
        return now[0]

    class Child(FakeChild):
        def send(self, message):
            super().send(message)
            if message[0] == "result":
                self.answered_at = now[0]

    class Helper:
        def step(self, cancelled=None):
            self.quiet = now[0] - child.answered_at
            child.requests.put(None)  # the end
            return False

    child = Child()
    server = Server(FakePlanner(load_scenario(scenario_file("handoff"))), child)
    server.clock = clock
    server.helper = helper = Helper()
    child.requests.put(("grounding", 1, 1))
    loop = threading.Thread(target=server.loop, daemon=True)
    loop.start()
    loop.join(300)
    assert not loop.is_alive() and [m[0] for m in child.sent] == ["result"]
    assert helper.quiet >= HELP_QUIET_S  # not at once after the answer
