"""Shared, built-once planning fixtures (each PlanningProblem costs ~0.5 s to build)."""

from __future__ import annotations

import functools

import pytest

from parsec_tui.scenario import load_scenario


@functools.lru_cache(maxsize=None)
def _problem(name: str):
    from parsec_tui.planning import PlanningProblem

    return PlanningProblem.from_scenario(load_scenario(name))


@pytest.fixture
def problem():
    """problem("handoff") -> a PlanningProblem with no remembered last plan."""

    def get(name: str):
        p = _problem(name)
        p.last_good = None  # every test plans from the demonstration, not from another test's plan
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


def constraint(name: str, spec: str, **values):
    """A core Constraint of the scenario's domain with lifted values in SI (angle=20, distance=0.3)."""
    c = load_scenario(name).domain.constraint(spec)
    for lifted_type, value in values.items():
        c = c.with_value(lifted_type, value)
    return c
