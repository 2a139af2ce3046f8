"""The eval's yardstick: every intended constraint found, over as many rounds as a person
whose skill still fails would explain (``evaluation.rounds``, through ``session.repair.drive``)."""

from dataclasses import dataclass, field

import pytest

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods import METHODS, QueryMethod, register_method
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.state import DialogueState
from parsec_tui.core.tree import ParsecTree
from parsec_tui.evaluation.rounds import PlanCache, Unplanned, run_trial
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import ROUNDS

EXPLANATIONS = ("Keep the cup upright so it does not spill.", "that was bad", "stay away from Alex")


@pytest.fixture(scope="module")
def handoff():
    scenario = load_scenario("handoff")
    scorer = FeedbackScorer(scenario.domain)
    return scenario, ParsecTree.build(scenario.domain), scorer


def one_dialogue(scenario, tree, scorer, grounding, text, method, seed):
    """The eval before rounds: one dialogue, found = its first constraint is intended."""
    user = SimulatedUser(scenario.domain, scenario.intended, seed=seed)
    dialogue = Dialogue(tree, scorer, text, method, seed=seed, scores=scorer.score(text), grounding=grounding)
    question = dialogue.question
    while question is not None:
        question = dialogue.answer(user.respond(question))
    outcome = dialogue.outcome
    found = outcome.constraint is not None and outcome.constraint.key in {c.key for c in scenario.intended}
    return outcome.yes_no_questions, outcome.followups, outcome.choice_questions, found


@pytest.mark.parametrize("grounded", [False, True], ids=["no grounding", "failed plan"])
def test_a_one_fault_scenario_gives_exactly_the_numbers_of_one_dialogue(handoff, grounded, monkeypatch):
    scenario, tree, scorer = handoff
    if grounded:  # the failed plan, with an empty feasibility check (the real one re-plans ~160 candidates)
        from parsec_tui.evaluation.runner import eval_planner
        from parsec_tui.planning import feasibility, feasibility_cache

        for module in (feasibility, feasibility_cache):
            monkeypatch.setattr(module, "load_cached", lambda scenario: {})
        planner = eval_planner(scenario, grounding=True)
        assert isinstance(planner, PlanCache)
        session_plans = planner.for_session()
        baseline = session_plans.plan([], seed_from_last=False)
        grounding = session_plans.with_feasibility(baseline, compute=True, live=False)
        assert grounding is not None
    else:
        planner, grounding = Unplanned(), None
    for text in EXPLANATIONS:
        for method in ("tree-nlp", "eig", "eig-multi"):
            for seed in (0, 1):
                before = one_dialogue(scenario, tree, scorer, grounding, text, method, seed)
                now = run_trial(scenario, tree, scorer, planner, text, method, seed=seed, noise=0.0, limit=500)
                assert before[3], (text, method)  # a truthful person always gets the one fault fixed
                assert (now.questions, now.followups, now.choices, now.found) == before, (text, method, seed)
                assert now.rounds == 1 and now.first_questions == now.questions and now.first_found
    if grounded:
        # found is what the re-plan keeps in force: each constraint set found is planned once
        # (the failed run, planned at set-up, is the one plan more)
        assert 1 <= planner.plans == len(planner._plans) - 1


@pytest.fixture
def leaf_order():
    """A method that proposes the open leaves in tree order: it finds one intended constraint per round."""

    @register_method("test-leaf-order-rounds", "the open leaves in tree order (a test plug-in)")
    class LeafOrder(QueryMethod):
        seen: list = []

        def run(self, state: DialogueState, explanation: str):
            LeafOrder.seen.append((set(state.excluded), state.grounding))
            for leaf in state.tree.leaves:
                if leaf.constraint.key in state.excluded:
                    continue
                if (yield from state.ask(leaf)) == "yes":
                    return (yield from state.resolve(leaf.constraint))
            return None

    yield "test-leaf-order-rounds", LeafOrder.seen
    del METHODS["test-leaf-order-rounds"]


