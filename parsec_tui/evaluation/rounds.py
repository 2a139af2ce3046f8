"""One eval trial as a repair session: the simulated person explains, answers, and, while
an intended constraint is still missing, explains again, as a person whose skill still
fails does in the product (``session.repair.drive``: the next dialogue excludes what is
active and reads the evidence of the plan in force).

The person's second explanation is the first one again: the corpus holds one sentence per
person, and any other sentence would be one we wrote for the method. Repeating it is the
simplest honest choice (and a hard one: whatever it names that is already in force must
not be asked again). From the second round on the person answers about what is still
missing (``SimulatedUser.still_missing``): they watched the re-plan, and what they see go
wrong is what they mean now; "is it about a distance?" after the distance was fixed is a no.

Plans are kept per constraint set (``PlanCache``): every trial that found the same
constraints, with the same values, reads the same re-plan. Without grounding (or for a
scenario with nothing to plan) nothing is planned (``Unplanned``): every round reads no
evidence of a plan, only the exclusion of what was found.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.core.turns import CHOICE, YES_NO, Answer, Question
from parsec_tui.session.repair import ROUNDS, RepairSession, SimulatedResponder, drive


def _constraint_set(active: Sequence[ActiveConstraint]) -> tuple:
    return tuple((a.key, tuple(sorted(dict(a.constraint.lifted).items())), a.mode) for a in active)


class PlanCache:
    """A scenario's planner (``session.repair.Planner``) whose plans, evidence and
    feasibility evidence are made once per worker and shared by every trial's session.

    A plan's key is its constraint set (keys, values, modes) and the plan it starts from,
    so a trial's re-plans are those its own session would make, whatever other trials
    planned before in the same process. ``plans`` and ``seconds`` count what was planned."""

    def __init__(self, planner):
        self.planner = planner
        self._plans: dict[tuple, Any] = {}
        self._key_of: dict[int, tuple] = {}
        self._evidence: dict[tuple, tuple[Any, Any]] = {}
        self.plans = 0
        self.seconds = 0.0

    def for_session(self) -> "SessionPlans":
        return SessionPlans(self)

    def plan(self, active, start, *, seed_from_last: bool, remember: bool):
        start = start if seed_from_last else None
        key = (_constraint_set(active), self._key_of.get(id(start)) if start is not None else None)
        plan = self._plans.get(key)
        if plan is None:
            started = time.process_time()
            problem = getattr(self.planner, "problem", None)
            if problem is not None:
                problem.start_from(start)  # this session's last good plan, not another trial's
            plan = self.planner.plan(list(active), seed_from_last=start is not None, remember=False)
            self.seconds += time.process_time() - started
            self.plans += 1
            self._plans[key] = plan
            self._key_of[id(plan)] = key
        return plan

    def evidence(self, what: str, plan, make: Callable[[], Any]):
        key = (what, id(plan))
        if key not in self._evidence:
            self._evidence[key] = (plan, make())  # the plan is kept alive with its evidence
        return self._evidence[key][1]


class SessionPlans:
    """One session's view of a ``PlanCache``: it keeps the session's last good plan,
    which its re-plans start from (``remember``), as the planner would."""

    def __init__(self, cache: PlanCache):
        self.cache = cache
        self.last_good = None

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last: bool = True, remember: bool = True):
        plan = self.cache.plan(active, self.last_good, seed_from_last=seed_from_last, remember=remember)
        if remember and plan.success:
            self.last_good = plan
        return plan

    def grounding(self, plan):
        return self.cache.evidence("plan", plan, lambda: self.cache.planner.grounding(plan))

    def with_feasibility(self, baseline, *, compute: bool, live: bool = True, on_compute=None, running: bool = False):
        return self.cache.evidence(f"feasibility {compute} {live}", baseline, lambda: self.cache.planner.with_feasibility(
            baseline, compute=compute, live=live, on_compute=on_compute, running=running))


@dataclass
class NotPlanned:
    """The failed run when the eval plans nothing: it fails, it is the plan in force after
    any constraint, and it gives a dialogue no evidence."""

    success: bool = False
    solver_success: bool = True
    intent_ok: bool = False
    trajectory: None = None  # nothing was planned; no fault, so the session has a skill to repair
    constraint_violations: int = 0
    metrics: dict[str, float] = field(default_factory=dict)
    violations: list[str] = field(default_factory=list)
    fault: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"success": False, "planned": False}


class Unplanned:
    """A planner that plans nothing (``--grounding none``, or a scenario with no skill):
    each round's dialogue gets no evidence and excludes what was found."""

    plans = 0
    seconds = 0.0

    def __init__(self):
        self._plan = NotPlanned()

    def for_session(self) -> "Unplanned":
        return self

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last: bool = True, remember: bool = True):
        return self._plan

    def grounding(self, plan):
        return None

    def with_feasibility(self, baseline, *, compute: bool, live: bool = True, on_compute=None, running: bool = False):
        return None


class TrialError(RuntimeError):
    """A dialogue misbehaved (a core bug, not bad input); the message says which."""


