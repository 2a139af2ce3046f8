"""Reading a change of a constraint's value from what a person says at any point of the
conversation: "30 cm is enough", "make it 20", "a bit less", "closer is fine", "halve
that", "10 cm more", "not 50, 40", "not sure".

One reader for every driver (TUI, ``ask``, scripts, speech, the session): the dialogue
uses it for the answers to a proposal and to a value question, the repair session for a
change to the constraint in play once it is planned. It needs only the value in force
(``current``), what the failed plan measured (``measured``, for a constraint with no
value yet) and which way the constraint bounds its value (``bound``: "min" for "at
least", "max" for "at most"), so it stays pure.

What is read, in order of precedence:

1. a number with (or, in the unit the value is shown in, without) its unit, skipping one
   that is negated ("not 50, 40") or that repeats the value in force;
2. a multiple: "halve that", "double it", "twice as far", "a third less", "20% more";
3. an offset: "10 cm more", "5 degrees less", "5 cm closer";
4. a direction, with a step size from its degree words ("a bit" 1.25x, plain 1.5x,
   "much" 2x): the value's own comparatives (more, less, lower, higher, smaller, bigger),
   those of its dimension (farther / closer for a distance, faster / slower for a speed,
   "more upright" / "more tilt" for a tilt), strictness (stricter, looser, relax), and
   complaints about the value in force ("too close", "too much", "too strict"); "not so
   close" turns the direction round.

Step sizes and word classes are English grammar about quantities, not tuned to any
corpus; ``data/value_corrections.tsv`` is the held-out test (``bench/value_changes.py``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from parsec_tui.core.quantities import Quantity, find_quantities
from parsec_tui.core.text import expand_contractions
from parsec_tui.core.units import DISPLAY_UNITS, SI_UNITS, format_quantity

SMALL_STEP, PLAIN_STEP, LARGE_STEP = 1.25, 1.5, 2.0
_SMALL = ("a bit", "a little", "a little bit", "a tiny bit", "slightly", "a tad", "a touch", "somewhat",
          "just a bit", "just a little", "little", "bit")
_LARGE = ("much", "a lot", "way", "far", "lots", "significantly", "considerably", "a good deal", "a great deal",
          "a good bit", "loads")

# The value's own comparatives: +1 makes it larger, -1 smaller.
_VALUE_DIRECTION = {
    "more": 1, "less": -1, "bigger": 1, "larger": 1, "greater": 1, "higher": 1, "longer": 1, "smaller": -1,
    "lower": -1, "fewer": -1, "shorter": -1, "increase": 1, "increased": 1, "raise": 1, "decrease": -1,
    "decreased": -1, "reduce": -1, "reduced": -1, "shrink": -1, "extend": 1, "widen": 1, "bump": 1,
}
# Comparatives of one dimension (only a value of that dimension is changed by them).
_TYPED_DIRECTION = {
    "farther": ("distance", 1), "further": ("distance", 1), "wider": ("distance", 1),
    "closer": ("distance", -1), "nearer": ("distance", -1),
    "faster": ("speed", 1), "quicker": ("speed", 1), "speedier": ("speed", 1), "slower": ("speed", -1),
    "straighter": ("angle", -1), "flatter": ("angle", -1), "steeper": ("angle", 1),
}
# After "more"/"less": a noun naming the quantity itself ("more room", "less tilt") keeps the
# direction; an adjective naming the goal of a tilt limit ("more upright") reverses it; an
# adverb or adjective of a dimension ("more slowly", "less close") gives it its sign.
_QUANTITY_NOUNS = {
    "distance": {"distance", "space", "room", "gap", "clearance", "margin", "berth", "separation", "away", "far"},
    "angle": {"tilt", "tilting", "angle", "lean", "leaning", "tip", "tipping", "tilted", "slant"},
    "speed": {"speed", "pace", "velocity", "fast", "quickly", "quick", "rapid", "rapidly"},
}
_GOAL_ADJECTIVES = {"angle": {"upright", "vertical", "level", "straight", "flat", "even"}}
_OPPOSITE_ADJECTIVES = {"distance": {"close", "near", "closely", "tight"}, "speed": {"slowly", "slow", "gently"}}
# Plain adjectives of a dimension: a change only when negated ("not so close").
_DIMENSION_ADJECTIVES = {"close": ("distance", -1), "near": ("distance", -1), "far": ("distance", 1),
                         "fast": ("speed", 1), "quick": ("speed", 1), "quickly": ("speed", 1),
                         "slow": ("speed", -1), "slowly": ("speed", -1), "tilted": ("angle", 1)}
# "too X": the value in force is off in this direction, so the change goes the other way.
_TOO = {
    "close": ("distance", 1), "near": ("distance", 1), "tight": ("distance", 1), "far": ("distance", -1),
    "distant": ("distance", -1), "fast": ("speed", -1), "quick": ("speed", -1), "quickly": ("speed", -1),
    "slow": ("speed", 1), "slowly": ("speed", 1), "tilted": ("angle", -1), "steep": ("angle", -1),
    "much": (None, -1), "high": (None, -1), "big": (None, -1), "large": (None, -1), "long": (None, -1),
    "little": (None, 1), "low": (None, 1), "small": (None, 1), "short": (None, 1),
}
# Strictness: +1 asks more of the constraint (a larger minimum, a smaller maximum).
_STRICTER = {"stricter": 1, "strict": 1, "tighter": 1, "tight": 1, "safer": 1, "careful": 1, "cautious": 1, "conservative": 1,
             "looser": -1, "loose": -1, "relax": -1, "relaxed": -1, "loosen": -1, "lenient": -1, "laxer": -1,
             "lax": -1, "generous": -1, "slack": -1, "leeway": -1}
# Verbs and particles of change: "slow down", "speed up", "back off", "ease off".
_PHRASES = [
    (r"\bslow(?:s|ed)? (?:it )?down\b", ("speed", -1)), (r"\bspeed(?:s|ed)? (?:it )?up\b", ("speed", 1)),
    (r"\b(?:back|stay|keep|move|go) (?:a (?:bit|little) )?(?:further |farther )?(?:off|back|away)\b", ("distance", 1)),
    (r"\bease (?:it )?off\b", ("strict", -1)), (r"\b(?:turn|bring|dial|take|tone) (?:it |that )?down\b", (None, -1)),
    (r"\b(?:turn|bring|dial) (?:it |that )?up\b", (None, 1)), (r"\bcut (?:it |that )?(?:back|down)\b", (None, -1)),
]
_NEGATION = {"not", "no", "never", "nothing", "without"}
_SOFTENERS = {"so", "that", "as", "too", "any", "quite", "this", "very"}

# Multiples: "halve", "double", "a third less", "20% more", "three times as far".
_FRACTIONS = {"half": 2, "third": 3, "quarter": 4, "fourth": 4, "fifth": 5, "tenth": 10}
_COUNTS = {"twice": 2, "double": 2, "doubled": 2, "triple": 3, "tripled": 3, "thrice": 3, "quadruple": 4}
_NUMBER_WORDS = {"two": 2, "three": 3, "four": 4, "five": 5, "ten": 10}


@dataclass(frozen=True)
class ValueChange:
    """A new value for a constraint, and how it was read (for saying so)."""

    lifted_type: str
    value: float  # the new value, SI (m, deg, m/s)
    old: float | None  # the value it replaces (None: the constraint had none yet)
    base: float | None  # what a relative change was applied to (the value in force, or the measurement)
    how: str  # "said" | "multiple" | "offset" | "direction" | "default"
    words: str  # the words it was read from
    chosen: bool = False  # the value is the robot's own pick for words that say no amount (the session's)

    @property
    def relative(self) -> bool:
        return self.how != "said"

    @property
    def direction(self) -> int:
        """+1 larger, -1 smaller, 0 the same, relative to the value it replaces (or its base)."""
        ref = self.old if self.old is not None else self.base
        if ref is None or math.isclose(ref, self.value, rel_tol=1e-9):
            return 0
        return 1 if self.value > ref else -1

    def unit(self) -> str:
        return SI_UNITS[self.lifted_type]

    def describe(self, measured_words: str = "the failed run") -> str:
        """How the value was chosen, for a person: "30 cm", "40 cm, a bit less than 50 cm"."""
        unit = self.unit()
        new = format_quantity(unit, self.value)
        if self.how == "said" or self.base is None:
            return new
        basis = format_quantity(unit, self.base)
        if self.old is None:
            basis = f"the {basis} {measured_words} measured"
        ratio = self.value / self.base
        way = "more" if ratio > 1 else "less"
        if self.how == "offset":
            return f"{new}, {format_quantity(unit, abs(self.value - self.base))} {way} than {basis}"
        if self.how == "multiple":
            named = {0.5: "half of", 2.0: "twice", 3.0: "three times"}.get(round(ratio, 2))
            return f"{new}, {named} {basis}" if named else f"{new}, {ratio:.2g} times {basis}"
        degree = "a bit " if max(ratio, 1 / ratio) < 1.3 else "much " if max(ratio, 1 / ratio) > 1.8 else ""
        return f"{new}, {degree}{way} than {basis}"


def shown_unit(lifted_type: str, value: float | None) -> str:
    """The unit a bare number means: the one the value in force is shown in ("50 cm" ->
    cm, "1.20 m" -> m), else the type's display unit."""
    if value is None:
        return DISPLAY_UNITS.get(lifted_type, SI_UNITS[lifted_type])
    shown = format_quantity(SI_UNITS[lifted_type], value)
    return "deg" if shown.endswith("°") else shown.split()[-1]


