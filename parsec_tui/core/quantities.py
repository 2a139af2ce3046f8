"""Quantities as people say them: "30 cm", "at least a foot", "half a metre", "a bit farther".

Finding a number with its unit in free text is done by quantulum3 (number words, unit
surfaces, spans); converting to SI is done by pint. What this module adds on top is what
neither library knows about a robot's constraint:

- the *lifted type* a quantity fills ("distance" in m, "angle" in deg, "speed" in m/s),
  taken from the unit's physical dimension, never from a unit table of our own;
- the *bound* the speaker put on it ("at least", "no more than", "within", "under", ...),
  derived from a comparative's direction and flipped by a negation ("no closer than");
- *relative* requests ("farther than last time", "a bit slower", "10 cm further",
  "twice as far") that only get a value once the failed plan's measurement is known.

Unit-less numbers ("30") are only read when the unit is unambiguous: an angle is always
in degrees; a distance or speed only when the caller says which unit the question showed
(``default_unit``), as a value question does. In a free explanation "keep 2 cups" or
"move 30" stays unread rather than guessed.

"an arm's length" is read as about 0.6 m and marked ``approximate`` so that the question
that confirms it shows the number ("about 60 cm?") rather than silently using it.
"""

from __future__ import annotations

import logging
import math
import re
import warnings
from dataclasses import dataclass, field, replace
from functools import lru_cache

from parsec_tui.core.text import DETERMINERS, NEGATORS, OBJECT_PRONOUNS, PHRASE_BREAK, edit_distance
from parsec_tui.core.units import LIFTED_TYPES, SI_UNITS, pint_registry
from parsec_tui.logs import record

log = logging.getLogger(__name__)


# Colloquial lengths with no unit in any registry; approximate on purpose.
_APPROXIMATE_LENGTHS = {r"an? arm'?s'? length": 0.6}

# Comparatives: which way they push a quantity (+1 more, -1 less) and, for the ones that
# name a dimension, which lifted type they are about.
_COMPARATIVE_DIRECTION = {
    "more": 1, "greater": 1, "bigger": 1, "larger": 1, "higher": 1, "longer": 1, "over": 1,
    "above": 1, "beyond": 1, "farther": 1, "further": 1, "faster": 1, "quicker": 1,
    "wider": 1, "less": -1, "fewer": -1, "smaller": -1, "lower": -1, "shorter": -1,
    "under": -1, "below": -1, "closer": -1, "nearer": -1, "slower": -1, "narrower": -1,
}
_COMPARATIVE_TYPE = {
    "farther": "distance", "further": "distance", "closer": "distance", "nearer": "distance",
    "slower": "speed", "faster": "speed", "quicker": "speed",
}
# "more slowly", "less quickly": an adverb after more/less names the type.
_ADVERB_TYPE = {"slowly": ("speed", -1), "quickly": ("speed", 1), "fast": ("speed", 1),
                "away": ("distance", 1), "far": ("distance", 1), "tilted": ("angle", 1),
                "tilt": ("angle", 1)}
# Comparatives that are also prepositions: before a noun phrase they place, not compare.
_PREPOSITIONS = {"above", "below", "over", "under", "beyond"}
# What starts a noun phrase (or is one) after such a preposition: "over the bowl", "above it".
_NOUN_PHRASE_STARTS = DETERMINERS | OBJECT_PRONOUNS
# How much a comparative without a number changes the measured value.
_SMALL_STEP, _PLAIN_STEP, _LARGE_STEP = 1.25, 1.5, 2.0
_SMALL_WORDS = ("a bit", "a little", "a little bit", "slightly", "a tad", "somewhat", "a touch")
_LARGE_WORDS = ("much", "a lot", "way", "far", "lots", "significantly", "considerably",
                "a good deal", "well")

# Bounds said as fixed phrases (beyond what the comparative+than rule finds).
_MIN_BEFORE = ("at least", "minimum of", "minimum", "min", "a minimum of", "no less than",
               "not less than", "beyond", "over", "above", "more than")
_MAX_BEFORE = ("at most", "maximum of", "maximum", "max", "a maximum of", "no more than",
               "not more than", "within", "under", "below", "up to", "less than",
               "not exceeding", "no faster than", "no further than", "no farther than")
_MIN_AFTER = ("or more", "at least", "minimum", "or further", "or farther", "plus")
_MAX_AFTER = ("or less", "at most", "maximum", "max", "tops", "or under", "or slower")


@dataclass(frozen=True)
class Relative:
    """A change asked relative to what the failed plan measured: new = measured*factor + offset."""

    factor: float = 1.0
    offset: float = 0.0  # SI
    phrase: str = ""

    def resolve(self, measured: float | None) -> float | None:
        if measured is None:
            return None
        return measured * self.factor + self.offset


