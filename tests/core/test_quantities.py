"""parse_quantity / find_quantities: values, units, bounds and relative requests."""

import pytest

from parsec_tui.core.quantities import find_quantities, parse_quantity
from parsec_tui.core.units import file_value, format_quantity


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
    # a bound word is said with its quantity, not across a comma ("over" is the particle here)
    ("bring the cup over, ten centimetres a second is enough", "speed", None),
    ("a foot per second, tops", "speed", "max"),
    # a negation before the bound, in its phrase, turns it round; one that is the phrase's own does not
    ("the arm should not come within a foot of me", "distance", "min"),
    ("never go over 20 degrees", "angle", "max"),
    ("not under 30 cm", "distance", "min"),
    ("not more than 20 degrees", "angle", "max"),
    ("no, within 5 cm", "distance", "max"),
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


def test_one_formatter_shows_si_values_as_people_say_them():
    assert format_quantity("m", 0.3) == "30 cm"
    assert format_quantity("m", 1.5) == "1.50 m"
    assert format_quantity("deg", 10.0) == "10°"
    assert format_quantity("m/s", 0.05) == "5 cm/s"


def test_file_values_are_read_in_the_si_unit_asked_for():
    assert file_value("30 cm", "m") == pytest.approx(0.3)
    assert file_value("20 deg", "deg") == 20.0
    assert file_value("1 foot", "m") == pytest.approx(0.3048)  # through pint
    with pytest.raises(ValueError):
        file_value("hot", "m")


# --- mechanisms added for the value benchmark (bench/values_bench.py); the sentences
# here are deliberately not those of data/values/heldout_values.tsv.

@pytest.mark.parametrize("text, kind, si", [
    ("a third of a metre", "distance", 1 / 3),
    ("two thirds of a foot", "distance", 0.2032),
    ("a quarter of an inch", "distance", 0.00635),
    ("three-quarters of a meter", "distance", 0.75),
    ("a tenth of a metre per second", "speed", 0.1),
    ("a couple of feet", "distance", 0.6096),
    ("a couple centimetres per second", "speed", 0.02),
])
def test_fractions_and_a_couple(text, kind, si):
    q = parse_quantity(text, kind)
    assert q is not None, text
    assert q.value == pytest.approx(si, rel=1e-3)
    assert q.relative is None


def test_fraction_of_something_that_is_no_unit_stays_unread():
    assert find_quantities("a quarter of the way there") == []
    assert find_quantities("two thirds of the cup") == []


@pytest.mark.parametrize("text, si", [
    ("no more than a quarter turn", 90.0),
    ("half a turn at most", 180.0),
    ("turn it 0.1 turns", 36.0),
])
def test_turns_are_angles(text, si):
    q = parse_quantity(text, "angle")
    assert q is not None and q.value == pytest.approx(si)


@pytest.mark.parametrize("text, kind, si", [
    ("keep 20 centimetrs away", "distance", 0.20),
    ("5 milimetres", "distance", 0.005),
    ("tilt ten degreees at most", "angle", 10.0),
    ("3 inchs from the edge", "distance", 0.0762),
    ("four centimeteres per secnd", "speed", 0.04),
])
def test_misspelt_units_after_a_number(text, kind, si):
    q = parse_quantity(text, kind)
    assert q is not None, text
    assert q.value == pytest.approx(si, rel=1e-3)


def test_misspelt_unit_span_points_into_the_original_text():
    text = "keep 20 centimetrs away"
    q = parse_quantity(text, "distance")
    assert text[q.span[0]:q.span[1]] == "20 centimetrs"


@pytest.mark.parametrize("text", ["stay 3 tiles away", "2 mites", "move 4 miners"])
def test_real_words_near_a_unit_are_not_corrected(text):
    assert [q for q in find_quantities(text) if q.lifted_type == "distance"] == []


@pytest.mark.parametrize("text, si", [
    ("3 km an hour", 3000 / 3600),
    ("1 mile an hour at most", 0.44704),
])
def test_an_hour(text, si):
    q = parse_quantity(text, "speed")
    assert q is not None and q.value == pytest.approx(si, rel=1e-3)


def test_a_word_glued_on_as_an_unknown_unit_is_dropped():
    # quantulum (depending on the hash seed) reads "max" as the unit "ma" glued onto
    # m/s, which pint takes for milli-annum: a distance of kilometres.
    import subprocess
    import sys

    code = ("from parsec_tui.core.quantities import find_quantities as f\n"
            "print([(q.lifted_type, round(q.value, 4)) for q in f('8 cm per second max')])")
    for seed in ("0", "1", "4"):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env={**__import__("os").environ, "PYTHONHASHSEED": seed})
        assert out.stdout.strip() == "[('speed', 0.08)]", (seed, out.stdout, out.stderr)


@pytest.mark.parametrize("text, si", [
    ("hold it 5 cm over the cup", 0.05),
    ("keep it 2 inches below my chin", 0.0508),
    ("wipe 10 cm beyond the plate", 0.10),
])
def test_a_preposition_after_a_quantity_places_it(text, si):
    q = parse_quantity(text, "distance")
    assert q.relative is None and q.value == pytest.approx(si, rel=1e-3)


def test_a_comparative_after_a_quantity_is_still_a_change():
    q = parse_quantity("5 cm higher", "distance")
    assert q.relative is not None and q.resolve(0.1) == pytest.approx(0.15)


@pytest.mark.parametrize("text, si, said", [
    ("3 feet 2 inches", 0.9652, "3 feet 2 inches"),
    ("stay 1 metre and 10 centimetres back", 1.10, "1 metre and 10 centimetres"),
    ("five feet eleven inches", 1.8034, "five feet eleven inches"),
])
def test_compound_quantities_add_up(text, si, said):
    found = find_quantities(text)
    assert len(found) == 1, found
    assert found[0].value == pytest.approx(si, rel=1e-3)
    assert text[found[0].span[0]:found[0].span[1]] == said


