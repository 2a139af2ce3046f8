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


def test_a_metric_a_check_measures_under_another_name_is_shown_once_with_the_checks_verdict():
    # tea_and_face: the intent checks "upright(cup)"; the planner also reports its own cup tilt,
    # labelled alike. The unchecked one used to overwrite the row, losing the check's ✗.
    views = {"upright(cup)": ("largest tilt of the cup", "°", 1.0, None),
             "max_cup_tilt_deg": ("largest tilt of the cup", "°", 1.0, None)}
    plan = SimpleNamespace(success=False, solver_success=True, fault=None, violations=["tilts"], samples={},
                           metrics={"max_cup_tilt_deg": 63.0, "upright(cup)": 63.0, "duration_s": 1.0},
                           metric_views=views)
    summary = summarize(plan, [MetricLimit("upright(cup)", at_most=25.0)])
    assert list(summary.metrics) == ["largest tilt of the cup", "duration"]
    assert summary.metrics["largest tilt of the cup"].ok is False


def test_a_check_with_no_number_to_meet_gets_no_mark_from_its_measured_value():
    # bowl_past_sam: "above(bowl, plate)" during the placing failed with the bowl 32 cm off the
    # plate's centre, and the row said "32 cm ✓": a limit with neither bound held for any value
    views = {"above(bowl, plate)": ("the bowl off the centre of the plate", "cm", 100.0, None)}
    plan = SimpleNamespace(success=False, solver_success=True, fault=None, violations=["not above"], samples={},
                           metrics={"above(bowl, plate)": 0.32}, metric_views=views)
    cell = summarize(plan, [MetricLimit("above(bowl, plate)")]).metrics["the bowl off the centre of the plate"]
    assert (cell.text, cell.ok) == ("32 cm", None)  # a plan that does not say which checks failed


def test_a_check_with_no_number_to_meet_is_marked_by_the_planners_verdict():
    # the same check, from a plan that says which of the intent's checks the motion fails: the
    # failed placing row gets its ✗ (it had no mark beside a verdict saying it failed), the
    # repaired one its ✓, whatever offset it measures; no motion, no mark
    views = {"above(bowl, plate)": ("the bowl off the centre of the plate", "cm", 100.0, None)}
    label = "the bowl off the centre of the plate"

    def plan(offset, failed, solved=True):
        return SimpleNamespace(success=not failed, solver_success=solved, fault=None, violations=failed, samples={},
                               metrics={"above(bowl, plate)": offset}, metric_views=views, failed_checks=failed)

    check = [MetricLimit("above(bowl, plate)")]
    assert summarize(plan(0.32, ["above(bowl, plate)"]), check).metrics[label].ok is False
    repaired = summarize(plan(0.08, []), check)
    assert repaired.metrics[label].ok is True
    assert repaired.headline == "the bowl off the centre of the plate 8.0 cm"  # it said "8.0 cm ()"
    assert summarize(plan(0.32, [], solved=False), check).metrics[label].ok is None