@dataclass(frozen=True)
class Quantity:
    """One quantity in a text. ``value`` is SI (m, deg, m/s); None for a purely relative one."""

    value: float | None
    lifted_type: str
    unit: str  # the SI unit of ``value``
    span: tuple[int, int]  # character span in the text it was read from
    text: str = ""  # the words matched
    bound: str | None = None  # "min" | "max" | None
    relative: Relative | None = None
    approximate: bool = False
    spoken_unit: str = ""  # the unit as said ("feet"), for echoing back

    def resolve(self, measured: float | None = None) -> float | None:
        """The SI value, resolving a relative request against ``measured`` when needed."""
        if self.relative is not None:
            return self.relative.resolve(measured)
        return self.value


# --------------------------------------------------------------------------- libraries


@lru_cache(maxsize=1)
def _quantulum_parser():
    with warnings.catch_warnings():
        # Without scikit-learn quantulum warns that its optional classifier is missing;
        # we only need its rule-based reader.
        warnings.simplefilter("ignore")
        from quantulum3 import parser

    return parser


def _quantulum_parse(text: str):
    if not _may_hold_quantity(text):
        return []
    parser = _quantulum_parser()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return parser.parse(text)
        except Exception as exc:  # a library bug must not reach the user; the text stays unread
            record(log, f"quantulum3 could not parse {text!r}", exc, logging.WARNING)
            return []


# --------------------------------------------------------------------------- rewriting

# Phrasings quantulum misreads ("half a metre" -> "0.5 per metre"), rewritten to digits
# first. Each rewrite keeps a map to original character positions so spans stay honest.
# A template is a regex replacement string or a function of the match.
_NUMERATORS = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
               "seven": 7, "eight": 8, "nine": 9}
_DENOMINATORS = {"half": 2, "halve": 2, "third": 3, "quarter": 4, "fourth": 4, "fifth": 5,
                 "sixth": 6, "eighth": 8, "tenth": 10}
_FRACTION = re.compile(
    r"(?<!and )\b(an?|one|two|three|four|five|six|seven|eight|nine|\d+)[ -]"
    r"(half|halves|thirds?|quarters?|fourths?|fifths?|sixths?|eighths?|tenths?)"
    r"(?: of)?(?: (?:an?|one|the))? ([a-z]+)\b", re.I)


def _fraction(match: re.Match) -> str:
    """'three quarters of a metre' -> '0.75 metre', 'a quarter turn' -> '0.25 turn'."""
    raw, denominator = match.group(1).lower(), match.group(2).lower()
    numerator = _NUMERATORS.get(raw) or float(raw)
    denominator = _DENOMINATORS[denominator[:-1] if denominator.endswith("s") and
                                denominator[:-1] in _DENOMINATORS else denominator]
    return f"{numerator / denominator:.6g} {match.group(3)}"


# A number (digits or a word) that a unit word may follow.
_NUMBER_WORD = (r"\d+(?:\.\d+)?|an?|one|two|three|four|five|six|seven|eight|nine|ten|eleven|"
                r"twelve|thirteen|fourteen|fifteen|sixteen|seventeen|eighteen|nineteen|twenty|"
                r"thirty|forty|fifty|sixty|seventy|eighty|ninety|hundred|half|quarters?|couple")
_AFTER_NUMBER = re.compile(rf"\b(?:{_NUMBER_WORD})(?:[ -]| of )([a-z]{{5,}})\b", re.I)


def _spelling(match: re.Match) -> str:
    """A misspelt unit right after a number ('15 centimters') in its registered spelling."""
    word = match.group(1)
    fixed = _closest_unit_word(word.lower())
    if fixed is None:
        return match.group(0)
    start = match.start(1) - match.start(0)
    return match.group(0)[:start] + fixed


# Spoken numbers quantulum misreads ("one point five metres" -> 5 m): a run of number words
# with a "point", or of two or more number words, becomes digits (text2num reads the whole
# part; the digits after "point" are said one by one). A single number word is left to
# quantulum, which reads it ("thirty centimetres").
_DIGIT_WORDS = {"zero": "0", "nought": "0", "naught": "0", "oh": "0", "o": "0", "one": "1", "two": "2",
                "three": "3", "four": "4", "five": "5", "six": "6", "seven": "7", "eight": "8", "nine": "9"}
_WHOLE_WORD = (r"(?:zero|nought|naught|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|"
               r"thirteen|fourteen|fifteen|sixteen|seventeen|eighteen|nineteen|twenty|thirty|forty|"
               r"fifty|sixty|seventy|eighty|ninety|hundred|thousand)")