def test_compound_keeps_the_bound():
    q = parse_quantity("at least 1 foot 4 inches", "distance")
    assert q.bound == "min" and q.value == pytest.approx(0.4064, rel=1e-3)


@pytest.mark.parametrize("text, values", [
    ("30 cm and 10 cm", [0.3, 0.1]),        # the same unit twice: two quantities
    ("20 cm and 1 m", [0.2, 1.0]),          # a larger unit second: no compound
    ("1 m, 20 cm", [1.0, 0.2]),             # a comma may list alternatives
    ("move 1 m then 20 cm", [1.0, 0.2]),
    ("2 feet and 15 inches", [0.6096, 0.381]),  # more than a foot of inches: no compound
])
def test_not_a_compound(text, values):
    assert [q.value for q in find_quantities(text)] == pytest.approx(values, rel=1e-3)


@pytest.mark.parametrize("text, kind, si", [
    # decimals and fractions as people say them (the examples, then other phrasings)
    ("one point five metres", "distance", 1.5),
    ("zero point three metres", "distance", 0.3),
    ("two and a half feet", "distance", 0.762),
    ("a metre and a half", "distance", 1.5),
    ("keep it three point two five inches away", "distance", 0.08255),
    ("nought point four metres", "distance", 0.4),
    ("point five metres", "distance", 0.5),
    ("stay one hundred and fifty centimetres back", "distance", 1.5),
    ("four and a half degrees at most", "angle", 4.5),
    ("twelve point five degrees", "angle", 12.5),
    ("zero point two metres per second", "speed", 0.2),
    ("seventy five millimetres", "distance", 0.075),
])
def test_spoken_numbers(text, kind, si):
    q = parse_quantity(text, kind)
    assert q is not None, text
    assert q.value == pytest.approx(si, rel=1e-3)


@pytest.mark.parametrize("text, si", [
    ("1,5 m", 1.5),  # a decimal comma is a decimal point, never "5 m"
    ("2,25 m", 2.25),
    ("1,500 mm", 1.5),  # three digits after the comma: a thousands separator
])
def test_decimal_comma(text, si):
    assert parse_quantity(text, "distance").value == pytest.approx(si, rel=1e-3)


def test_spoken_number_keeps_the_span_on_the_spoken_words():
    text = "keep one point five metres from Alex"
    q = parse_quantity(text, "distance")
    assert text[q.span[0]:q.span[1]].startswith("one point five")


def test_a_lone_number_word_is_not_a_quantity():
    assert find_quantities("take the one on the left") == []
    assert find_quantities("two of them and a half of that") == []


def _sentences() -> list[str]:
    from parsec_tui.resources import scenarios_dir

    out = []
    for corpus in sorted((scenarios_dir() / "explanations").glob("*.txt")):
        for line in corpus.read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.startswith("#"):
                out.append(line.split("|", 1)[-1].strip())
    return out + ["keep it a foot away", "an arm's length", "half a metre", "a centimter closer",
                  "tilt it a bit less", "½ m away", "a couple of inches", "go a tad slower",
                  "keep the cup upright", "stay away from me"]


def test_texts_without_a_number_are_not_parsed_and_read_the_same(monkeypatch):
    """quantulum3 costs half a CPU second to load: a text with no digit, no number word and
    no "a"/"an" before a unit is not given to it. Every shipped explanation reads the same
    with that shortcut as without it, and most of them take it."""
    from parsec_tui.core import quantities

    texts = _sentences()
    gated = [quantities.find_quantities(t) for t in texts]
    skipped = sum(not quantities._may_hold_quantity(quantities._rewrite(t)[0]) for t in texts)
    monkeypatch.setattr(quantities, "_may_hold_quantity", lambda text: True)
    assert [quantities.find_quantities(t) for t in texts] == gated
    assert skipped > len(texts) // 4  # the shortcut is taken, not only allowed


def test_a_damaged_unit_vocabulary_cache_is_made_again(tmp_path, monkeypatch):
    from parsec_tui.core import quantities

    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    quantities._unit_vocabulary.cache_clear()
    try:
        fresh = quantities._unit_vocabulary()
        path = tmp_path / "quantities" / "vocabulary.json"
        for damage in ("not json", '{"key": 1, "payload": []}', path.read_text().replace('"foot"', '"fott"', 1)):
            path.write_text(damage)
            quantities._unit_vocabulary.cache_clear()
            assert quantities._unit_vocabulary() == fresh
    finally:
        quantities._unit_vocabulary.cache_clear()


def test_a_value_beside_its_limit_never_prints_as_the_limit_unless_it_is_it():
    from parsec_tui.core.units import number_apart

    # 39.6 cm against "at least 40 cm" read as "40 cm": a broken bound that looked met
    assert number_apart(39.6, 40.0, 0) == "39.6"
    assert number_apart(40.4, 40.0, 0) == "40.4"
    assert number_apart(39.96, 40.0, 0) == "39.96"
    assert number_apart(39.9996, 40.0, 0) == "39.99"  # rounded away from the limit, not to it
    assert number_apart(40.0001, 40.0, 0) == "40.01"
    assert number_apart(40.0, 40.0, 0) == "40"  # the limit itself stays short
    assert number_apart(37.6, 40.0, 0) == "38"  # far enough apart: the usual precision
    assert number_apart(39.6, None, 0) == "40"
    assert number_apart(4.96, 5.0, 1) == "4.96"