def display_round(lifted_type: str, value: float) -> float:
    """``value`` to the precision it is shown with (1 cm, 1°, 1 cm/s), never to zero, so
    what the robot says is what it plans with."""
    unit = SI_UNITS[lifted_type]
    step = {"m": 0.01 if value < 1.0 else 0.01, "deg": 1.0, "m/s": 0.01}.get(unit, 0.0)
    if step <= 0:
        return value
    rounded = round(value / step) * step
    return rounded if rounded > 0 else step


def _normalise(text: str) -> str:
    return " " + re.sub(r"\s+", " ", expand_contractions(text).replace(",", " , ")) + " "


def _degree_factor(before: str, after: str = "") -> float:
    """The step of a direction from the words around it ("a bit" less, "slow down a lot")."""
    tail = " " + " ".join(before.split()[-3:]) + " " + " ".join(after.split()[:4]) + " "
    if any(f" {w} " in tail for w in _LARGE):
        return LARGE_STEP
    if any(f" {w} " in tail for w in _SMALL):
        return SMALL_STEP
    return PLAIN_STEP


def _negated(before: str) -> bool:
    """A negation shortly before ("not so close", "no closer", "do not go any faster")."""
    words = before.split()[-4:]
    for i, w in enumerate(words):
        if w in _NEGATION and all(x in _SOFTENERS or x in ("go", "get", "be", "move", "do") for x in words[i + 1:]):
            return True
    return False


