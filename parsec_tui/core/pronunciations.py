"""The CMU pronouncing dictionary that pocketsphinx ships: read for recognition's cut-down
dictionary (``speech.adaptation``) and for words spelt by their sound (``core.feedback``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path


def cmudict_path() -> Path:
    import pocketsphinx

    return Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"


def read_pronunciations(words, path: Path | None = None) -> dict[str, list[str]]:
    """Pronunciations (all variants) of ``words`` from the CMU dictionary: one pass, ~50 ms.
    ``words``: a set, or None for every word of it."""
    path = path or cmudict_path()
    out: dict[str, list[str]] = {}
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            head, _, phones = line.partition(" ")
            word = head.split("(", 1)[0]
            if words is None or word in words:
                out.setdefault(word, []).append(phones.strip())
    return out


@lru_cache(maxsize=1)
def _dictionary() -> dict[str, list[str]]:
    """Every word of the dictionary -> its pronunciations as read (~0.3 s, ~35 MB, once);
    empty when it cannot be read (no pocketsphinx)."""
    try:
        return read_pronunciations(None)
    except Exception:  # noqa: BLE001 - no dictionary: no word is known by its sound
        return {}


@lru_cache(maxsize=None)
def pronounced(word: str) -> frozenset[tuple[str, ...]] | None:
    """``word``'s pronunciations as phonemes, stress marks dropped ("phone" and "fone": F OW
    N); None when the dictionary does not know it. Each word is converted when first asked:
    converting all 126,000 at once cost ~1.2 s and ~100 MB the first time a person typed a
    word WordNet does not know."""
    variants = _dictionary().get(word)
    if variants is None:
        return None
    return frozenset(tuple(p.rstrip("012") for p in phones.split()) for phones in variants)