def test_a_second_fault_is_found_in_a_second_round(leaf_order):
    method, seen = leaf_order
    scenario = load_scenario("tea_and_face")
    tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
    text = "You spilled the tea and got way too close to Alex's face."
    outcome = run_trial(scenario, tree, scorer, Unplanned(), text, method, seed=0, noise=0.0, limit=2000)
    intended = {c.key for c in scenario.intended}
    assert outcome.found and outcome.rounds == 2 and outcome.first_found
    assert outcome.first_questions < outcome.questions  # counted over both rounds
    first_round, second_round = (excluded for excluded, _ in seen[-2:])
    assert first_round == set() and len(second_round & intended) == 1  # round 2 excludes what round 1 found
    assert sorted(outcome.found_after) == [1, 2]


def test_a_person_who_gets_nothing_explains_at_most_the_stated_rounds():
    @register_method("test-finds-nothing", "asks nothing, finds nothing (a test plug-in)")
    class Nothing(QueryMethod):
        def run(self, state, explanation):
            return None
            yield  # noqa: unreachable - a generator

    try:
        scenario = load_scenario("tea_and_face")
        tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
        outcome = run_trial(scenario, tree, scorer, Unplanned(), "that was bad", "test-finds-nothing", seed=0,
                            noise=0.0, limit=10)
        assert outcome.rounds == ROUNDS and not outcome.found and outcome.questions == 0
        assert outcome.found_after == (0, 0)
    finally:
        del METHODS["test-finds-nothing"]


@dataclass
class FakePlan:
    constraints: tuple
    success: bool = False
    solver_success: bool = True
    intent_ok: bool = False
    trajectory: object = "a motion"
    constraint_violations: int = 0
    metrics: dict = field(default_factory=dict)
    violations: list = field(default_factory=list)
    fault: str | None = None

    def to_json(self):
        return {"constraints": list(self.constraints)}


class FakePlanner:
    """Plans by name only; the evidence of a plan says which plan it is."""

    def __init__(self):
        self.planned = []

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        self.planned.append(tuple(a.key for a in active))
        return FakePlan(tuple(a.key for a in active))

    def grounding(self, plan):
        return ("evidence of", plan.constraints)

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None, running=False):
        return ("failed run and check", baseline.constraints)


def test_later_rounds_read_the_plan_replanned_with_what_was_found_once_per_constraint_set(leaf_order):
    method, seen = leaf_order
    scenario = load_scenario("tea_and_face")
    tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
    fake = FakePlanner()
    cache = PlanCache(fake)
    for seed in (0, 1):  # two people with the same sentence find the same first constraint
        outcome = run_trial(scenario, tree, scorer, cache, "You spilled the tea.", method, seed=seed, noise=0.0,
                            limit=2000, found_is_enough=True)  # a fake plan never passes an intent
        assert outcome.found and outcome.rounds == 2
    (excluded_1, evidence_1), (excluded_2, evidence_2) = seen[-2:]
    assert evidence_1 == ("failed run and check", ())  # round 1: the failed run and its feasibility check
    assert evidence_2 == ("evidence of", tuple(excluded_2))  # round 2: the plan with round 1's constraint
    # each constraint set planned once for both people: the failed run, round 1's, and both
    # (what is in force at the end is what the last re-plan keeps)
    assert fake.planned == [(), tuple(excluded_2), fake.planned[-1]] and len(fake.planned[-1]) == 2
    assert cache.plans == 3


def test_found_is_decided_by_one_predicate():
    scenario = load_scenario("tea_and_face")
    user = SimulatedUser(scenario.domain, scenario.intended)
    upright, face = scenario.intended
    assert user.missing([]) == [upright, face]
    assert user.missing([upright.with_value("angle", 15.0)]) == [face]  # a value the sentence said still counts
    assert user.missing([face, upright]) == []
    # re-planned with the tilt fixed, the person answers about what still goes wrong
    tree = ParsecTree.build(scenario.domain)
    assert user.wants(tree.leaf(upright.key)) and user.wants(tree.leaf(face.key))
    assert user.still_missing([upright]) == [face]
    assert not user.wants(tree.leaf(upright.key)) and user.wants(tree.leaf(face.key))


class _CarriedBottle:
    """The failed run's evidence where the hand holds the bottle (``carried_with``)."""

    HAND = frozenset({"arm", "gripper", "bottle"})

    def carried_with(self, value):
        return self.HAND if value in self.HAND else frozenset({value})