def _absolute(text: str, lifted_type: str, current: float | None) -> Quantity | None:
    """The number said for the value (see the module docstring, 1)."""
    unit = shown_unit(lifted_type, current)
    found = [q for q in find_quantities(text, default_unit=unit) if q.lifted_type == lifted_type]
    # "half of that", "three times as far": the number is a multiple, not the value
    multiple = _multiple(text.lower())
    multiples = [multiple[2]] if multiple is not None else []
    plain = []
    for q in found:
        if q.relative is not None or _offset_sign(text, q) is not None:
            continue
        if any(a < q.span[1] and q.span[0] < b and not (q.spoken_unit and q.span[0] <= a) for a, b in multiples) \
                and not re.search(r"\d", q.text):
            continue  # a multiple ("a quarter of that"), unless the fraction is a value with its unit ("a quarter of a metre")
        before = _normalise(text[:q.span[0]]).split()
        if before and before[-1] in _NEGATION and q.bound is None:
            continue  # "not 50, 40": 50 is the value being replaced
        if q.value is None or not math.isfinite(q.value):
            continue
        plain.append(q)
    if len(plain) > 1 and current is not None:
        others = [q for q in plain if not math.isclose(q.value, current, rel_tol=1e-6)]
        plain = others or plain
    return plain[-1] if plain else None  # people self-correct: the last number stands


# "reduce it by 10", "add 5 cm", "another 10 cm", "take 5 cm off": a number that is an offset
_OFFSET_BEFORE = {"add": 1, "plus": 1, "another": 1, "extra": 1, "additional": 1, "minus": -1, "subtract": -1}
_OFFSET_VERBS = {"increase": 1, "raise": 1, "extend": 1, "widen": 1, "up": 1, "decrease": -1, "reduce": -1,
                 "lower": -1, "cut": -1, "drop": -1, "shrink": -1, "down": -1}