_DIGIT_WORD = r"(?:zero|nought|naught|oh|o|one|two|three|four|five|six|seven|eight|nine)"
_SPOKEN_NUMBER = re.compile(
    rf"\b(?:(?:an? (?=hundred|thousand))?{_WHOLE_WORD}(?:(?:[ -]|,? and ){_WHOLE_WORD})*)?"
    rf"(?:(?<=[a-z]) (?=point))?(?:point(?: {_DIGIT_WORD})+)?\b", re.I)


def _spoken_number(match: re.Match) -> str:
    """'one point five' -> '1.5', 'point two' -> '0.2', 'a hundred and twenty' -> '120'."""
    text = match.group(0)
    lowered = text.lower()
    whole, point, digits = lowered.partition("point")
    whole = whole.strip()
    words = re.split(r"[ -]+|,", whole) if whole else []
    if not point and len([w for w in words if w not in ("and", "a", "an", "")]) < 2:
        return text  # one number word: quantulum reads it
    if whole:
        from text_to_num import text2num

        spoken = re.sub(r"^an? ", "one ", re.sub(r"[ -]+|,", " ", whole)).replace(" and ", " ")
        spoken = " ".join(_DIGIT_WORDS.get(w, w) if w in ("nought", "naught") else w for w in spoken.split())
        spoken = spoken.replace("nought", "zero").replace("naught", "zero")
        try:
            number = str(text2num(spoken.replace("0", "zero"), "en"))
        except ValueError:  # not one number ("five twenty"): leave it to quantulum
            return text
    else:
        number = "0"
    if point:
        number += "." + "".join(_DIGIT_WORDS[w] for w in digits.split())
    return number


# "1,5 m": a decimal comma (never three digits after it, which is a thousands separator)
_DECIMAL_COMMA = re.compile(r"(?<![\d,.])(\d+),(\d{1,2})(?![\d,])")


def _and_a_half(match: re.Match) -> str:
    """'two and a half feet' -> '2.5 feet' (also 'one and a half', '2 and a half')."""
    raw = match.group(1).lower()
    if raw.isdigit():
        number = float(raw)
    else:
        from text_to_num import text2num

        try:
            number = float(text2num(raw, "en"))
        except ValueError:
            return match.group(0)
    return f"{number + 0.5:g} {match.group(2)}"


_REWRITES = [
    (_DECIMAL_COMMA, r"\1.\2"),
    (_SPOKEN_NUMBER, _spoken_number),
    (re.compile(rf"\b(\d+|{_WHOLE_WORD}) and an? half ([a-z]+)\b", re.I), _and_a_half),
    (_AFTER_NUMBER, _spelling),
    (re.compile(r"\b(?:an?|one) ([a-z]+) and a half\b", re.I), r"1.5 \1"),
    (re.compile(r"\b(\d+) ([a-z]+) and a half\b", re.I), r"\1.5 \2"),
    (re.compile(r"\bhalf (?:of )?(?:an?|one) ([a-z]+)\b", re.I), r"0.5 \1"),
    (re.compile(r"(?<!and )\b(?:an?|one) half (?:an? |of an? )?([a-z]+)\b", re.I), r"0.5 \1"),
    (_FRACTION, _fraction),
    # a fraction without its "a" ("quarter of a metre", "the quarter of a metre"): one part
    (re.compile(r"(?<!and )(?<!and a )\b(third|quarter|fourth|fifth|sixth|eighth|tenth) of (?:an?|one) ([a-z]+)\b",
                re.I), lambda m: f"{1 / _DENOMINATORS[m.group(1).lower()]:.6g} {m.group(2)}"),
    # "a couple of inches": two (a "few" is vague and stays unread)
    (re.compile(r"\ba couple (?:of )?([a-z]+)\b", re.I), r"2 \1"),
    (re.compile(r"\b(?:an?|one|per) (second|sec|minute|min|hour)\b", re.I), r"per \1"),
    (re.compile(r"\bpersecond\b"), "per second"),
]


# The lifted types' physical quantities, as quantulum names their entities (time for the
# "per second" of a speed): the unit words a misspelling is corrected to.
_SPELLING_ENTITIES = ("length", "angle", "time", "speed")


def _quantulum_units():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from quantulum3 import load

        return load.units("en_US")


