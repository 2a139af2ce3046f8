"""A dialogue that finds two constraints at once whose joint re-plan fails keeps the one
that plans and takes back the other (``RepairSession._keep_what_plans``), with a planner
that follows the session's Planner protocol and needs no Drake."""

from __future__ import annotations

from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import DialogueEnd, RepairSession

from tests.session.test_session_steps import Plan, answer_all

UPRIGHT = "upright(cup, angle)"
FROM_ALEX = "min_distance(arm, alex, distance)"


class TogetherPlanner:
    """Any constraint alone plans; the two together do not (the arm cannot keep 30 cm
    from all of Alex while it hands the cup over upright)."""

    def __init__(self):
        self.calls: list[list[str]] = []

    def plan(self, active, *, progress=None, cancelled=None, seed_from_last=True, remember=True):
        keys = [a.key for a in active]
        self.calls.append(keys)
        if {UPRIGHT, FROM_ALEX} <= set(keys):
            return Plan(False, solver_success=False, fault="I could not find a motion.", constraints=keys)
        return Plan(False, constraints=keys, violations=["the arm is in Alex's face"])

    def grounding(self, plan):
        return None

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return None


def test_two_fixes_found_at_once_keep_the_one_that_plans():
    scenario = load_scenario("tea_and_face")
    domain = scenario.domain
    wanted = [domain.constraint(UPRIGHT).with_value("angle", 20.0),
              domain.constraint(FROM_ALEX).with_value("distance", 0.3)]
    planner = TogetherPlanner()
    session = RepairSession(planner, scenario, method="eig-multi")
    session.start()
    end = answer_all(session, session.explain("keep the cup upright, no more than 20 degrees, and keep the "
                                              "robot arm at least 30 cm from Alex"),
                     SimulatedUser(domain, wanted))
    assert isinstance(end, DialogueEnd) and {a.key for a in end.added} == {UPRIGHT, FROM_ALEX}
    step = session.replan()
    assert step.kept and [a.key for a in step.dropped] == [end.added[1].key]
    assert [a.key for a in session.active] == [end.added[0].key]  # the first found stays in force
    assert session.current is step.plan and session.current.constraints == [end.added[0].key]
    # (before, both were taken back: the person asked for both again)
    kept, dropped = (a.constraint.render(domain) for a in end.added)
    assert f"so I will {kept}, and I took back: {dropped}." in step.message  # was "so I keep ... and took keep ... back"