def _offset_sign(text: str, q: Quantity) -> int | None:
    """+1 / -1 when the number ``q`` is said as a change rather than a value, else None."""
    before = _normalise(text[:q.span[0]]).split()
    after = _normalise(text[q.span[1]:]).split()
    if before and before[-1] in _OFFSET_BEFORE:
        return _OFFSET_BEFORE[before[-1]]
    if before and before[-1] == "by":
        verbs = [_OFFSET_VERBS[w] for w in before[-5:-1] if w in _OFFSET_VERBS]
        if verbs:
            return verbs[-1]
    if before and before[-1] in ("take", "takes") and after[:1] == ["off"]:
        return -1
    return None


def _offset(text: str, lifted_type: str, current: float | None) -> tuple[float, str] | None:
    """An offset in SI and its words ("10 cm more", "reduce it by 10", "add 5 cm")."""
    unit = shown_unit(lifted_type, current)
    for q in find_quantities(text, default_unit=unit):
        if q.lifted_type != lifted_type:
            continue
        if q.relative is not None and q.relative.offset:
            return q.relative.offset, q.text
        sign = _offset_sign(text, q)
        if sign is not None and q.value is not None:
            return sign * q.value, q.text
    return None


_MULTIPLE = re.compile(
    r"\b(?:(?P<halve>halve|halved|halving)\b"
    r"|(?P<count>twice|double|doubled|triple|tripled|thrice|quadruple)\b"
    r"|(?P<times>(?:\d+(?:\.\d+)?|two|three|four|five|ten)) times\b"
    r"|(?:an?|one) (?P<fraction>half|third|quarter|fourth|fifth|tenth)\b"
    r"|(?P<percent>\d+(?:\.\d+)?) ?(?:%|percent\b|per cent\b)"
    r"|(?P<halfword>half\b))(?P<rest>(?: [a-z%]+){0,3})")
_MORE_WORDS = {"more", "further", "farther", "bigger", "larger", "longer", "higher", "faster", "extra", "up",
               "increase", "greater", "wider", "quicker"}
_LESS_WORDS = {"less", "closer", "smaller", "shorter", "lower", "slower", "nearer", "fewer", "off", "down",
               "reduce", "decrease", "cut"}


def _multiple(normal: str) -> tuple[float, str, tuple[int, int]] | None:
    """A factor said as a multiple (see the module docstring, 2), its words and span."""
    for m in _MULTIPLE.finditer(normal):
        if _fraction_of_a_unit(normal[m.start():m.end()]):
            continue  # "half a metre more", "a quarter of a metre": an amount, not a multiple
        found = _factor(m, normal)
        if found is not None:
            return found[0], found[1], m.span()
    return None


def _fraction_of_a_unit(words: str) -> bool:
    """Whether the fraction these words open is part of a quantity said with its unit
    ("half a metre", "a quarter of a metre"): an amount (an offset or a value), not a
    multiple of the value in force."""
    return any(q.spoken_unit and q.span[0] == 0 for q in find_quantities(words))


def _factor(m: re.Match, normal: str) -> tuple[float, str] | None:
    """The factor one multiple-phrase match asks for, or None ("half a metre" is a value)."""
    rest = set(m.group("rest").split())
    before = set(normal[:m.start()].split()[-2:])
    more = bool(rest & _MORE_WORDS or before & {"increase", "raise", "up"})
    less = not more and bool(rest & _LESS_WORDS or before & {"reduce", "decrease", "cut", "lower", "by"})
    words = m.group(0).strip()
    if m.group("halve"):
        return 0.5, words
    if m.group("count"):
        n = _COUNTS[m.group("count")]
        return (1.0 / n if rest & {"closer", "slower", "smaller", "less", "nearer"} else float(n)), words
    if m.group("times"):
        n = float(_NUMBER_WORDS.get(m.group("times")) or m.group("times"))
        if n <= 0:
            return None
        return (1.0 / n if rest & _LESS_WORDS else n), words
    if m.group("fraction"):
        part = 1.0 / _FRACTIONS[m.group("fraction")]
        if more:
            return 1.0 + part, words
        if less:
            return 1.0 - part, words
        return (part, words) if rest & {"of", "that", "it", "this", "as"} else None
    if m.group("percent"):
        p = float(m.group("percent")) / 100.0
        if more:
            return 1.0 + p, words
        return (1.0 - p, words) if less and p < 1.0 else None
    if m.group("halfword"):
        if more:
            return 1.5, words
        if rest & {"of", "that", "it", "this", "as", "the"} or less or "in" in before:
            return 0.5, words
    return None


