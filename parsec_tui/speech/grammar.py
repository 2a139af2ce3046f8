"""Answer grammars, used only while a yes/no or value question is pending.

A grammar always returns something inside it (an explanation would come out as "no"), so
it is switched on per question and off again. Modes: "yes_no", "value" (any unit) and
"value:distance" / "value:angle" / "value:speed" (only that quantity's units: fewer
alternatives, fewer confusions). The same phrases feed PocketSphinx (JSGF) and Vosk (a
JSON list of phrases).
"""

from __future__ import annotations

import json

from .vocabulary import ONES, TENS

# Few alternatives on purpose: each one more is one more way to mishear. A bare "sure" is
# left out: it swallowed "not sure" in tests.
YES = ["yes", "yeah", "yep", "yes please", "correct"]
NO = ["no", "nope", "no thanks", "wrong"]
UNSURE = ["not sure", "i'm not sure", "i don't know", "maybe"]

# Units by lifted type, each with the numbers a person plausibly gives for a limit in it
# (a robot keeping a distance, tilting, moving): fewer alternatives, fewer confusions.
# (singular, plural, largest whole number); "a"/"an"/"one"/"half a" take the singular.
UNIT_RANGES = {
    "distance": [("centimetre", "centimetres", 100), ("millimetre", "millimetres", 100),
                 ("metre", "metres", 3), ("inch", "inches", 36), ("foot", "feet", 6)],
    "angle": [("degree", "degrees", 90)],
    "speed": [("centimetre per second", "centimetres per second", 100),
              ("centimetre a second", "centimetres a second", 100),
              ("metre per second", "metres per second", 2), ("metre a second", "metres a second", 2),
              ("inch per second", "inches per second", 40)],
}
# the lowest whole number worth offering per type: a limit of 1-4 degrees is no tilt limit
# anyone states, and "two"/"three" are what PocketSphinx makes of a synthetic "ten"
MIN_WHOLE = {"distance": 1, "angle": 5, "speed": 1}
BARE_NUMBERS = True
UNITS = {t: sorted({u for s, p, _ in r for u in (s, p)}) for t, r in UNIT_RANGES.items()}
LIFTED_TYPES = tuple(UNITS)
GRAMMAR_MODES = ("yes_no", "value") + tuple(f"value:{t}" for t in LIFTED_TYPES)


def lifted_of(mode: str) -> tuple[str, ...]:
    """Lifted types a value mode accepts ("value" -> all of them)."""
    if mode == "value":
        return LIFTED_TYPES
    if mode.startswith("value:") and mode[6:] in UNITS:
        return (mode[6:],)
    return ()


def number_words(n: int) -> str:
    """1 -> 'one', 42 -> 'forty two', 100 -> 'a hundred'."""
    if n == 100:
        return "a hundred"
    if n < 20:
        return ONES[n]
    tens, ones = divmod(n, 10)
    return TENS[tens - 2] + (f" {ONES[ones]}" if ones else "")


def number_phrases() -> list[str]:
    """Spoken numbers: 'one' .. 'ninety nine', 'a hundred', 'half a', 'a', 'one and a half'."""
    out = [number_words(n) for n in range(1, 101)]
    return out + ["one hundred", "a", "an", "half a"] + [f"{d} and a half" for d in ONES[1:10]]


def _value_phrases(lifted: str) -> list[str]:
    """Every value answer of one lifted type: number + unit, or a bare number (the question's
    default unit); singular/plural agreement ('a foot', 'two feet', never 'a feet')."""
    low = MIN_WHOLE[lifted]
    out: list[str] = []
    for singular, plural, top in UNIT_RANGES[lifted]:
        article = "an" if singular[0] in "aeiou" else "a"
        if low <= 1:
            out += [f"{article} {singular}", f"one {singular}"]
        if top <= 10:
            out += [f"half {article} {singular}"] + [f"{number_words(d)} and a half {plural}" for d in range(1, top)]
        out += [f"{number_words(n)} {plural}" for n in range(max(2, low), top + 1)]
    if BARE_NUMBERS:
        out += [number_words(n) for n in range(low, 101)]  # units optional
    return out


_VOWELS = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"}
# reduced or British vowels the CMU dictionary (American) lacks for answer words
EXTRA_PRONUNCIATIONS = {"correct": ["K AH R EH K T"], "half": ["HH AA F"]}


