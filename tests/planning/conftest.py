"""Planning test helpers (the built-once planning fixtures are in tests/conftest.py)."""

from __future__ import annotations

from parsec_tui.scenario import load_scenario


def constraint(name: str, spec: str, **values):
    """A core Constraint of the scenario's domain with lifted values in SI (angle=20, distance=0.3)."""
    c = load_scenario(name).domain.constraint(spec)
    for lifted_type, value in values.items():
        c = c.with_value(lifted_type, value)
    return c