def _names_other_dimension(normal: str, lifted_type: str) -> bool:
    """Does the text name a quantity of another dimension than ``lifted_type`` (a noun or
    verb of ``_QUANTITY_NOUNS``, "tilts" as "tilt") and none of its own? Then a word of no
    dimension ("too much") is about that other quantity."""
    def named(kind: str) -> bool:
        nouns = _QUANTITY_NOUNS.get(kind, set())
        return any(t in nouns or (t.endswith("s") and t[:-1] in nouns) for t in normal.split())
    return not named(lifted_type) and any(named(kind) for kind in _QUANTITY_NOUNS if kind != lifted_type)


def _direction(normal: str, lifted_type: str, bound: str | None) -> tuple[int, float, str] | None:
    """A direction (+1 larger / -1 smaller), its step and its words (docstring, 4)."""
    strict_sign = {"min": 1, "max": -1}.get(bound or "")
    found: list[tuple[int, int, float, str]] = []  # (position, direction, step, words)

    def add(start: int, direction: int, words: str) -> None:
        before = normal[:start]
        if _negated(before):
            direction = -direction
        found.append((start, direction, _degree_factor(before, normal[start + len(words):]), words))

    for pattern, (kind, sign) in _PHRASES:
        for m in re.finditer(pattern, normal):
            if kind == "strict":
                if strict_sign:
                    add(m.start(), sign * strict_sign, m.group(0))
            elif kind is None or kind == lifted_type:
                add(m.start(), sign, m.group(0))
    for m in re.finditer(r"[a-z%]+", normal):
        word, start = m.group(), m.start()
        after = normal[m.end():].split()[:2]
        before_word = normal[:start].split()[-1:] or [""]
        if before_word[0] == "too" and word in _TOO:
            kind, sign = _TOO[word]
            if kind is None and _names_other_dimension(normal, lifted_type):
                continue  # "it still tilts too much": a tilt's "too much", not a distance's
            if kind is None or kind == lifted_type:
                found.append((start, sign, _degree_factor(normal[:start - 4]), f"too {word}"))
            continue
        if before_word[0] == "too" and word in _STRICTER and strict_sign:
            found.append((start, -_STRICTER[word] * strict_sign, PLAIN_STEP, f"too {word}"))
            continue
        if word in ("more", "less") and after:
            nxt = after[0]
            sign = 1 if word == "more" else -1
            if nxt in _QUANTITY_NOUNS.get(lifted_type, ()):
                add(start, sign, f"{word} {nxt}")
                continue
            if nxt in _GOAL_ADJECTIVES.get(lifted_type, ()):
                add(start, -sign, f"{word} {nxt}")
                continue
            if nxt in _OPPOSITE_ADJECTIVES.get(lifted_type, ()):
                add(start, -sign, f"{word} {nxt}")
                continue
            if nxt in _STRICTER and strict_sign:
                add(start, sign * _STRICTER[nxt] * strict_sign, f"{word} {nxt}")
                continue
            if any(nxt in nouns for kind, nouns in _QUANTITY_NOUNS.items() if kind != lifted_type):
                continue  # "more speed" says nothing about a distance
            if len(after) > 1 and nxt == "than" and re.match(r"\d", after[1]):
                continue  # "more than 30 cm": a bound on a number, read as the number
        if word in _TYPED_DIRECTION and _TYPED_DIRECTION[word] is not None:
            kind, sign = _TYPED_DIRECTION[word]
            if kind == lifted_type:
                add(start, sign, word)
            continue
        if word in _STRICTER and (word.endswith("er") or word in ("relax", "loosen", "relaxed")
                                  or _negated(normal[:start])):
            if strict_sign:  # "stricter", "relax it", "not so strict"
                add(start, _STRICTER[word] * strict_sign, word)
            continue
        if word in _DIMENSION_ADJECTIVES and _negated(normal[:start]):
            kind, sign = _DIMENSION_ADJECTIVES[word]
            if kind == lifted_type:  # "not so close": farther; "not that fast": slower
                found.append((start, -sign, PLAIN_STEP, word))
            continue
        if word in _VALUE_DIRECTION:
            if len(after) > 1 and after[0] == "than" and re.match(r"\d", after[1]):
                continue  # "less than 30 cm": a bound on a number, read as the number
            add(start, _VALUE_DIRECTION[word], word)
    if not found:
        return None
    found.sort()
    _, direction, step, words = found[-1]  # the last one stands ("more... no, less")
    return direction, step, words


