"""The start cache: the trained skill's plan and the first dialogue's evidence, kept on disk
by the planner process and read by the TUI's process at the next start, so the first
question never waits for the planner process (nor imports pydrake). Ordering, not timing:
a child that never becomes ready shows what is answered without it."""
from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from parsec_tui.tui import start_cache
from parsec_tui.tui.planner_process import PREFETCHED_GROUNDING, PREFETCHED_PLAN, ProcessPlanner, keep_start
from parsec_tui.tui.planners import PlanHandle, PlanRecord
from parsec_tui.tui.ports import MetricLimit

from .conftest import scenario_file
from .fakes import fake_child

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A cache folder of the test's own (the planner process inherits it)."""
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


@pytest.fixture
def scenario():
    from parsec_tui.scenario import load_scenario

    return load_scenario(scenario_file("handoff"))


def never_ready(conn, scenario_path, log_level="info", prefetch=None):
    """A planner process that never says it is ready (pydrake still loading, forever)."""
    from parsec_tui.tui.planner_process import quiet_child

    quiet_child(log_level)
    time.sleep(3600)


def kept(scenario, **changes) -> start_cache.StartEvidence:
    cup = scenario.domain.constraint("upright(cup, angle)")
    plan = PlanRecord(False, True, False, 0.1, 0.02, {"max_cup_tilt_deg": 62.0}, ["the cup tilts 62°"], [],
                      fault="The plan does not do what is needed.", samples={"t": [0.0, 1.0]},
                      metric_views={"max_cup_tilt_deg": ("largest cup tilt", "°", 1.0, None)}, moments=[0.6])
    answers = (("movable", cup.key, cup.lifted, True), ("violated", cup.key, cup.lifted, True),
               ("measured", cup.key, cup.lifted, 62.0), ("feasible", cup.key, cup.lifted, None))
    fields = {"plan": plan, "limits": (MetricLimit("max_cup_tilt_deg", at_most=25.0),), "has_check": False,
              "answers": answers}
    fields.update(changes)
    return start_cache.StartEvidence(**fields)


def test_the_first_plan_and_evidence_come_from_the_start_cache_without_the_planner_process(cache, scenario):
    evidence = kept(scenario)
    assert start_cache.store(scenario, start_cache.key(scenario, live=True), evidence)
    planner = ProcessPlanner(scenario, child=never_ready, prefetch=True)
    try:
        plan = planner.plan([], seed_from_last=False)  # the session's first plan (RepairSession.start)
        assert plan.metrics == evidence.plan.metrics and plan.violations == evidence.plan.violations
        assert plan.metric_views == evidence.plan.metric_views and plan.moments == [0.6]
        assert plan.trajectory == PlanHandle(PREFETCHED_PLAN, 1)  # the plan the child makes first
        assert planner.limits() == evidence.limits
        grounding = planner.with_feasibility(plan, compute=False)
        assert grounding.grounding_id == PREFETCHED_GROUNDING and grounding.feasibility is False
        cup = scenario.domain.constraint("upright(cup, angle)")
        assert grounding.movable(cup) is True and grounding.violated(cup) is True and grounding.measured(cup) == 62.0
        grounding.focus([cup])  # no check is being made: nothing to tell the child
        assert grounding.asked == 0 and planner._ready is None  # the child never answered, nor was waited for
        # asked once: a second evidence of the same plan is the child's (nothing kept twice)
        assert planner._start_given
    finally:
        planner.close()


def test_the_start_cache_is_not_used_for_other_calls_or_data(cache, scenario):
    assert start_cache.store(scenario, start_cache.key(scenario, live=True), kept(scenario))
    # a plan with a constraint first, or from the last good plan: not what the child prefetched
    planner = ProcessPlanner(scenario, child=fake_child, prefetch=True)
    try:
        assert planner.plan([], seed_from_last=True).trajectory is not None and planner._start is None
        assert planner.plan([], seed_from_last=False).metrics != kept(scenario).plan.metrics  # the child's
    finally:
        planner.close()
    # a planner that does not prefetch never reads it
    planner = ProcessPlanner(scenario, child=fake_child)
    try:
        assert planner.plan([], seed_from_last=False).metrics != kept(scenario).plan.metrics
    finally:
        planner.close()
    # another key (other data, versions, or previews off) finds nothing
    assert start_cache.load(scenario, live=False) is None
    assert start_cache.key(scenario, live=True) != start_cache.key(scenario, live=False)


def test_a_check_being_made_or_to_be_made_keeps_the_start_cache_out(cache, scenario):
    from parsec_tui.planning import feasibility_cache
    from parsec_tui.planning.feasibility_cache import Verdict

    key = start_cache.key(scenario, live=True)
    assert start_cache.store(scenario, key, kept(scenario))
    assert start_cache.key(scenario, live=True, checks=True) is None  # none cached: the TUI starts one
    verdict = Verdict("upright(cup)", True, "upright(cup)", 62.0, 10.0, 1.0)
    feasibility_cache.save(scenario, {verdict.key: verdict}, complete=False)
    assert start_cache.key(scenario, live=True) is None and start_cache.load(scenario) is None  # it changes still
    feasibility_cache.save(scenario, {verdict.key: verdict}, complete=True)
    complete = start_cache.key(scenario, live=True)
    assert complete not in (None, key) and start_cache.load(scenario) is None  # made for no check: made again
    assert start_cache.key(scenario, live=True, checks=True) == complete