@lru_cache(maxsize=1)
def _unit_vocabulary() -> dict:
    """What is read from quantulum's unit list without a parse: the misspelling targets
    (``_unit_words``) and every unit surface and symbol as tokens (``_may_hold_quantity``).
    Loading quantulum costs about half a CPU second, so this is cached on disk per
    quantulum version (``disk_cache``) and quantulum is loaded only for a text that may
    hold a quantity."""
    from importlib.metadata import version

    from parsec_tui.core.disk_cache import cache_dir, read_json, write_json

    key = f"quantulum3 {version('quantulum3')} vocabulary v2"
    path = cache_dir("quantities") / "vocabulary.json"
    cached = read_json(path, key)
    if isinstance(cached, dict) and isinstance(cached.get("unit_words"), dict) \
            and isinstance(cached.get("surfaces"), list) and isinstance(cached.get("numbers"), list) \
            and all(isinstance(k, str) and isinstance(v, str) for k, v in cached["unit_words"].items()) \
            and all(isinstance(s, list) and all(isinstance(t, str) for t in s) for s in cached["surfaces"]):
        return cached
    units = _quantulum_units()
    surfaces = set()
    for table in (units.surfaces_all, units.symbols_all, units.surfaces_lower, units.symbols_lower):
        for surface in table:
            tokens = _surface_tokens(surface)
            if tokens:
                surfaces.add(tuple(sorted(tokens)))
    from quantulum3 import language

    lists = language.get("regex", "en_US")
    numbers = {w for w in [*lists.UNITS, *lists.TENS, *lists.SCALES, *lists.DECIMALS] if w}
    numbers |= {w + "s" for w in lists.DECIMALS} | {"halves"}  # "two thirds", "three quarters"
    vocabulary = {"unit_words": _spelling_targets(units), "surfaces": sorted(list(s) for s in surfaces),
                  "numbers": sorted(numbers)}
    write_json(path, key, vocabulary)
    return vocabulary


def _surface_tokens(text: str) -> set[str]:
    """Lower-case words and single symbols ("m/s" -> m, /, s): how a unit may show in a text."""
    return set(re.findall(r"[^\W\d_]+|[^\w\s]", text.lower()))


def _may_hold_quantity(text: str) -> bool:
    """Could quantulum read a number here? Only with a digit, a number word, or "a"/"an"
    with a unit's words ("a foot"); a text with none of them is not parsed (saving the
    library's load for most explanations). tests/core/test_quantities.py checks that this
    changes no reading."""
    if any(c.isnumeric() for c in text):
        return True
    tokens = _surface_tokens(text)
    vocabulary = _unit_vocabulary()
    if not tokens.isdisjoint(vocabulary["numbers"]):
        return True
    if not tokens & {"a", "an"}:
        return False
    return any(tokens.issuperset(surface) for surface in vocabulary["surfaces"])


@lru_cache(maxsize=1)
def _unit_words() -> dict[str, str]:
    """Single-word unit names (singular and plural) of the lifted types' dimensions, from
    quantulum's unit list: word -> the unit it names."""
    return _unit_vocabulary()["unit_words"]


def _spelling_targets(units) -> dict[str, str]:
    words: dict[str, str] = {}
    for unit in units.names.values():
        if unit.entity.name not in _SPELLING_ENTITIES:
            continue
        for surface in unit.surfaces:
            surface = surface.lower()
            if " " in surface or "-" in surface or not surface.isalpha() or len(surface) < 4:
                continue
            words.setdefault(surface, unit.name)
            words.setdefault(surface + ("es" if surface.endswith(("ch", "sh", "s")) else "s"), unit.name)
    if "foot" in words:
        words.setdefault("feet", words["foot"])
    return words


def _english_base(word: str) -> str | None:
    """The WordNet base form of ``word`` ("tiles" -> "tile", "inchs" -> "inch"), or None
    when it is no English word or WordNet is unavailable."""
    try:
        from parsec_tui.core.wordnet_store import load_words

        return load_words().morphy(word)
    except Exception as exc:  # no WordNet: a typo is then not told from an English word
        record(log, f"WordNet base form of {word!r}", exc, logging.DEBUG)
        return None


def _closest_unit_word(word: str) -> str | None:
    """The unit word ``word`` is a typo of: the same first letter, 1 edit away (2 from 9
    letters on), one unit only, and ``word`` itself no English word ("3 tiles" is no
    "3 miles"). None when it is spelt right or is no near miss."""
    vocabulary = _unit_words()
    if word in vocabulary:
        return None
    limit = 2 if len(word) >= 9 else 1
    best, best_distance = [], limit + 1
    for candidate in vocabulary:
        if candidate[0] != word[0]:
            continue
        d = edit_distance(word, candidate, limit)
        if d < best_distance:
            best, best_distance = [candidate], d
        elif d == best_distance:
            best.append(candidate)
    if best_distance > limit or len({vocabulary[b] for b in best}) != 1:
        return None
    base = _english_base(word)
    if base is not None and base not in vocabulary:
        return None  # an English word of its own
    return min(best)


