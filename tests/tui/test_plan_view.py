"""What the plan pane says of a plan's numbers, without an app."""
from __future__ import annotations

from types import SimpleNamespace

from parsec_tui.tui.plan_view import summarize
from parsec_tui.tui.ports import MetricLimit


def _plan(closest_m: float, success: bool):
    return SimpleNamespace(success=success, solver_success=True, fault=None,
                           metrics={"closest_to_person_m": closest_m}, violations=[], samples={},
                           metric_views={})


def test_a_metric_just_short_of_its_limit_does_not_read_as_the_limit():
    limit = MetricLimit("closest_to_person_m", at_least=0.40)
    short = summarize(_plan(0.396, False), [limit]).metrics["closest to person"]
    assert (short.text, short.ok) == ("39.6 cm", False)  # was "40 cm" beside "≥ 40 cm", marked ✗
    met = summarize(_plan(0.40, True), [limit])
    assert met.metrics["closest to person"].text == "40 cm"
    assert met.headline == "closest to person 40 cm (≥ 40 cm)"
    assert summarize(_plan(0.52, True), [limit]).metrics["closest to person"].text == "52 cm"
