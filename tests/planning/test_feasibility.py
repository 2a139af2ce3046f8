"""The feasibility check: each candidate re-planned alone; its verdicts feed the dialogue."""

from __future__ import annotations

import os
import time

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from parsec_tui.planning import feasibility, feasibility_cache, grounding_of
from parsec_tui.scenario import load_scenario

# Pouring: the bowl is within the pour's goal region, the vase is not, and the pour itself
# tips the cup over, so "keep the cup upright" cannot hold while pouring.
KEYS = {"above(cup, bowl)", "above(cup, vase)", "upright(cup, angle)", "min_distance(arm, alex, distance)"}


@pytest.fixture(scope="module")
def pouring_check():
    from parsec_tui.planning import PlanningProblem

    scenario = load_scenario("pouring")
    problem = PlanningProblem.from_scenario(scenario)
    baseline = problem.plan([])
    table = feasibility.check(problem, baseline, ParsecTree.build(scenario.domain), scenario.domain, only=KEYS)
    return scenario, problem, baseline, table


def test_the_check_replans_each_candidate_and_says_what_cannot_be_done(pouring_check):
    scenario, problem, baseline, table = pouring_check
    assert set(table) == KEYS
    assert table["above(cup, bowl)"].feasible
    assert table["above(cup, bowl)"].measured_after < 0.1 < table["above(cup, bowl)"].measured_before
    assert not table["above(cup, vase)"].feasible
    assert not table["upright(cup, angle)"].feasible
    # An unknown limit is checked with a mild one the failed plan breaks: 10% further away.
    distance = table["min_distance(arm, alex, distance)"]
    assert distance.feasible and "distance" in distance.planned
    assert problem.last_good is None or problem.last_good is baseline  # checking left the skill alone


def test_the_dialogue_reads_the_check_and_shows_the_replanned_consequence(pouring_check):
    scenario, problem, baseline, table = pouring_check
    plain = grounding_of(problem, baseline)
    screened = plain.with_feasibility(table)
    assert plain.feasible(scenario.domain.constraint("above(cup, vase)")) is None  # a copy, not a change
    vase = scenario.domain.constraint("above(cup, vase)")
    bowl = scenario.domain.constraint("above(cup, bowl)")
    assert screened.feasible(vase) is False and screened.feasible(bowl) is True
    assert "becomes 8 cm in the re-planned motion (it was 49 cm)" in screened.preview(bowl)
    assert "could not find a motion" in screened.preview(vase)
    # the preview names what it measures: it is read beside the plan's verdict ("the pour is
    # 49 cm from the centre of the bowl"), which is the cup's offset, not the arm's
    assert "the horizontal offset of the cup from the centre of the bowl becomes" in screened.preview(bowl)
    arm = scenario.domain.constraint("above(arm, bowl)")
    assert "the horizontal offset of the robot arm from the centre of the bowl" in plain.preview(arm)
    assert baseline.violations[0].startswith("the pour is 49 cm from the centre of the bowl")


def test_feasibility_evidence_shortens_a_vague_dialogue(pouring_check):
    scenario, problem, baseline, table = pouring_check
    tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)

    def questions(grounding):
        counts = []
        for seed in range(3):
            d = Dialogue(tree, scorer, "wrong spot, try again", "eig", seed=seed, grounding=grounding)
            user = SimulatedUser(scenario.domain, scenario.intended, seed=seed)
            q = d.question
            while q is not None:
                q = d.answer(user.respond(q))
            assert d.outcome.constraint.key == "above(cup, bowl)"
            counts.append(d.outcome.yes_no_questions)
        return sum(counts)

    # Only four candidates are checked here; the vase and upright ones drop out.
    plain_grounding = grounding_of(problem, baseline)
    assert questions(plain_grounding.with_feasibility(table)) <= questions(plain_grounding)
    d = Dialogue(tree, scorer, "wrong spot, try again", "eig", seed=0, grounding=plain_grounding.with_feasibility(table))
    screened = {n.constraint.key: p for n, p in d.state.leaf_ranking()}
    d = Dialogue(tree, scorer, "wrong spot, try again", "eig", seed=0, grounding=plain_grounding)
    plain = {n.constraint.key: p for n, p in d.state.leaf_ranking()}
    for key in ("above(cup, vase)", "upright(cup, angle)"):
        assert screened[key] < 0.3 * plain[key]
    assert screened["above(cup, bowl)"] > plain["above(cup, bowl)"]


