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

UNITS = {
    "distance": ["centimetres", "centimetre", "metres", "metre", "millimetres", "inches", "inch", "feet", "foot"],
    "angle": ["degrees", "degree"],
    "speed": ["centimetres per second", "centimetres a second", "metres per second", "metre per second",
              "metres a second", "inches per second"],
}
LIFTED_TYPES = tuple(UNITS)
GRAMMAR_MODES = ("yes_no", "value") + tuple(f"value:{t}" for t in LIFTED_TYPES)


def lifted_of(mode: str) -> tuple[str, ...]:
    """Lifted types a value mode accepts ("value" -> all of them)."""
    if mode == "value":
        return LIFTED_TYPES
    if mode.startswith("value:") and mode[6:] in UNITS:
        return (mode[6:],)
    return ()


def number_phrases() -> list[str]:
    """Spoken numbers: 'one' .. 'ninety nine', 'a hundred', 'half a', 'a', 'one and a half'."""
    out = ONES[1:]
    for tens in TENS:
        out.append(tens)
        out += [f"{tens} {one}" for one in ONES[1:10]]
    return out + ["a hundred", "one hundred", "a", "an", "half a"] + [f"{d} and a half" for d in ONES[1:10]]


def _alternatives(phrases: list[str]) -> str:
    return " | ".join(phrases)


def answer_jsgf(mode: str) -> str:
    """JSGF grammar for a grammar mode (value answers may also be yes/no/unsure)."""
    rules = [
        "#JSGF V1.0;", "grammar answers;",
        f"<yes> = {_alternatives(YES)};",
        f"<no> = {_alternatives(NO)};",
        f"<unsure> = {_alternatives(UNSURE)};",
    ]
    if mode == "yes_no":
        rules.append("public <answer> = <yes> | <no> | <unsure>;")
        return "\n".join(rules)
    units = [u for t in lifted_of(mode) for u in UNITS[t]]
    rules.append(f"<digit> = {_alternatives(ONES[1:10])};")
    rules.append(f"<teen> = {_alternatives(ONES[10:])};")
    rules.append(f"<tens> = {_alternatives(TENS)};")
    rules.append("<number> = <digit> | <teen> | <tens> [<digit>] | [a | one] hundred | a | an | half a"
                 " | <digit> and a half;")
    rules.append(f"<unit> = {_alternatives(sorted(set(units)))};")
    rules.append("<value> = [about | at least | at most] <number> <unit>;")
    rules.append("public <answer> = <value> | <yes> | <no> | <unsure>;")
    return "\n".join(rules)


def answer_phrases(mode: str) -> list[str]:
    """All complete answer phrases of a mode (Vosk's grammar; PocketSphinx's completion step)."""
    phrases = YES + NO + UNSURE
    units = [u for t in lifted_of(mode) for u in UNITS[t]]
    phrases += [f"{n} {u}" for n in number_phrases() for u in units]
    return phrases


def vosk_grammar(mode: str, known: set[str] | None = None) -> str:
    """Vosk grammar JSON; ``known`` (the model's words) drops phrases the model cannot say."""
    phrases = answer_phrases(mode)
    if known is not None:
        phrases = [p for p in phrases if all(w in known for w in p.split())]
    extra = ["[unk]"] if known is None or "[unk]" in known else []
    return json.dumps(phrases + extra, ensure_ascii=False)


def grammar_words() -> set[str]:
    """Every word the answer grammars use (they must all be in the pronunciation dictionary)."""
    words = {w for p in answer_phrases("value") for w in p.split()}
    words |= {"about", "at", "least", "most", "one", "hundred"}
    return words
