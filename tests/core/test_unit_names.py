"""Telling a word that names no length, angle or speed without loading pint
(``units.may_be_unit_of``): the eig reader's answer must be pint's own on every word of
the shipped explanation corpora and on unit words in many spellings."""

from __future__ import annotations

from pathlib import Path

import pytest

from parsec_tui.core import units
from parsec_tui.core.methods.eig import evidence
from parsec_tui.core.text import STOP_WORDS, words

ROOT = Path(__file__).resolve().parents[2]
SI = (("m",), ("deg",), ("m/s",), ("deg", "m", "m/s"))
UNIT_WORDS = ("cm centimetre centimetres centimeter centimeters mm millimetres metre metres meters m "
              "inch inches in foot feet ft yard yards km kilometre mile miles degree degrees deg radian "
              "radians turn turns arcminute mph knots knot cup cups gallon second seconds minute "
              "kilofoot megametre decimetres nanometer hand hands span").split()


def corpus_words() -> set[str]:
    out: set[str] = set()
    for folder in (ROOT / "scenarios" / "explanations", ROOT / "data"):
        for path in folder.rglob("*"):
            if path.suffix in (".txt", ".tsv", ".yaml", ".jsonl") and path.is_file():
                out.update(words(path.read_text(encoding="utf-8", errors="replace")))
    return out


@pytest.mark.parametrize("si", SI)
def test_the_same_answer_as_pint_on_every_corpus_word(si):
    every = sorted(corpus_words() | set(UNIT_WORDS))
    assert len(every) > 500
    def pint_alone(w: str) -> bool:  # the reader before: short and stop words apart, pint decides
        return len(w) >= 2 and w not in STOP_WORDS and evidence._pint_reads_unit(w, si)

    wrong = [w for w in every if evidence._is_unit.__wrapped__(w, si) != pint_alone(w)]
    assert wrong == []
    told = [w for w in every if not units.may_be_unit_of(w, si)]
    assert len(told) > len(every) / 2  # most words are told without pint


def test_a_unit_of_another_dimension_is_told_without_pint():
    assert not units.may_be_unit_of("cup", ("m", "deg", "m/s"))  # a volume
    assert not units.may_be_unit_of("spilled", ("m", "deg", "m/s"))
    assert units.may_be_unit_of("centimetres", ("m",))
    assert units.may_be_unit_of("degrees", ("deg",))


def test_a_damaged_names_file_is_made_again(tmp_path, monkeypatch):
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    units._unit_names.cache_clear()
    try:
        assert units._unit_names() is not None
        path = tmp_path / "quantities" / "pint_units.json"
        path.write_text(path.read_text()[:-40])  # cut short
        units._unit_names.cache_clear()
        table = units._unit_names()
        assert table is not None and "metre" in table["names"]
        assert not units.may_be_unit_of("spilled", ("m",))
    finally:
        units._unit_names.cache_clear()