def test_cache_round_trip_and_stale_files_go(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    assert feasibility_cache.load_cached(scenario) is None
    folder = tmp_path / "feasibility"
    folder.mkdir(parents=True)
    stale, recent, other = (folder / f"{scenario.name}-{'0' * 20}.json", folder / f"{scenario.name}-{'1' * 20}.json",
                            folder / f"{scenario.name}-v2-{'0' * 20}.json")
    for f in (stale, recent, other):
        f.write_text("{}")
    week_ago = time.time() - 8 * 24 * 3600
    os.utime(stale, (week_ago, week_ago))
    os.utime(other, (week_ago, week_ago))
    path = feasibility_cache.save(scenario, table)
    # an old check of this scenario goes; a recent one (another checkout's) and another
    # scenario's whose name starts the same stay
    assert path.exists() and not stale.exists() and recent.exists() and other.exists()
    again = feasibility_cache.load_cached(scenario)
    assert again == table
    path.write_text("not json")  # a broken cache is no cache, not a crash
    assert feasibility_cache.load_cached(scenario) is None


def test_an_unwritable_cache_is_no_cache_not_a_crash(pouring_check, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", "/proc/no-such-place")
    assert feasibility_cache.save(scenario, table) is None
    assert feasibility_cache.load_cached(scenario) is None


def test_a_verdict_covers_only_the_limits_it_implies():
    infeasible = feasibility.Verdict("upright(cup, angle)", False, "", 90.0, None, 0.1, limit=60.0, worst="max")
    assert infeasible.holds_for(None) is False and infeasible.holds_for(60.0) is False
    assert infeasible.holds_for(20.0) is False  # stricter than impossible: impossible
    assert infeasible.holds_for(80.0) is None  # milder: not planned
    feasible = feasibility.Verdict("min_distance(arm, alex, distance)", True, "", 0.11, 0.13, 0.1, limit=0.12, worst="min")
    assert feasible.holds_for(0.05) is True  # a milder lower bound than a feasible one
    assert feasible.holds_for(0.30) is None  # stricter: not planned


@pytest.mark.parametrize("damage", [
    lambda d: {"version": d["version"], "screened": []},                        # K03: the wrong shape
    lambda d: {**d, "verdicts": {k: {**v, "feasible": "no", "limit": "abc"} for k, v in d["verdicts"].items()}},  # K04
    lambda d: {**d, "verdicts": {k: {**v, "feasible": not v["feasible"]} for k, v in d["verdicts"].items()}},  # K05
    lambda d: {**d, "digest": "0" * 64},
    lambda d: [1, 2, 3],
])
def test_a_malformed_or_tampered_cache_is_ignored_with_one_notice(pouring_check, tmp_path, monkeypatch, damage):
    import json

    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    feasibility_cache.take_notices()
    path = feasibility_cache.save(scenario, table)
    assert feasibility_cache.load_cached(scenario) is not None and not feasibility_cache.take_notices()
    path.write_text(json.dumps(damage(json.loads(path.read_text()))))
    assert feasibility_cache.load_cached(scenario) is None
    assert feasibility_cache.load_cached(scenario) is None  # read twice ...
    notices = feasibility_cache.take_notices()
    assert len(notices) == 1 and "unusable" in notices[0]  # ... said once


def test_an_unwritable_cache_dir_is_said_once(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(blocker))  # a file where the folder should be
    feasibility_cache.take_notices()
    assert feasibility_cache.save(scenario, table) is None
    assert feasibility_cache.save(scenario, table) is None
    notices = feasibility_cache.take_notices()
    assert len(notices) == 1 and "cannot write the feasibility cache" in notices[0]


def test_the_check_in_worker_processes_gives_the_same_verdicts_and_writes_as_it_goes(pouring_check, tmp_path,
                                                                                      monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    seen = []
    parallel = feasibility.run_check(scenario, jobs=2, problem=problem, baseline=baseline,
                                     progress=lambda done, total: seen.append((done, total)), only=KEYS)
    assert {k: (v.feasible, v.planned) for k, v in parallel.items()} == \
        {k: (v.feasible, v.planned) for k, v in table.items()}
    assert seen[-1] == (len(KEYS), len(KEYS))
    found = feasibility_cache.load_check(scenario)
    assert found is not None and found[1]  # complete
    assert feasibility_cache.load_cached(scenario) == parallel


_BUILDS_ONCE = """
import json, os, sys
from parsec_tui.planning import feasibility
from parsec_tui.scenario import load_scenario

def children(pid):
    out = []
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                command = f.read()
        except (OSError, ValueError):
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid and b"resource_tracker" not in command:
            out.append(int(entry))
    return out

tree = []
def progress(done, total):  # at the first verdict every worker is up
    if not tree:
        tree.extend(len(children(worker)) for worker in children(os.getpid()))

table = feasibility.run_check(load_scenario("pouring"), jobs=2, progress=progress, only=set(json.loads(sys.argv[1])))
print(json.dumps({"drake": "pydrake" in sys.modules, "tree": tree,
                  "verdicts": {k: [v.feasible, v.planned, v.limit, v.worst] for k, v in table.items()}}))
"""


@pytest.mark.skipif(not (hasattr(os, "fork") and os.path.isdir("/proc/self")), reason="forks; reads /proc")
def test_the_check_builds_the_plant_once_and_its_own_process_needs_no_drake(pouring_check, tmp_path):
    """One worker builds the plant and the failed plan, and the others are copies forked
    from it, built already; a worker says the order, so the check's own process (``parsec-tui
    feasibility``, started beside the TUI's planner on the same two cores) imports no Drake.
    Before, that process and each worker built their own: three builds of ~2 CPU s before
    the workers' first verdicts. The verdicts are the ones planned in one process."""
    import json
    import subprocess
    import sys

    scenario, problem, baseline, table = pouring_check
    env = {**os.environ, "PARSEC_CACHE_DIR": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", _BUILDS_ONCE, json.dumps(sorted(KEYS))], env=env, check=True,
                         capture_output=True, text=True).stdout
    found = json.loads(out.strip().splitlines()[-1])
    assert found["drake"] is False
    assert found["tree"] == [1]  # one worker started, and one copy of it
    assert {k: tuple(v) for k, v in found["verdicts"].items()} == _verdicts(table)
    order = feasibility.candidates(ParsecTree.build(scenario.domain), grounding_of(problem, baseline), scenario.domain)
    assert list(found["verdicts"]) == [c.key for c in order if c.key in KEYS]  # the worker's order is the check's


def test_the_dialogues_focus_is_checked_first():
    order = ["a", "b", "c", "d"]
    assert feasibility.next_candidate(order, (), set()) == "a"
    assert feasibility.next_candidate(order, ("c", "zzz"), set()) == "c"
    assert feasibility.next_candidate(order, ("c",), {"c"}) == "a"
    assert feasibility.next_candidate(order, (), set(order)) is None
    # what another process is planning now comes last, not never (it may stop before its verdict)
    assert feasibility.next_candidate(order, ("c",), {"a"}, {"b", "c"}) == "d"
    assert feasibility.next_candidate(order, (), {"a", "d"}, {"b", "c"}) == "b"
    assert feasibility.next_candidate(order, (), set(order), {"b"}) is None


def test_a_partial_check_says_what_it_has_not_checked_yet(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    bowl_only = {"above(cup, bowl)": table["above(cup, bowl)"]}
    feasibility_cache.save(scenario, bowl_only, complete=False)
    g = feasibility.attach(problem, baseline, scenario, running=True)
    vase = scenario.domain.constraint("above(cup, vase)")
    assert g.feasible(vase) is None and "not checked yet" in g.preview(vase)
    assert g.feasible(scenario.domain.constraint("above(cup, bowl)")) is True
    g.focus([vase])  # the running check is told what the dialogue looks at
    assert feasibility_cache.read_focus(scenario) == ("above(cup, vase)",)
    monkeypatch.setattr(feasibility_cache, "REFRESH_S", 0.0)  # read the file again at once
    feasibility_cache.save(scenario, table, complete=True)  # the check finishes while the person reads
    assert g.feasible(vase) is False


def test_a_candidate_is_not_blamed_for_what_the_failed_plan_breaks_too():
    """over_laptop's trained skill grazes the laptop between samples (its keep-clear is
    broken before any constraint is added): a candidate's plan that grazes it no more is
    not infeasible for that, and a bound broken between the planner's samples is planned
    again with denser samples before it counts. Before both rules the scenario's own
    intended fix, keeping the cup 5 cm from the laptop, was "infeasible"."""
    from parsec_tui.planning import PlanningProblem

    scenario = load_scenario("over_laptop")
    problem = PlanningProblem.from_scenario(scenario)
    baseline = problem.plan([])
    assert baseline.clearance is not None and baseline.clearance < problem.skill.clearance
    keys = {"min_distance(cup, laptop, distance)", "upright(cup, angle)"}
    table = feasibility.check(problem, baseline, ParsecTree.build(scenario.domain), scenario.domain, only=keys)
    assert table["min_distance(cup, laptop, distance)"].feasible
    assert table["min_distance(cup, laptop, distance)"].measured_after >= 0.05
    assert table["upright(cup, angle)"].feasible


def test_own_violations_count_the_clearance_only_when_it_is_worse_than_the_failed_plans():
    from types import SimpleNamespace as Plan

    from parsec_tui.planning.grounding import own_violations

    grazing = Plan(clearance=-0.006, constraint_violations=1)
    assert own_violations(Plan(clearance=None, constraint_violations=0), grazing) == 0
    assert own_violations(Plan(clearance=0.007, constraint_violations=1), grazing) == 0  # less than before
    assert own_violations(Plan(clearance=-0.03, constraint_violations=1), grazing) == 1  # deeper than before
    assert own_violations(Plan(clearance=0.007, constraint_violations=2), grazing) == 1  # its own bound broken
    clean = Plan(clearance=None, constraint_violations=0)
    assert own_violations(Plan(clearance=0.007, constraint_violations=1), clean) == 1  # the skill kept clear


def test_candidates_come_in_the_order_the_first_dialogue_most_likely_needs():
    """By the questioner's prior given the failed plan: each kind of fix alike, so the ~100
    relations the plan breaks outright do not all come before a distance whose violation is
    only probable; within a kind a whole before its parts. child_nearby's intended fix was
    the 115th candidate when ordered by the violation alone."""
    from parsec_tui.planning import PlanningProblem

    scenario = load_scenario("child_nearby")
    problem = PlanningProblem.from_scenario(scenario)
    grounding = grounding_of(problem, problem.plan([]))
    order = [c.key for c in feasibility.candidates(ParsecTree.build(scenario.domain), grounding, scenario.domain)]
    assert order.index("min_distance(arm, child, distance)") < 20
    assert order.index("max_speed(arm, speed)") < order.index("max_speed(elbow, speed)")
    kinds = [key.split("(")[0] for key in order[:20]]
    assert len(set(kinds)) >= 3  # no one kind of fix fills the start


def _verdicts(table):
    return {k: (v.feasible, v.planned, v.limit, v.worst) for k, v in table.items()}


def test_a_loaded_planner_helps_a_check_being_made_and_the_verdicts_are_the_same(pouring_check, tmp_path,
                                                                                 monkeypatch):
    """The TUI's planner process (loaded already) checks the dialogue's focus first while the
    check process starts; the check takes those verdicts instead of planning them, and the
    verdicts are the ones made without the helper."""
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    helper = feasibility.CheckHelper(problem, baseline, scenario)
    feasibility_cache.write_focus(scenario, ["above(cup, vase)", "upright(cup, angle)"])
    assert helper.step() and helper.step()
    assert set(helper.table) == {"above(cup, vase)", "upright(cup, angle)"}  # the focus first
    assert set(feasibility_cache.load_helped(scenario)) == set(helper.table)
    assert _verdicts(helper.table) == _verdicts({k: table[k] for k in helper.table})
    for k, v in helper.table.items():
        assert v.measured_before == pytest.approx(table[k].measured_before)
    planned = []
    checked = feasibility.run_check(scenario, jobs=1, problem=problem, baseline=baseline,
                                    progress=lambda done, total: planned.append(done), only=KEYS)
    assert _verdicts(checked) == _verdicts(table)  # with and without the helper
    assert len(planned) == len(KEYS) - 2  # the check planned only what the helper had not
    assert feasibility_cache.load_cached(scenario) == checked
    assert not feasibility_cache.helped_path(scenario).exists()  # complete: the check holds them
    assert helper.step() is False  # nothing left to help with


def test_a_stopped_helper_makes_no_verdict_and_tries_again(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    # made as the TUI's planner process makes it: beside the evidence its prefetch made,
    # whose measurements it shares (the verdicts are the same, below)
    evidence = feasibility.attach(problem, baseline, scenario, running=True)
    helper = feasibility.CheckHelper(problem, baseline, scenario, evidence)
    assert helper.grounding.sampled is evidence.sampled
    feasibility_cache.write_focus(scenario, ["above(cup, bowl)"])
    assert helper.step(cancelled=lambda: True)  # a request came: stopped, no verdict
    assert helper.table == {} and not feasibility_cache.helped_path(scenario).exists()
    assert helper.step() and set(helper.table) == {"above(cup, bowl)"}  # tried again
    assert _verdicts(helper.table) == _verdicts({"above(cup, bowl)": table["above(cup, bowl)"]})
    assert feasibility_cache.read_planning(scenario, "helper") == set()  # nothing in progress now


def test_the_helper_and_the_check_plan_different_candidates_at_once(pouring_check, tmp_path, monkeypatch):
    """What one is planning now the other leaves (the same candidate twice was one verdict
    fewer before the dialogue needs it), and the check still ends complete."""
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    helper = feasibility.CheckHelper(problem, baseline, scenario)
    feasibility_cache.write_focus(scenario, ["above(cup, bowl)", "above(cup, vase)"])
    feasibility_cache.write_planning(scenario, "check", ["above(cup, bowl)"])  # a worker's, now
    assert helper.step() and set(helper.table) == {"above(cup, vase)"}
    feasibility_cache.write_planning(scenario, "check", [])
    feasibility_cache.write_planning(scenario, "helper", ["above(cup, bowl)"])  # the helper's, now (or it stopped)
    planned = []
    checked = feasibility.run_check(scenario, jobs=1, problem=problem, baseline=baseline,
                                    progress=lambda done, total: planned.append(done), only=KEYS)
    assert _verdicts(checked) == _verdicts(table)  # complete: the one left to the helper was planned last
    assert not feasibility_cache.planning_path(scenario, "helper").exists()


def test_a_running_checks_readers_see_the_helpers_verdicts(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(feasibility_cache, "REFRESH_S", 0.0)
    bowl, vase = (scenario.domain.constraint(k) for k in ("above(cup, bowl)", "above(cup, vase)"))
    feasibility_cache.save(scenario, {bowl.key: table[bowl.key]}, complete=False)
    feasibility_cache.save_helped(scenario, {vase.key: table[vase.key]})
    g = feasibility.attach(problem, baseline, scenario, running=True)
    assert g.feasible(bowl) is True and g.feasible(vase) is False
    feasibility_cache.helped_path(scenario).write_text("{ damaged")
    assert feasibility_cache.load_helped(scenario) == {}  # the check plans those itself
    assert g.feasible(vase) is None


def test_a_running_checks_reader_reads_the_cache_key_once(pouring_check, tmp_path, monkeypatch):
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(feasibility_cache, "REFRESH_S", 0.0)  # every read refreshes
    bowl, vase = (scenario.domain.constraint(k) for k in ("above(cup, bowl)", "above(cup, vase)"))
    feasibility_cache.save(scenario, {bowl.key: table[bowl.key]}, complete=False)
    g = feasibility.attach(problem, baseline, scenario, running=True)
    calls = []
    real_key = feasibility_cache.cache_key
    monkeypatch.setattr(feasibility_cache, "cache_key", lambda s: calls.append(s) or real_key(s))
    assert g.feasible(bowl) is True and g.feasible(vase) is None
    read = len(calls)
    feasibility_cache.save(scenario, table, complete=True)  # (saving reads the key itself)
    del calls[read:]
    assert g.feasible(vase) is False  # read again, with the key it read first
    assert len(calls) <= 1


def test_a_verdict_is_the_same_with_the_intent_left_unjudged(pouring_check, monkeypatch):
    """check_one plans each candidate with intent=False (the verdict reads only the
    constraint and the clearance): every verdict is the one a full verification gives."""
    scenario, problem, baseline, table = pouring_check
    g = grounding_of(problem, baseline)
    full_plan = problem.plan
    tree = ParsecTree.build(scenario.domain)
    keys = [c.key for c in feasibility.candidates(tree, g, scenario.domain)][::7]
    assert len(keys) >= 4
    light = feasibility.check(problem, baseline, tree, scenario.domain, only=set(keys))
    monkeypatch.setattr(problem, "plan", lambda *a, **k: full_plan(*a, **{**k, "intent": True}))
    full = feasibility.check(problem, baseline, tree, scenario.domain, only=set(keys))

    def fields(t):
        return {k: (v.feasible, v.planned, v.measured_before, v.measured_after, v.limit, v.worst) for k, v in t.items()}

    assert fields(light) == fields(full) and set(full) == set(keys) & set(full)
    assert any(v.feasible for v in full.values()) and not all(v.feasible for v in full.values())


def test_a_plan_with_the_intent_unjudged_claims_no_success(pouring_check):
    """intent=False verifies the constraints and the clearance only: it cannot say the skill
    is repaired, so neither success nor intent_ok is claimed (they were True)."""
    _, problem, _, _ = pouring_check
    light = problem.plan([], seed_from_last=False, remember=False, intent=False)
    assert light.solver_success and light.trajectory is not None
    assert light.success is False and light.intent_ok is False


def test_a_check_saves_under_the_key_it_read_once(pouring_check, tmp_path, monkeypatch):
    """A running check saves its table twice a second; the key reads every model file
    (~0.07 CPU s), so a check passes the one it read at its start."""
    scenario, problem, baseline, table = pouring_check
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    key = feasibility_cache.cache_key(scenario)

    def no_key(_scenario):
        raise AssertionError("the key was read again")

    monkeypatch.setattr(feasibility_cache, "cache_key", no_key)
    path = feasibility_cache.save(scenario, table, complete=False, key=key)
    assert path == feasibility_cache.cache_path(scenario, key)
    assert feasibility_cache.load_check(scenario, key)[0] == table


def test_a_preview_on_the_action_names_the_scenario_s_action(pouring_check):
    # "During the action, the horizontal offset ..." (seen at 80x24 on bowl_past_sam, whose
    # questions say "during the placing"): the preview is read beside those questions
    scenario, problem, baseline, _ = pouring_check
    arm = scenario.domain.constraint("above(arm, bowl)")
    words = grounding_of(problem, baseline).preview(arm)
    assert words.startswith(f"During {scenario.domain.action}, ") and scenario.domain.action != "the action"


def test_a_still_thing_s_part_is_checked_right_after_its_whole():
    # tea_and_face's intended min_distance(arm, alex_head) was checked 79th of 160: the prior
    # puts a whole before its parts and every other kind's instances in between, while the
    # dialogue asks about the head right after Alex
    from parsec_tui.planning.feasibility import parts_after_wholes

    domain = load_scenario("tea_and_face").domain
    ranked = [domain.constraint(k) for k in ("min_distance(arm, alex, distance)", "upright(cup, angle)",
                                             "min_distance(arm, alex_hands, distance)",
                                             "min_distance(gripper, alex, distance)",
                                             "min_distance(arm, alex_head, distance)")]
    moves = {"arm", "gripper", "elbow", "cup"}.__contains__
    assert [c.key for c in parts_after_wholes(ranked, domain, moves)] == [
        "min_distance(arm, alex, distance)", "min_distance(arm, alex_hands, distance)",
        "min_distance(arm, alex_head, distance)", "upright(cup, angle)",
        "min_distance(gripper, alex, distance)"]  # the arm's own part stays where the prior put it
    assert parts_after_wholes(ranked[1:], domain, moves) == ranked[1:]  # no whole checked: as ranked
