"""Suite-wide: tests never read or write the user's caches of feasibility checks (their
presence would change which questions a dialogue asks), and the TUI starts no check
process; tests that want a check build one in a temporary directory.

No test depends on how fast the machine is: planning gets a generous budget (a busy CI
machine must not turn a solve into a time-out; the time-out path itself is tested with a
fake clock), and waits are deadlines for detecting a hang, never speed checks."""

import functools
import os
import tempfile

import pytest

from parsec_tui.scenario import load_scenario


def pytest_configure(config):
    os.environ["PARSEC_CACHE_DIR"] = tempfile.mkdtemp(prefix="parsec-test-cache-")
    os.environ["PARSEC_NO_FEASIBILITY"] = "1"
    os.environ["PARSEC_LOG_DIR"] = tempfile.mkdtemp(prefix="parsec-test-log-")  # never the user's log
    os.environ.setdefault("PARSEC_PLAN_TIMEOUT_S", "300")


@functools.lru_cache(maxsize=None)
def _problem(name: str):
    from parsec_tui.planning import PlanningProblem

    return PlanningProblem.from_scenario(load_scenario(name))


@pytest.fixture
def problem():
    """problem("handoff") -> a PlanningProblem with no remembered last plan."""

    def get(name: str):
        p = _problem(name)
        p.forget_last_good()  # every test plans from the demonstration, not from another test's plan
        return p

    return get


@pytest.fixture(scope="session")
def scorer_for():
    from parsec_tui.core.feedback import FeedbackScorer

    cache = {}

    def get(scenario):
        if scenario.domain.name not in cache:
            cache[scenario.domain.name] = FeedbackScorer(scenario.domain)
        return cache[scenario.domain.name]

    return get
