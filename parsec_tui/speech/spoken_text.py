"""Recognised text in the form the dialogue and the other engines use: lower-case spoken words.

Whisper writes like a transcriber ("Keep at least 30cm away from Alex, please.", "1.5 m",
"20°", "25 cm/s"); PocketSphinx, Vosk and the answer grammars produce spoken words
("thirty centimetres"). One form for all engines keeps the answer checks, the fusion and the
benchmark's word metrics engine-neutral, and the core reads spoken numbers
(``core.quantities``): digits become words (num2words, already a dependency of quantulum3),
unit symbols become unit words, punctuation goes, one spelling per word.

A decimal comma ("1,5 m") is read as a decimal point when it cannot be a thousands
separator (not followed by exactly three digits): "1,5 m" is one point five metres, never 5 m.
"""

from __future__ import annotations

import re

from .adaptation import normalise

# Unit symbols after a number (longest first), in words the dialogue reads.
_UNIT_SYMBOLS = [
    ("cm/s", "centimetres per second"), ("mm/s", "millimetres per second"), ("m/s", "metres per second"),
    ("km/h", "kilometres per hour"), ("cm", "centimetres"), ("mm", "millimetres"), ("km", "kilometres"),
    ("m", "metres"), ("ft", "feet"), ("°", "degrees"), ("deg", "degrees"), ("%", "percent"),
]  # not "in" ("put 2 in the bowl") nor ' and " (quotes)
_NUMBER = r"\d+(?:[.,]\d+)*"
_UNIT_AFTER = re.compile(
    rf"({_NUMBER})\s*(" + "|".join(re.escape(s) for s, _ in _UNIT_SYMBOLS) + r")(?![a-z])", re.I)
_UNIT_WORDS = dict(_UNIT_SYMBOLS)
_DIGITS = re.compile(_NUMBER)


def _number_text(raw: str) -> str:
    """'30' -> 'thirty', '1.5' -> 'one point five', '1,5' -> 'one point five', '1,500' -> 'one thousand five hundred'."""
    from num2words import num2words

    if "," in raw:
        head, *rest = raw.split(",")
        if all(len(r) == 3 for r in rest) and "." not in raw:
            raw = head + "".join(rest)  # thousands separators
        elif len(rest) == 1 and "." not in raw:
            raw = f"{head}.{rest[0]}"  # a decimal comma
        else:
            raw = raw.replace(",", "")
    if "." in raw:
        whole, _, frac = raw.partition(".")
        if not frac:
            return _number_text(whole)
        # digit by digit after the point, as people say it ("zero point two five")
        return f"{num2words(int(whole or 0))} point " + " ".join(num2words(int(d)) for d in frac)
    return num2words(int(raw))


def spoken_words(text: str) -> str:
    """Whisper-style text as spoken words: '30cm' -> 'thirty centimetres', 'Alex's' kept."""
    text = text.replace("\u2019", "'")

    def unit(match: re.Match) -> str:
        return f" {match.group(1)} {_UNIT_WORDS.get(match.group(2).lower(), match.group(2))} "

    text = _UNIT_AFTER.sub(unit, text)
    text = _DIGITS.sub(lambda m: " " + _number_text(m.group(0)) + " ", text)
    text = text.replace("-", " ")  # "forty-five", "thirty-centimetre"
    return normalise(text)