def _rewrite(text: str) -> tuple[str, list[int]]:
    """Apply _REWRITES; return the new text and, per new character, its original index."""
    origin = list(range(len(text) + 1))
    for pattern, template in _REWRITES:
        pieces, new_origin, last = [], [], 0
        for match in pattern.finditer(text):
            pieces.append(text[last:match.start()])
            new_origin.extend(origin[last:match.start()])
            replacement = template(match) if callable(template) else match.expand(template)
            pieces.append(replacement)
            # The replacement's characters map onto the matched span, proportionally.
            span_len = match.end() - match.start()
            for i in range(len(replacement)):
                new_origin.append(origin[match.start() + min(span_len - 1, i * span_len // max(1, len(replacement)))])
            last = match.end()
        pieces.append(text[last:])
        new_origin.extend(origin[last:])
        text = "".join(pieces)
        origin = new_origin
    return text, origin


# --------------------------------------------------------------------------- conversion


def _unit_expression(quantity, keep: int | None = None) -> str | None:
    """A pint unit expression from quantulum's parsed dimensions, preferring what was said.

    ``keep`` uses only the first dimensions: quantulum sometimes glues a following word
    on as a unit ("15 degrees at most" -> degree·ampere-turn, from "at").
    """
    dims = (getattr(quantity.unit, "original_dimensions", None) or [])[:keep]
    parts = []
    ureg = pint_registry()
    for dim in dims:
        candidates = [dim.get("surface"), dim.get("base")]
        if dim.get("base") == "second of arc":
            candidates = ["second"] + candidates  # "5 cm per second" means time
        chosen = None
        for candidate in candidates:
            if not candidate:
                continue
            candidate = candidate.strip().rstrip(".")
            if candidate == "degree angle":
                candidate = "degree"
            try:
                ureg.Unit(candidate)
            except Exception as exc:  # not a unit pint knows: try the next reading
                record(log, f"pint unit {candidate!r}", exc, logging.DEBUG)
                continue
            chosen = candidate
            break
        if chosen is None:
            return None
        power = dim.get("power", 1)
        parts.append(f"({chosen})**{power}" if power != 1 else f"({chosen})")
    return "*".join(parts) if parts else None


def _classify(value: float, expression: str, entity: str) -> tuple[str, float] | None:
    """(lifted type, SI value) of value·expression, or None when it is none of ours."""
    ureg = pint_registry()
    try:
        unit = ureg.parse_expression(expression)
        q = value * unit
    except Exception as exc:  # an expression pint cannot read is no quantity of ours
        record(log, f"pint expression {expression!r}", exc, logging.DEBUG)
        return None
    dims = q.dimensionality
    try:
        if dims == ureg.meter.dimensionality:
            return "distance", float(q.to("meter").magnitude)
        if dims == (ureg.meter / ureg.second).dimensionality:
            return "speed", float(q.to("meter/second").magnitude)
        if entity == "angle" or (dims == ureg.radian.dimensionality and str(q.units) in
                                 ("degree", "radian", "arcminute", "arcsecond", "turn", "gradian")):
            return "angle", float(q.to("degree").magnitude)
    except Exception as exc:  # a conversion pint refuses: none of our types
        record(log, f"pint conversion of {q}", exc, logging.DEBUG)
        return None
    return None


# --------------------------------------------------------------------------- context


_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?|n't|\d+(?:\.\d+)?", re.I)


def _words_before(text: str, index: int, count: int = 6) -> list[str]:
    words = _WORD.findall(re.sub(r"n't\b", " not", text[:index].lower()))
    return words[-count:]


def _bound_words_before(text: str, index: int) -> list[str]:
    """The words before a quantity that may bound it: those of its own phrase."""
    start = max((m.end() for m in PHRASE_BREAK.finditer(text, 0, index)), default=0)
    return _words_before(text[start:index], index - start)


def _words_after(text: str, index: int, count: int = 4) -> list[str]:
    return _WORD.findall(text[index:].lower())[:count]


def _ends_with(words: list[str], phrases) -> bool:
    joined = " " + " ".join(words)
    return any(joined.endswith(" " + p) for p in phrases)


def _starts_with(words: list[str], phrases) -> bool:
    joined = " ".join(words) + " "
    return any(joined.startswith(p + " ") for p in phrases)


def _bound_before(words: list[str]) -> str | None:
    """Bound from the words right before a quantity."""
    # comparative + "than", possibly negated: "closer than" -> max, "no closer than" -> min.
    if len(words) >= 2 and words[-1] == "than" and words[-2] in _COMPARATIVE_DIRECTION:
        direction = _COMPARATIVE_DIRECTION[words[-2]]
        # "no closer than", "don't get nearer than": a negation shortly before flips it
        if any(w in NEGATORS | {"any"} for w in words[-5:-2]):
            direction = -direction
        return "min" if direction > 0 else "max"
    said = [(len(p.split()), bound) for phrases, bound in ((_MAX_BEFORE, "max"), (_MIN_BEFORE, "min"))
            for p in phrases if _ends_with(words, (p,))]
    if not said:
        return None
    length, bound = max(said, key=lambda s: s[0])  # "no more than", not "more than"
    phrase, rest = words[len(words) - length:], words[:len(words) - length]
    if phrase[0] not in NEGATORS and any(w in NEGATORS for w in rest):
        # "don't come within a foot", "never more than 20 cm a second": a negation before
        # the bound, in its phrase, turns it round
        return "min" if bound == "max" else "max"
    return bound


def bound_after_length(words: list[str]) -> int:
    """How many of ``words`` (those right after a quantity) say its bound ("20 cm a second
    tops", "a foot or more"): the words of the phrase ``_bound_after`` reads, 0 for none."""
    joined = " ".join(words) + " "
    return max((len(p.split()) for p in _MIN_AFTER + _MAX_AFTER if joined.startswith(p + " ")), default=0)


def _bound_after(words: list[str]) -> str | None:
    if _starts_with(words, _MIN_AFTER):
        return "min"
    if _starts_with(words, _MAX_AFTER):
        return "max"
    return None


def _comparative_after(words: list[str]) -> tuple[int, str | None] | None:
    """'10 cm further' / '5 cm closer' / '10 cm more': (direction, type or None)."""
    if not words:
        return None
    first = words[0]
    if first in _PREPOSITIONS and len(words) > 1 and words[1] in _NOUN_PHRASE_STARTS:
        return None  # "3 inches above the bowl" says where, not "3 inches more"
    if first in _COMPARATIVE_DIRECTION and not (len(words) > 1 and words[1] == "than"):
        kind = _COMPARATIVE_TYPE.get(first)
        if kind is None and len(words) > 1 and words[1] in _ADVERB_TYPE:
            kind = _ADVERB_TYPE[words[1]][0]
        return _COMPARATIVE_DIRECTION[first], kind
    return None


def _step_from(words_before: list[str]) -> float:
    if _ends_with(words_before, _SMALL_WORDS):
        return _SMALL_STEP
    if _ends_with(words_before, _LARGE_WORDS):
        return _LARGE_STEP
    return _PLAIN_STEP


_TIMES = re.compile(r"\b(twice|thrice|(\d+(?:\.\d+)?|two|three|four|five|ten)\s+times)\s+(as\s+)?$", re.I)
_TIMES_WORDS = {"twice": 2.0, "thrice": 3.0, "two": 2.0, "three": 3.0, "four": 4.0, "five": 5.0, "ten": 10.0}
_HALF_AS = re.compile(r"\bhalf\s+as\s+$", re.I)
_BASE_ADJECTIVE = {"far": ("distance", 1), "fast": ("speed", 1), "quick": ("speed", 1),
                   "quickly": ("speed", 1), "slow": ("speed", -1), "slowly": ("speed", -1),
                   "close": ("distance", -1), "near": ("distance", -1)}


def _relative_quantities(text: str, taken: list[tuple[int, int]]) -> list[Quantity]:
    """Comparatives with no number: 'a bit farther', 'slower', 'twice as far', 'more slowly'."""
    found = []
    lowered = text.lower()
    for match in re.finditer(r"[a-z]+", lowered):
        word = match.group()
        start, end = match.span()
        if any(a <= start < b for a, b in taken):
            continue
        kind = direction = None
        factor = None
        if word in _COMPARATIVE_TYPE:
            kind, direction = _COMPARATIVE_TYPE[word], _COMPARATIVE_DIRECTION[word]
        elif word in ("more", "less"):
            after = _words_after(text, end, 1)
            if after and after[0] in _ADVERB_TYPE:
                kind, sign = _ADVERB_TYPE[after[0]]
                direction = sign * (1 if word == "more" else -1)
                end = end + text[end:].lower().index(after[0]) + len(after[0])
        elif word in _BASE_ADJECTIVE:
            prefix = lowered[:start]
            times = _TIMES.search(prefix)
            if times:
                raw = times.group(1).split()[0].lower()
                n = _TIMES_WORDS.get(raw) or float(raw)
                kind, sign = _BASE_ADJECTIVE[word]
                factor = n if sign > 0 else 1.0 / n
                direction, start = sign, times.start()
            elif _HALF_AS.search(prefix):
                kind, sign = _BASE_ADJECTIVE[word]
                factor = 0.5 if sign > 0 else 2.0
                direction, start = sign, _HALF_AS.search(prefix).start()
        if kind is None:
            continue
        after = _words_after(text, end, 2)
        if after and after[0] == "than" and len(after) > 1 and re.match(r"\d", after[1]):
            continue  # "farther than 30 cm" is a bound on a number, read elsewhere
        before = _words_before(text, start, 4)
        if before and before[-1] in NEGATORS:
            continue  # "not faster" is no request for a change
        if factor is None:
            step = _step_from(before)
            factor = step if direction > 0 else 1.0 / step
        found.append(Quantity(
            value=None, lifted_type=kind, unit=SI_UNITS[kind], span=(start, end),
            text=text[start:end], relative=Relative(factor=factor, phrase=text[start:end]),
            bound="min" if factor > 1 else "max",
        ))
    return found


# --------------------------------------------------------------------------- API


def find_quantities(text: str, default_unit: str | None = None) -> list[Quantity]:
    """Every distance, angle and speed in ``text``, absolute or relative, in text order.

    ``default_unit`` (e.g. "cm") lets a bare number count as a distance/speed/angle in that
    unit; without it, bare numbers are ignored, except that "tilt 10" never is read either.
    """
    if not text or not text.strip():
        return []
    rewritten, origin = _rewrite(text)
    results: list[Quantity] = []
    unit_sizes: list[float | None] = []  # SI size of one unit as said, per result
    for q in _quantulum_parse(rewritten):
        start, end = q.span
        ostart, oend = origin[start], origin[min(end, len(origin) - 1)]
        if end >= len(rewritten):
            oend = len(text)
        surface = text[ostart:oend]
        entity = getattr(getattr(q.unit, "entity", None), "name", "")
        if q.unit.name in ("dimensionless", "count", "unk"):
            classified = _bare_number(q.value, default_unit)
        elif entity == "dimensionless":
            # quantulum files "turn" (an angle to pint) under dimensionless, next to
            # "dozen" or "percent": pint's dimension decides, else it is a bare number
            expression = _unit_expression(q)
            classified = (_classify(q.value, expression, "") if expression else None) or \
                _bare_number(q.value, default_unit)
        else:
            classified = None
            dims = getattr(q.unit, "original_dimensions", None) or []
            # A word quantulum could not name ("unk": the "ma" of "max") is no unit, and
            # nothing after it is part of this one (pint would read "ma" as milli-annum).
            known = next((i for i, d in enumerate(dims) if d.get("base") == "unk"), len(dims))
            for keep in range(known, 0, -1):
                expression = _unit_expression(q, keep)
                classified = _classify(q.value, expression, "" if keep < len(dims) else entity) if expression else None
                if classified is not None:
                    if keep < len(dims):  # the span ends with the last dimension kept
                        last = (dims[keep - 1].get("surface") or "").strip()
                        cut = surface.lower().rfind(last.lower()) if last else -1
                        if cut >= 0:
                            oend = ostart + cut + len(last)
                            surface = text[ostart:oend]
                    break
        if classified is None:
            continue
        kind, si = classified
        after = _words_after(text, oend)
        bound = _bound_before(_bound_words_before(text, ostart)) or _bound_after(after)
        relative = None
        comparative = _comparative_after(after)
        if comparative is not None and bound is None:
            direction, comp_kind = comparative
            relative = Relative(offset=direction * si, phrase=text[ostart:oend])
            bound = "min" if direction > 0 else "max"
            if comp_kind is not None and kind != comp_kind:
                continue
        dims = getattr(q.unit, "original_dimensions", None) or []
        spoken = " ".join(d.get("surface") or "" for d in dims).strip()
        results.append(Quantity(
            value=None if relative else si, lifted_type=kind, unit=SI_UNITS[kind],
            span=(ostart, oend), text=surface, bound=bound, relative=relative,
            spoken_unit=spoken,
        ))
        unit_sizes.append(si / q.value if q.value else None)
    results = _join_compounds(text, results, unit_sizes)
    for pattern, metres in _APPROXIMATE_LENGTHS.items():
        for match in re.finditer(pattern, text, re.I):
            bound = _bound_before(_bound_words_before(text, match.start())) or _bound_after(_words_after(text, match.end()))
            results.append(Quantity(
                value=metres, lifted_type="distance", unit="m", span=match.span(),
                text=match.group(), bound=bound, approximate=True, spoken_unit=match.group(),
            ))
    taken = [r.span for r in results]
    results += _measure_phrases(text, taken)
    taken = [r.span for r in results]
    results = _merge_comparatives(results, _relative_quantities(text, taken))
    results.sort(key=lambda r: r.span)
    return results


# "a hand's width", "two fingers' breadth", "one hand length": a count, a noun, and a noun
# of the dimension it measures along.
_MEASURE_PHRASE = re.compile(r"\b(an?|one|two|three|four|five|six|seven|eight|nine)\s+([a-z]+?)(?:'s|s'|\u2019s|s)?"
                             r"\s+([a-z]+)\b", re.I)


def _measure_phrases(text: str, taken: list[tuple[int, int]]) -> list[Quantity]:
    """Measures said as a thing's extent ("a hand's width above the table", "two fingers'
    breadth"): English measures a length by a count of a thing of known size along one of
    its dimensions. Read when the noun is a unit of length to pint ("hand" is 4 inches, the
    horse measure named for the hand's breadth) and the noun after it names a dimension
    (a sense under WordNet's ``magnitude.n.01``: width, breadth, length, height, depth).
    Approximate, as "an arm's length" is: a hand is as wide as whose hand it is. Without
    WordNet nothing is read this way; a noun alone ("give me a hand") is no measure."""
    out: list[Quantity] = []
    for m in _MEASURE_PHRASE.finditer(text):
        if any(a < m.end() and m.start() < b for a, b in taken):
            continue
        unit, dimension = m.group(2).lower(), m.group(3).lower()
        metres = _length_unit_size(unit)
        if metres is None or not _names_dimension(dimension):
            continue
        count = _NUMERATORS[m.group(1).lower()]
        bound = _bound_before(_bound_words_before(text, m.start())) or _bound_after(_words_after(text, m.end()))
        out.append(Quantity(value=count * metres, lifted_type="distance", unit="m", span=m.span(),
                            text=m.group(), bound=bound, approximate=True, spoken_unit=m.group()))
    return out


@lru_cache(maxsize=256)
def _length_unit_size(word: str) -> float | None:
    """One ``word`` in metres when pint reads it as a unit of length, else None."""
    if len(word) < 3:
        return None
    registry = pint_registry()
    try:
        size = (1 * registry.parse_units(word)).to("m").magnitude
    except Exception:  # noqa: BLE001 - not a unit of length pint knows
        return None
    return float(size)


@lru_cache(maxsize=256)
def _names_dimension(word: str) -> bool:
    """Has noun ``word`` a sense under WordNet's ``magnitude.n.01`` (width, length, height)?"""
    try:
        from parsec_tui.core.wordnet_store import is_under, load_words

        return any(is_under(sense, ("magnitude.n.01",)) for sense in load_words().synsets(word, "n"))
    except Exception:  # noqa: BLE001 - no WordNet: no dimension is known
        return False


_COMPOUND_GAP = re.compile(r"\s*(?:and\s+)?")  # not a comma: "1 m, 20 cm" may be a list


def _join_compounds(text: str, results: list[Quantity], unit_sizes: list[float | None]
                    ) -> list[Quantity]:
    """'2 feet 6 inches', '1 m and 20 cm': a quantity right after one of the same type,
    in a smaller unit and less than one of the bigger unit, adds to it."""
    joined: list[Quantity] = []
    sizes: list[float | None] = []
    for q, size in zip(results, unit_sizes):
        if joined:
            first, first_size = joined[-1], sizes[-1]
            gap = text[first.span[1]:q.span[0]]
            if (first.lifted_type == q.lifted_type and first.relative is None and q.relative is None
                    and first.value is not None and q.value is not None and first_size
                    and size and size < first_size and q.value < first_size
                    and _COMPOUND_GAP.fullmatch(gap)):
                start, end = first.span[0], q.span[1]
                joined[-1] = replace(first, value=first.value + q.value, span=(start, end),
                                     text=text[start:end], bound=first.bound or q.bound,
                                     spoken_unit=f"{first.spoken_unit} {q.spoken_unit}".strip())
                continue
        joined.append(q)
        sizes.append(size)
    return joined


def _merge_comparatives(numbers: list[Quantity], comparatives: list[Quantity]) -> list[Quantity]:
    """A comparative next to a number of the same type qualifies it, it asks for nothing
    on its own: "slower, 5 cm/s" is at most 5 cm/s; "10 cm further away" is one offset."""
    merged = list(numbers)
    for comparative in comparatives:
        same_type = [i for i, q in enumerate(merged) if q.lifted_type == comparative.lifted_type]
        if not same_type:
            merged.append(comparative)
            continue
        for i in same_type:
            if merged[i].bound is None and merged[i].relative is None:
                merged[i] = replace(merged[i], bound=comparative.bound)
    return merged


def _bare_number(value: float, default_unit: str | None) -> tuple[str, float] | None:
    if default_unit is None or value is None or not math.isfinite(value):
        return None
    expression = {"deg": "degree", "°": "degree"}.get(default_unit, default_unit)
    entity = "angle" if expression == "degree" else ""
    return _classify(value, expression, entity)


def parse_quantity(text: str, lifted_type: str, default_unit: str | None = None) -> Quantity | None:
    """The first quantity of ``lifted_type`` in ``text``, or None.

    A bare number is read as degrees for an angle (the only unit people use for tilt), and
    in ``default_unit`` for a distance or speed when the caller gives one (a value question
    that showed its unit); otherwise a bare number is too ambiguous to read.
    """
    if lifted_type not in SI_UNITS:
        raise ValueError(f"unknown lifted type {lifted_type!r}; expected one of {LIFTED_TYPES}")
    if default_unit is None and lifted_type == "angle":
        default_unit = "deg"
    for quantity in find_quantities(text, default_unit=default_unit):
        if quantity.lifted_type == lifted_type:
            return quantity
    return None