def _non_rhotic(phones: str) -> str:
    """British pronunciation: no R after a vowel unless a vowel follows ("metre" M IY T AH)."""
    ph, out = phones.split(), []
    for i, p in enumerate(ph):
        nxt = ph[i + 1] if i + 1 < len(ph) else None
        if p == "ER" and nxt not in _VOWELS:
            out.append("AH")
        elif not (p == "R" and out and out[-1] in _VOWELS and nxt not in _VOWELS):
            out.append(p)
    return " ".join(out)


def pronunciation_variants(word: str, prons: list[str]) -> list[str]:
    """An answer word's dictionary pronunciations plus non-rhotic and reduced variants
    (espeak-ng's and people's British voices say "metre", "forty", "four" without the R)."""
    out = list(prons)
    if word in {w for p in YES + NO + UNSURE for w in p.split()} - set(EXTRA_PRONUNCIATIONS):
        return out  # measured: a non-rhotic "sure" turned "no" into "not sure"
    for p in [_non_rhotic(p) for p in prons] + EXTRA_PRONUNCIATIONS.get(word, []):
        if p not in out:
            out.append(p)
    return out


def _alternatives(phrases: list[str]) -> str:
    return " | ".join(phrases)


def answer_jsgf(mode: str) -> str:
    """JSGF grammar for a grammar mode. A value question's grammar has numbers with units and
    "not sure", but no yes/no words ("a foot" was heard as "no")."""
    rules = ["#JSGF V1.0;", "grammar answers;", f"<unsure> = {_alternatives(UNSURE)};"]
    if mode == "yes_no":
        rules += [f"<yes> = {_alternatives(YES)};", f"<no> = {_alternatives(NO)};",
                  "public <answer> = <yes> | <no> | <unsure>;"]
        return "\n".join(rules)
    rules.append(f"<digit> = {_alternatives(ONES[1:10])};")
    ranges: dict[tuple[int, int], str] = {}  # (low, top) -> rule name: shared number rules

    def numbers(low: int, top: int) -> str:
        if (low, top) not in ranges:
            name = f"<n{low}_{top}>"
            ranges[(low, top)] = name
            # "twenty [<digit>]": the optional digit makes a round number ~9x likelier than
            # each of its neighbours (people state limits in round numbers; a flat list
            # turned "twenty degrees" into "twenty two")
            alts = [number_words(n) for n in range(low, min(top, 19) + 1)]
            alts += [TENS[t // 10 - 2] + (" [<digit>]" if t + 9 <= top else "") for t in range(20, min(top, 99) + 1, 10)]
            alts += ["a hundred"] if top >= 100 else []
            rules.append(f"{name} = {_alternatives(alts)};")
        return ranges[(low, top)]

    values: list[str] = []
    for lifted in lifted_of(mode):
        low = MIN_WHOLE[lifted]
        for singular, plural, top in UNIT_RANGES[lifted]:
            article = "an" if singular[0] in "aeiou" else "a"
            if low <= 1:
                values.append(f"({article} | one) {singular}")
            if top <= 10:
                values.append(f"half {article} {singular}")
                values.append(f"{numbers(1, top - 1)} and a half {plural}")
            values.append(f"{numbers(max(2, low), top)} {plural}")
        if BARE_NUMBERS:
            values.append(numbers(low, 100))
    rules.append(f"<number> = {_alternatives(sorted(set(values)))};")
    rules.append("<value> = [about | at least | at most] <number>;")
    rules.append("public <answer> = <value> | <unsure>;")
    return "\n".join(rules)


def answer_phrases(mode: str) -> list[str]:
    """All complete answer phrases of a mode (Vosk's grammar; PocketSphinx's completion step)."""
    if mode == "yes_no":
        return YES + NO + UNSURE
    return UNSURE + sorted({p for t in lifted_of(mode) for p in _value_phrases(t)})


def vosk_grammar(mode: str, known: set[str] | None = None) -> str:
    """Vosk grammar JSON; ``known`` (the model's words) drops phrases the model cannot say."""
    phrases = answer_phrases(mode)
    if known is not None:
        phrases = [p for p in phrases if all(w in known for w in p.split())]
    extra = ["[unk]"] if known is None or "[unk]" in known else []
    return json.dumps(phrases + extra, ensure_ascii=False)


def grammar_words() -> set[str]:
    """Every word the answer grammars use (they must all be in the pronunciation dictionary)."""
    words = {w for mode in ("yes_no", "value") for p in answer_phrases(mode) for w in p.split()}
    words |= {"about", "at", "least", "most", "one", "hundred"}
    return words