def read_value_change(text: str, lifted_type: str, *, current: float | None = None,
                      measured: float | None = None, bound: str | None = None) -> ValueChange | None:
    """The value ``text`` asks for, or None when it asks for no change of it.

    ``current``: the value in force (relative changes apply to it); without one, to
    ``measured`` (what the failed plan measured). ``bound``: "min" or "max", the way the
    constraint bounds its value (for "stricter", "looser").
    """
    if lifted_type not in SI_UNITS or not text or not text.strip():
        return None
    absolute = _absolute(text, lifted_type, current)
    if absolute is not None:
        return ValueChange(lifted_type, float(absolute.value), current, None, "said", absolute.text)
    base = current if current is not None else measured
    if base is None or not base > 0:
        return None
    normal = _normalise(text)
    multiple = _multiple(normal)
    if multiple is not None:
        factor, words, _ = multiple
        return ValueChange(lifted_type, display_round(lifted_type, base * factor), current, base, "multiple", words)
    offset = _offset(text, lifted_type, current)
    if offset is not None:
        value = base + offset[0]
        if value > 0:
            return ValueChange(lifted_type, display_round(lifted_type, value), current, base, "offset", offset[1])
    direction = _direction(normal, lifted_type, bound)
    if direction is not None:
        sign, step, words = direction
        value = base * step if sign > 0 else base / step
        return ValueChange(lifted_type, display_round(lifted_type, value), current, base, "direction", words)
    return None


def default_value(lifted_type: str, measured: float | None, bound: str | None, step: float = PLAIN_STEP,
                  words: str = "not sure") -> ValueChange | None:
    """A value for a person who leaves it to the robot ("not sure", "just a little"): the
    failed run's measurement moved ``step`` times toward what the constraint asks (a
    larger minimum, a smaller maximum). None without a measurement or a bound."""
    if measured is None or not measured > 0 or bound not in ("min", "max"):
        return None
    value = measured * step if bound == "min" else measured / step
    return ValueChange(lifted_type, display_round(lifted_type, value), None, measured, "default", words)


_LITTLE = re.compile(r"\b(?:just )?(?:a )?(?:little|bit|tad|touch|smidge)(?: bit)?\b|\bslightly\b|\bsomewhat\b")
_LOT = re.compile(r"\b(?:a lot|lots|much|way more|a good deal|considerably|significantly)\b")


def degree_only(text: str) -> float | None:
    """The step a bare degree asks for ("just a little" 1.25, "a lot" 2.0), or None when
    the text is no bare degree ("a little less" is a direction, read elsewhere)."""
    normal = _normalise(text)
    if any(w in normal.split() for w in (*_VALUE_DIRECTION, *_TYPED_DIRECTION)):
        return None
    if _LOT.search(normal):
        return LARGE_STEP
    if _LITTLE.search(normal):
        return SMALL_STEP
    return None


def value_words() -> frozenset[str]:
    """Every word this reader gives a meaning to (what is not a correction in an answer)."""
    out = set(_VALUE_DIRECTION) | set(_STRICTER) | set(_TOO) | set(_COUNTS) | set(_FRACTIONS) | set(_NUMBER_WORDS)
    out |= {w for w in _TYPED_DIRECTION} | set(_DIMENSION_ADJECTIVES) | {"too", "times", "percent", "halve", "half"}
    for group in (_QUANTITY_NOUNS, _GOAL_ADJECTIVES, _OPPOSITE_ADJECTIVES):
        for words in group.values():
            out |= words
    for phrase in (*_SMALL, *_LARGE):
        out |= set(phrase.split())
    out |= {"down", "up", "off", "back", "away", "ease", "cut", "slow", "speed", "turn", "bring", "dial", "of", "as"}
    return frozenset(out)


__all__ = ["ValueChange", "value_words", "default_value", "degree_only", "display_round", "read_value_change", "shown_unit"]