class CountingResponder(SimulatedResponder):
    """The simulated person, who gives the same explanation each round and counts the
    questions they answer by kind (the dialogue's own counting: yes/no, choice, value),
    the session's offers included. More than ``limit`` in one round is a bug."""

    def __init__(self, scenario, explanation: str, *, noise: float, seed: int, limit: int, where: str,
                 same_fix: dict | None = None, found_is_enough: bool = False):
        super().__init__(scenario, explanation, noise=noise, seed=seed, same_fix=same_fix,
                         found_is_enough=found_is_enough)
        self.text = explanation  # as the corpus has it (SimulatedResponder strips)
        self.limit, self.where, self.seed = limit, where, seed
        self.counts: Counter[str] = Counter()
        self.first: Counter[str] | None = None  # the counts when the first round ended
        self.rounds = 0
        self._asked = 0

    def explanation(self, iteration: int, last) -> str | None:
        if self.rounds == 1:
            self.first = Counter(self.counts)
        self.rounds += 1
        self._asked = 0
        return self.next_text(self.text)

    def answer(self, question: Question) -> Answer | None:
        self._asked += 1
        if self._asked > self.limit:
            raise TrialError(f"{self.where} asked more than {self.limit} questions in a round: "
                             f"{self.text!r} (seed {self.seed})")
        self.counts[question.kind] += 1
        return self.user.respond(question)


@dataclass(frozen=True)
class TrialOutcome:
    questions: int  # yes/no questions over every round
    followups: int
    choices: int
    found: bool  # every intended constraint in force at the end
    rounds: int  # explanations given
    first_questions: int  # the first round's yes/no questions
    first_found: bool  # the first round's first constraint is an intended one (the yardstick before)
    found_after: tuple[int, ...]  # per intended constraint: the round it was first in force (0: never)
    # the plan in force at the end passes the scenario's intent: "found" asks only for the
    # intended constraints, whatever their values ("more slowly" read as 1 m/s is found)
    repaired: bool = False


def same_fix_leaves(scenario, tree, planner) -> dict[str, list]:
    """Intended key -> the leaves the scene makes one fix with it on the failed run
    (``core.grounding.same_fix``: the held bottle's top speed when the fix is the arm's,
    measured at the hand that holds it). The simulated person wants them as the intended
    one ("Should I move the bottle more slowly?" is a yes) and "found" counts them. Empty
    without a plan (``Unplanned``): only the intended leaf itself. ``planner``: eval's
    shared plans (``for_session``) or a session's own planner (``run --simulate``)."""
    from parsec_tui.core.grounding import same_fix

    plans = planner.for_session() if hasattr(planner, "for_session") else planner
    grounding = plans.grounding(plans.plan([], seed_from_last=False))  # the session's own failed run
    if grounding is None:
        return {}
    leaves = [n.constraint for n in tree.leaves if n.constraint is not None]
    return {c.key: same_fix(grounding, scenario.domain, c, leaves) for c in scenario.intended}


def run_trial(scenario, tree, scorer, planner, explanation: str, method: str, *, seed: int, noise: float,
              limit: int, rounds: int = ROUNDS, where: str = "", same_fix: dict | None = None,
              found_is_enough: bool = False) -> TrialOutcome:
    """One simulated person's repair session with ``method``, through ``session.repair.drive``;
    ``same_fix``: ``same_fix_leaves`` of the scenario (the strict intended leaves when None).
    The person goes on while an intended constraint is missing or the skill still fails its
    intent (``SimulatedResponder.satisfied``); ``found_is_enough``: the yardstick before
    session 14, which stopped once every intended constraint was in force, whatever its value."""
    responder = CountingResponder(scenario, explanation, noise=noise, seed=seed, limit=limit,
                                  where=where or f"method '{method}' on {scenario.name}", same_fix=same_fix,
                                  found_is_enough=found_is_enough)
    user = responder.user
    found_after = [0] * len(user.intended)
    first: list = []  # the first round's first constraint (None: it found nothing)

    def satisfied(session: RepairSession) -> bool:
        # asked after the round's re-plan: found is what the plan keeps in force (a
        # constraint it takes back as infeasible is not found), the old yardstick's first
        # constraint is what the first dialogue found
        active = [a.constraint for a in session.active]
        if not first:
            key = session.record["iterations"][0].get("constraint") if session.record["iterations"] else None
            first.append(tree.by_key[key].constraint if key in tree.by_key else None)
        for i, wanted in enumerate(user.intended):
            if not found_after[i] and any(user.fulfils(c, wanted) for c in active):
                found_after[i] = responder.rounds
        return responder.satisfied(session)  # the next round's answers are about what is missing

    session = RepairSession(planner.for_session(), scenario, method=method, seed=seed, feasibility=True,
                            live_previews=False, tree=tree, scorer=scorer)
    drive(session, responder, max_iterations=rounds, until=satisfied)
    active = [a.constraint for a in session.active]
    found_first = first[0] if first else None
    first_found = found_first is not None and any(user.fulfils(found_first, c) for c in user.intended)
    counts = responder.counts
    in_first = responder.first if responder.first is not None else counts
    return TrialOutcome(counts[YES_NO], sum(n for k, n in counts.items() if k not in (YES_NO, CHOICE)),
                        counts[CHOICE], not user.missing(active), responder.rounds, in_first[YES_NO],
                        first_found, tuple(found_after), session.repaired)