def test_a_damaged_start_cache_is_said_once_and_the_planner_process_answers(cache, scenario):
    path = start_cache.path(scenario)
    path.parent.mkdir(parents=True)
    path.write_text("{ not json")
    planner = ProcessPlanner(scenario, child=fake_child, prefetch=True)
    try:
        plan = planner.plan([], seed_from_last=False)
        assert plan.trajectory is not None and plan.metrics != kept(scenario).plan.metrics  # the child's plan
        notices = planner.take_notices()
        assert len(notices) == 1 and "cannot be read" in notices[0] and str(path) in notices[0]
        assert planner.take_notices() == []
    finally:
        planner.close()
    # content that does not match its digest (edited), and a payload of the wrong shape
    key = start_cache.key(scenario, live=True)
    start_cache.store(scenario, key, kept(scenario))
    record = json.loads(path.read_text())
    record["payload"]["plan"]["metrics"]["max_cup_tilt_deg"] = 1.0
    path.write_text(json.dumps(record))
    assert start_cache.load(scenario) is None
    from parsec_tui.core.disk_cache import write_json

    write_json(path, key, {"plan": {"success": "yes"}, "limits": [], "has_check": False, "answers": []})
    assert start_cache.load(scenario) is None
    said = start_cache.take_notices()
    assert said and all("damaged" in text for text in said)


def test_only_settled_evidence_of_a_plan_in_time_is_kept(cache, scenario):
    """keep_start keeps what the next start will ask for, and nothing else."""
    from types import SimpleNamespace

    evidence = kept(scenario)
    planner = SimpleNamespace(scenario=scenario)
    baseline = PlanRecord(**{**evidence.plan.__dict__, "trajectory": PlanHandle(1, 0)})

    def made(plan=baseline, settled=True):
        return lambda: (plan, False, list(evidence.answers), settled)

    keep_start(planner, evidence.limits, True, made(settled=False))  # a check is being made
    assert not start_cache.path(scenario).exists()
    # the planner ran out of time: how busy the machine was, not the data
    late = PlanRecord(**{**evidence.plan.__dict__, "trajectory": PlanHandle(1, 0), "timed_out": True})
    keep_start(planner, evidence.limits, True, made(plan=late))
    assert not start_cache.path(scenario).exists()
    keep_start(planner, evidence.limits, True, made())
    back = start_cache.load(scenario)
    assert back == evidence


@pytest.mark.slow
def test_the_tui_process_answers_the_first_question_from_the_start_cache_without_pydrake(tmp_path):
    """A first start fills the cache; the next start's first plan, evidence and question come
    from it in a process that never imports pydrake; the feasibility cache's key is read
    without pydrake too (drake's version from its package metadata)."""
    code = textwrap.dedent(f"""
        import os, sys
        sys.path.insert(0, {str(ROOT)!r})
        os.environ["PARSEC_CACHE_DIR"] = {str(tmp_path / "cache")!r}
        from parsec_tui.scenario import load_scenario
        from parsec_tui.session.repair import RepairSession
        from parsec_tui.tui.planner_process import ProcessPlanner

        def main():
            scenario = load_scenario("handoff")
            out = []
            for start in ("first", "next"):
                planner = ProcessPlanner(scenario, prefetch=True)
                session = RepairSession(planner, scenario, method="eig-multi")
                session.start()
                question = session.explain("you spilled the tea, keep the cup upright")
                evidence = session._evidence["feasibility"]
                out.append((start, question.text, evidence.settled, planner._start_given))
                planner.close()
            from parsec_tui.planning import feasibility_cache
            feasibility_cache.cache_key(scenario)
            print(out, "pydrake" in sys.modules, feasibility_cache._drake_version() != "unknown")

        if __name__ == "__main__":
            main()
    """)
    script = tmp_path / "starts.py"
    script.write_text(code)
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert out.returncode == 0, out.stderr[-2000:]
    line = out.stdout.strip().splitlines()[-1]
    starts, drake, versioned = line.rsplit(" ", 2)
    (first, first_q, first_settled, first_cached), (nxt, next_q, next_settled, next_cached) = eval(starts)
    assert not first_settled and not first_cached  # nothing kept yet: the child answered
    assert next_settled and next_cached and next_q == first_q  # from the file, the same question
    assert drake == "False" and versioned == "True"


def test_a_check_to_be_made_starts_before_the_planner_process_is_up(cache, scenario, monkeypatch):
    """No complete feasibility check cached: the start cache's look-up (the session's first
    plan) reads that, and the check starts then, not once pydrake has loaded in the child.
    Ordering, not timing: the child here never becomes ready."""
    import threading

    monkeypatch.delenv("PARSEC_NO_FEASIBILITY", raising=False)
    monkeypatch.delenv("PARSEC_NO_SCREEN", raising=False)

    class Checks:  # FeasibilityChecks' side the planner uses: what was started
        def __init__(self):
            self.started = threading.Event()
            self.calls = []

        def start(self, scenario, *, cached=None):
            self.calls.append(cached)
            self.started.set()
            return True

        def running(self):
            return bool(self.calls)

    checks = Checks()
    planner = ProcessPlanner(scenario, child=never_ready, checks=checks, prefetch=True)
    first = threading.Thread(target=lambda: planner.plan([], seed_from_last=False), daemon=True)
    try:
        first.start()
        assert checks.started.wait(300)  # a hang detector only
        assert planner._ready is None and checks.calls == [False]  # started once, before the child was up
    finally:
        planner.close()
        first.join(300)
    assert not first.is_alive() and checks.calls == [False]
