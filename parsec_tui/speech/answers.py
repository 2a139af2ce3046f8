"""Fusing two recognisers' readings of one spoken answer (yes/no/value), and when to doubt it.

An answer is decoded by a free English recogniser (Moonshine: good at words, no grammar)
and by PocketSphinx in the question's answer grammar (always in the grammar, often the
wrong member of it). The rule is general, not tuned per phrase:

- the free reading is taken when it is a *well-formed* answer of the question's kind: the
  core's ``parse_answer`` reads it as yes/no/not sure (a yes/no question) or as a value of
  the asked quantity (a value question), and every word is one answers are made of (the
  grammar's words, the core's polarity lexicons and function words, digits); a transcript
  with other words in it ("maybe santa lincoln") is a garbled one, whatever it parses to;
- otherwise the grammar's reading is taken;
- the result is *confident* only when both readings mean the same; else the caller should
  confirm it ("I heard thirty centimetres - is that right?").
"""

from __future__ import annotations

from functools import lru_cache

from .grammar import grammar_words, lifted_of


class _Question:
    """Enough of a core Question for parse_answer."""

    def __init__(self, kind: str, lifted_type: str | None = None):
        self.kind, self.lifted_type = kind, lifted_type
        self.proposed = self.node = self.unit = self.measured = None


@lru_cache(maxsize=1)
def answer_vocabulary() -> frozenset[str]:
    from parsec_tui.core import answers as core

    words = set(grammar_words())
    for name in ("AFFIRM", "DENY", "HEDGE", "EPISTEMIC", "INTENSIFIERS", "COMPLETENESS", "BELIEF",
                 "NEGATORS", "FUNCTION_WORDS"):
        words |= set(getattr(core, name, ()))
    words |= {"about", "around", "roughly", "approximately", "maybe", "so", "not", "idea", "thanks",
              "centimeter", "centimeters", "meter", "meters", "millimeter", "millimeters", "cm", "mm"}
    return frozenset(words)


def meaning(text: str, mode: str) -> tuple | None:
    """What ``text`` means as an answer in ``mode``: ("yes",), ("unsure",), ("value", x) or None."""
    from parsec_tui.core.answers import AnswerError, parse_answer

    if not text:
        return None
    questions = ([_Question("yes_no")] if mode == "yes_no" else
                 [_Question("value", lifted) for lifted in lifted_of(mode)])
    for question in questions:
        try:
            answer = parse_answer(text, question)
        except AnswerError:
            continue
        if answer.kind == "value":
            return ("value", round(answer.value, 4))
        if mode == "yes_no" and answer.kind in ("yes", "no", "unsure") or answer.kind == "unsure":
            return (answer.kind,)
    return None


def well_formed(text: str, mode: str) -> bool:
    """A reading that means an answer of the mode's kind and says nothing else."""
    if meaning(text, mode) is None:
        return False
    vocabulary = answer_vocabulary()
    words = text.replace("'s", " is").split()
    return all(w in vocabulary or w.replace(".", "", 1).isdigit() for w in words)


def fuse_answer(free: str, grammar: str, mode: str) -> tuple[str, bool]:
    """(text to use, confident) from the free reading and the grammar reading of one answer."""
    if well_formed(free, mode):
        return free, meaning(free, mode) == meaning(grammar, mode)
    if grammar:
        return grammar, False
    return free, False