class _OnePlan(Unplanned):
    def grounding(self, plan):
        return _CarriedBottle()


def test_the_held_thing_s_speed_is_found_as_the_arm_s_when_the_hand_holds_it():
    @register_method("test-bottle-speed", "proposes the bottle's top speed only (a test plug-in)")
    class BottleSpeed(QueryMethod):
        def run(self, state, explanation):
            leaf = state.tree.leaf("max_speed(bottle, speed)")
            if (yield from state.ask(leaf)) == "yes":
                return (yield from state.resolve(leaf.constraint))
            return None

    try:
        scenario = load_scenario("bottle_to_sam")
        assert [c.key for c in scenario.intended] == ["max_speed(arm, speed)"]
        tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
        from parsec_tui.evaluation.rounds import same_fix_leaves

        assert same_fix_leaves(scenario, tree, Unplanned()) == {}  # no plan: the strict leaf only
        same = same_fix_leaves(scenario, tree, _OnePlan())
        assert {c.key for c in same["max_speed(arm, speed)"]} == {"max_speed(gripper, speed)",
                                                                   "max_speed(bottle, speed)"}
        text = "you moved the bottle far too fast"
        strict = run_trial(scenario, tree, scorer, Unplanned(), text, "test-bottle-speed", seed=0, noise=0.0,
                           limit=50, rounds=1)
        held = run_trial(scenario, tree, scorer, Unplanned(), text, "test-bottle-speed", seed=0, noise=0.0,
                         limit=50, rounds=1, same_fix=same)
        assert not strict.found and held.found and held.first_found
    finally:
        del METHODS["test-bottle-speed"]


class RefusingPlanner(FakePlanner):
    """Finds no motion with any constraint added: the session takes back what a dialogue found."""

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        plan = super().plan(active, progress=progress, cancelled=cancelled, seed_from_last=seed_from_last,
                            remember=remember)
        plan.solver_success = not active
        return plan


def test_a_constraint_the_replan_takes_back_is_not_found(leaf_order):
    method, _ = leaf_order
    scenario = load_scenario("handoff")
    tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
    fake = RefusingPlanner()
    outcome = run_trial(scenario, tree, scorer, PlanCache(fake), "Keep the cup upright so it does not spill.",
                        method, seed=0, noise=0.0, limit=2000)
    # the dialogue finds the intended constraint every round, and every re-plan takes it back:
    # it was never in force, so it is not found, and the person explains again each round
    assert not outcome.found and outcome.found_after == (0,) and outcome.rounds == ROUNDS
    assert outcome.first_found  # the old yardstick (the first dialogue's first constraint) still counts it
    assert any(planned for planned in fake.planned)  # it was planned with, and taken back


class _Evidence:
    """A plan's evidence: what it measured, and (for the failed run) the check's verdicts."""

    def __init__(self, plan, verdicts=None):
        self.plan, self.verdicts = plan, verdicts

    def measured(self, constraint):
        return len(self.plan.constraints)

    def feasible(self, constraint):
        return None if self.verdicts is None else self.verdicts.get(constraint.key)


class CheckingPlanner(FakePlanner):
    VERDICTS = {"upright(arm, angle)": False, "max_speed(arm, speed)": True}

    def grounding(self, plan):
        return _Evidence(plan)

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None, running=False):
        self.checked = _Evidence(baseline, self.VERDICTS)
        self.checked.feasibility = self.VERDICTS
        return self.checked


def test_a_later_round_reads_the_plan_in_force_with_the_check_of_each_candidate_alone(leaf_order):
    method, seen = leaf_order
    scenario = load_scenario("tea_and_face")
    tree, scorer = ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)
    outcome = run_trial(scenario, tree, scorer, PlanCache(CheckingPlanner()), "You spilled the tea.", method, seed=0,
                        noise=0.0, limit=2000, found_is_enough=True)  # a fake plan never passes an intent
    assert outcome.rounds == 2
    (_, first), (excluded, later) = seen[-2:]
    upright_arm, speed, other = (tree.by_key[k].constraint for k in
                                 ("upright(arm, angle)", "max_speed(arm, speed)", "max_speed(cup, speed)"))
    assert first.feasible(upright_arm) is False and later.feasible(upright_arm) is False  # not possible alone
    assert later.feasible(speed) is True and later.feasible(other) is None
    assert later.measured(other) == len(excluded) == 1  # measured on the plan in force, not the failed run


