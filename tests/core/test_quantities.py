"""parse_quantity / find_quantities: values, units, bounds and relative requests."""

import pytest

from parsec_tui.core.quantities import find_quantities, format_si, parse_quantity


@pytest.mark.parametrize("text, kind, si", [
    ("30 cm", "distance", 0.30),
    ("0.3 m", "distance", 0.30),
    ("at least a foot", "distance", 0.3048),
    ("two feet", "distance", 0.6096),
    ("half a metre", "distance", 0.50),
    ("half a meter", "distance", 0.50),
    ("fifteen centimetres", "distance", 0.15),
    ("thirty centimeters", "distance", 0.30),
    ("1.5 ft", "distance", 0.4572),
    ("a metre and a half", "distance", 1.5),
    ("one and a half feet", "distance", 0.4572),
    ("twenty-five cm", "distance", 0.25),
    ("3 mm", "distance", 0.003),
    ("stay 20cm from me", "distance", 0.20),
    ("keep it 2 inches away", "distance", 0.0508),
    ("no more than 10 degrees", "angle", 10.0),
    ("15°", "angle", 15.0),
    ("tilt at most 5 deg", "angle", 5.0),
    ("0.1 rad", "angle", 5.7296),
    ("slower, 5 cm/s", "speed", 0.05),
    ("0.05 m/s", "speed", 0.05),
    ("5 cm per second", "speed", 0.05),
    ("ten centimetres a second", "speed", 0.10),
])
def test_absolute_values_in_si(text, kind, si):
    q = parse_quantity(text, kind)
    assert q is not None, text
    assert q.lifted_type == kind
    assert q.value == pytest.approx(si, rel=1e-3)
    assert q.relative is None


@pytest.mark.parametrize("text, kind, bound", [
    ("at least a foot", "distance", "min"),
    ("no less than 20 cm", "distance", "min"),
    ("no closer than 20 cm", "distance", "min"),
    ("further than 40 cm from me", "distance", "min"),
    ("30 cm or more", "distance", "min"),
    ("no more than 10 degrees", "angle", "max"),
    ("within 5 inches of the bowl", "distance", "max"),
    ("under 5 cm/s", "speed", "max"),
    ("closer than 10 cm", "distance", "max"),
    ("up to 8 degrees", "angle", "max"),
    ("slower, 5 cm/s", "speed", "max"),
    ("30 cm", "distance", None),
])
def test_bounds(text, kind, bound):
    assert parse_quantity(text, kind).bound == bound


@pytest.mark.parametrize("text, kind, measured, expected", [
    ("farther than last time", "distance", 0.2, 0.3),
    ("a bit farther", "distance", 0.2, 0.25),
    ("much further away", "distance", 0.2, 0.4),
    ("twice as far", "distance", 0.1, 0.2),
    ("10 cm further away", "distance", 0.2, 0.3),
    ("go slower", "speed", 0.3, 0.2),
    ("move more slowly", "speed", 0.3, 0.2),
    ("half as fast", "speed", 0.3, 0.15),
    ("a little slower", "speed", 0.25, 0.2),
])
def test_relative_resolved_against_measurement(text, kind, measured, expected):
    q = parse_quantity(text, kind)
    assert q is not None and q.relative is not None, text
    assert q.value is None
    assert q.resolve(measured) == pytest.approx(expected)
    assert q.resolve(None) is None


def test_arms_length_is_approximate():
    q = parse_quantity("keep an arm's length from me", "distance")
    assert q.approximate and q.value == pytest.approx(0.6)


@pytest.mark.parametrize("text", [
    "keep the cup away from my hand",  # 'hand' is a unit of length, not here
    "hand me the cup",
    "2 cups",  # a volume
    "keep the mug level",
    "move it 30",  # a bare number is ambiguous in an explanation
    "not faster please",
    "",
])
def test_nothing_to_read(text):
    assert parse_quantity(text, "distance") is None
    assert parse_quantity(text, "speed") is None


def test_bare_numbers_need_an_unambiguous_unit():
    assert parse_quantity("30", "distance") is None
    assert parse_quantity("30", "distance", default_unit="cm").value == pytest.approx(0.3)
    assert parse_quantity("10", "angle").value == pytest.approx(10.0)  # degrees, always
    assert parse_quantity("5", "speed", default_unit="cm/s").value == pytest.approx(0.05)


def test_several_quantities_with_spans():
    text = "stay at least 30 cm from Alex and tilt under 10 degrees"
    found = find_quantities(text)
    assert [(q.lifted_type, q.bound) for q in found] == [("distance", "min"), ("angle", "max")]
    assert text[found[0].span[0]:found[0].span[1]] == "30 cm"
    assert text[found[1].span[0]:found[1].span[1]] == "10 degrees"


def test_span_of_rewritten_phrase_points_into_original():
    text = "keep it half a metre away"
    q = parse_quantity(text, "distance")
    assert text[q.span[0]:q.span[1]] == "half a metre"


def test_unknown_type_is_a_programming_error():
    with pytest.raises(ValueError):
        parse_quantity("30 cm", "weight")


def test_format_si():
    assert format_si("distance", 0.3) == "30 cm"
    assert format_si("angle", 10.0) == "10°"
    assert format_si("speed", 0.05) == "5 cm/s"
