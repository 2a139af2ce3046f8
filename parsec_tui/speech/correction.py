"""Phonetic snapping: map a near-miss recognition onto the closest phrase it could be.

Used for answer grammars: when PocketSphinx cannot reach the grammar's end within the
audio it returns the best *partial* path ("forty two" for "forty centimetres", "not" for
"nope"), which is no answer at all. Such a result is snapped to the complete grammar phrase
whose pronunciation (CMU dictionary phonemes) is closest by edit distance. A complete phrase
is left alone: the decoder's own choice is better informed than phonemes alone.
"""

from __future__ import annotations

from functools import lru_cache

VOWELS = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"}


def strip_stress(phones: str) -> tuple[str, ...]:
    return tuple(p.rstrip("012") for p in phones.split())


def phone_distance(a: tuple[str, ...], b: tuple[str, ...]) -> float:
    """Levenshtein distance over phonemes; a vowel for a vowel costs half (accents move vowels)."""
    prev = [float(j) for j in range(len(b) + 1)]
    for i, pa in enumerate(a, 1):
        cur = [float(i)] + [0.0] * len(b)
        for j, pb in enumerate(b, 1):
            sub = 0.0 if pa == pb else 0.5 if (pa in VOWELS and pb in VOWELS) else 1.0
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + sub)
        prev = cur
    return prev[-1]


class PhraseSnapper:
    """Snaps text to the nearest of a fixed set of phrases, by first-pronunciation phonemes."""

    def __init__(self, phrases: list[str], pronunciations: dict[str, list[str]]):
        self.prons = {w: strip_stress(ps[0]) for w, ps in pronunciations.items() if ps}
        self.phrases = {p: self.phonemes(p) for p in phrases}
        self.phrases = {p: ph for p, ph in self.phrases.items() if ph is not None}

    def phonemes(self, text: str) -> tuple[str, ...] | None:
        out: list[str] = []
        for w in text.split():
            if w not in self.prons:
                return None
            out += self.prons[w]
        return tuple(out)

    @lru_cache(maxsize=1024)
    def snap(self, text: str) -> str:
        """``text`` if it is a complete phrase (or empty), else the closest complete phrase."""
        if not text or text in self.phrases:
            return text
        heard = self.phonemes(text)
        if heard is None:
            return text
        return min(self.phrases, key=lambda p: (phone_distance(heard, self.phrases[p]), len(p)))
