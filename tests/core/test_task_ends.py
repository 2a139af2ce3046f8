"""Where the task itself puts the held thing (``core.grounding.task_allowed``): a limit the
skill's own start and goal break asks for another task, not another motion, so the failed
run breaking it is no sign that it is the fix.

Sentences and numbers here are written for the tests, not taken from any corpus."""

import math
from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.grounding import THRESHOLD_RANGE, task_allowed, violation_probability
from parsec_tui.core.methods.eig.model import violation_log_likelihood
from parsec_tui.core.tree import ParsecTree

ROOT = Path(__file__).resolve().parents[2]
LOW, HIGH = THRESHOLD_RANGE["distance"]


def mass(a, b):
    """The log-uniform prior's mass of distance limits in [a, b]."""
    return math.log(b / a) / math.log(HIGH / LOW)


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


class Measured:
    """A failed run that measured ``measured`` (key -> value; no limit is known, so
    ``violated`` is None) and, for the held thing's distances, ``ends`` (key -> (at the
    start, at the run's end, the goal's slack)); ``ends=None``: no ``at_ends`` at all."""

    def __init__(self, measured, ends=None):
        self._measured, self._ends = measured, ends
        if ends is not None:
            self.at_ends = lambda c: self._ends.get(c.key)

    def violated(self, c):
        if c.key not in self._measured:
            return False
        return None if not c.lifted else True  # a limit given: its own verdict

    def measured(self, c):
        return self._measured.get(c.key)

    def preview(self, c):
        return None


def test_a_minimum_the_goal_breaks_is_not_allowed(kitchen):
    domain = kitchen[0]
    c = domain.constraint("min_distance(cup, alex, distance)")
    # the cup came within 7 cm of Alex, and the task ends it 7 cm from him (slack 1 cm)
    g = Measured({c.key: 0.07}, {c.key: (0.4, 0.07, 0.01)})
    broken, kept = task_allowed(g, domain, c)
    assert broken == pytest.approx(mass(0.07, 0.08))  # only limits between 7 and 8 cm are broken and allowed
    assert kept == pytest.approx(mass(LOW, 0.07))
    assert violation_probability(g, domain, c) == pytest.approx(mass(0.07, HIGH))  # the plain verdict is as before


def test_a_maximum_the_goal_breaks_is_not_allowed(kitchen):
    domain = kitchen[0]
    c = domain.constraint("max_distance(cup, plate, distance)")
    g = Measured({c.key: 0.9}, {c.key: (0.3, 0.9, 0.05)})
    broken, kept = task_allowed(g, domain, c)
    assert broken == pytest.approx(mass(0.85, 0.9))
    assert kept == pytest.approx(mass(0.9, HIGH))


def test_nothing_is_said_where_the_task_fixes_nothing(kitchen):
    domain = kitchen[0]
    arm = domain.constraint("min_distance(arm, alex, distance)")
    cup = domain.constraint("min_distance(cup, alex, distance)")
    assert task_allowed(Measured({arm.key: 0.1}, {}), domain, arm) is None  # the arm's pose is the motion's
    assert task_allowed(Measured({cup.key: 0.1}), domain, cup) is None  # no ``at_ends``: no evidence
    valued = cup.with_value("distance", 0.3)
    assert task_allowed(Measured({cup.key: 0.1}, {cup.key: (0.4, 0.1, 0.0)}), domain, valued) is None


def test_the_fix_is_read_from_what_the_task_allows():
    # two leaves the failed run breaks for most limits: a gap the goal makes (the plate, 95 cm,
    # where the task ends the thing) and a height the motion made (45 cm over the table, which
    # the task starts and ends 5 cm over); beside them, leaves broken half the time
    plate, table = mass(LOW, 0.95), mass(LOW, 0.45)
    verdicts = [plate, table] + [0.5] * 20
    before = violation_log_likelihood(verdicts)
    assert before[0] > before[1]
    allowed = [(mass(0.92, 0.95), mass(0.95, HIGH)), (mass(LOW, 0.45), mass(0.45, HIGH))] + [None] * 20
    after = violation_log_likelihood(verdicts, allowed)
    assert after[1] > after[0]
    assert after[1] == pytest.approx(before[1])  # a height the task allows whatever the limit: as before
    assert after[0] < after[2]  # the plate's gap is now less likely the fix than a leaf broken half the time