def test_nothing_planned_is_a_skill_to_repair_a_planning_fault_is_not():
    """eval's NotPlanned has no motion (None, not a placeholder) and no fault: the session
    repairs it; a plan the planner could not make says why, and there is nothing to repair."""
    from types import SimpleNamespace

    from parsec_tui.evaluation.rounds import NotPlanned
    from parsec_tui.session.repair import not_planned

    assert NotPlanned().trajectory is None and not not_planned(NotPlanned())
    assert not_planned(SimpleNamespace(trajectory=None, fault="The planner failed (no solver)."))
    assert not not_planned(SimpleNamespace(trajectory=object(), fault=None))


def test_the_simulated_responder_hears_what_is_in_force_in_every_driver():
    # `run --simulate` drove the same person without telling them what a re-plan fixed: the
    # second round of a two-fault scenario was answered as if nothing were in force ("Is it
    # about the robot arm and a distance?" yes, with the arm already kept from Sam)
    from types import SimpleNamespace

    from parsec_tui.core.domain import ActiveConstraint
    from parsec_tui.session.repair import SimulatedResponder

    scenario = load_scenario("tea_and_face")
    upright, face = scenario.intended
    responder = SimulatedResponder(scenario, "You spilled the tea and got too close to Alex's face.")
    tree = ParsecTree.build(scenario.domain)
    assert responder.user.wants(tree.leaf(upright.key))
    assert not responder.satisfied(SimpleNamespace(active=[ActiveConstraint(upright)]))
    assert not responder.user.wants(tree.leaf(upright.key)) and responder.user.wants(tree.leaf(face.key))
    assert responder.satisfied(SimpleNamespace(active=[ActiveConstraint(upright), ActiveConstraint(face)]))


def test_the_simulated_person_goes_on_while_the_skill_fails_and_says_what_they_see():
    # found asks for the intended constraints whatever their values: a person who wanted the
    # arm 30 cm from Alex's head and saw 27 cm was counted done, and eval stopped
    from types import SimpleNamespace

    from parsec_tui.core.domain import ActiveConstraint
    from parsec_tui.session.repair import SimulatedResponder

    class Seen:
        def __init__(self, plan):
            self.plan = plan

        def measured(self, c):
            return self.plan.head if c.function.name == "min_distance" else 10.0

    scenario = load_scenario("tea_and_face")
    upright, face = scenario.intended  # face: the arm at least 30 cm from Alex's head
    in_force = [ActiveConstraint(upright), ActiveConstraint(face.with_value("distance", 0.26))]
    seen = SimpleNamespace(head=0.27, trajectory="a motion", success=False)
    session = SimpleNamespace(active=in_force, current=seen, repaired=False, planner=SimpleNamespace(grounding=Seen))
    responder = SimulatedResponder(scenario, "You spilled the tea and got too close to Alex's face.")
    assert not responder.satisfied(session)
    assert responder.explanation(1, seen) == "Still too close."  # 27 cm seen, 30 cm wanted
    # the yardstick before (eval --until found): found, whatever the value
    before = SimulatedResponder(scenario, "You spilled the tea.", found_is_enough=True)
    assert before.satisfied(session) and before.explanation(1, seen) == "You spilled the tea."
    # every value wanted kept (the tilt 10 degrees, at most 20 wanted), yet the intent fails:
    # nothing to say as "still too ...", so the first sentence again
    session.current = SimpleNamespace(head=0.31, trajectory="a motion", success=False)
    assert not responder.satisfied(session) and responder.explanation(2, seen).startswith("You spilled")
    session.current, session.repaired = SimpleNamespace(head=0.31, trajectory="a motion", success=True), True
    assert responder.satisfied(session)
    # nothing planned (eval's --grounding none) cannot be seen to fail: found is enough
    session.current, session.repaired = SimpleNamespace(head=None, trajectory=None, success=False), False
    assert responder.satisfied(session)
