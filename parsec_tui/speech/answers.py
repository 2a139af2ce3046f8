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
    """A reading that means an answer of the mode's kind and says nothing else: every word is
    one answers are made of, or part of the quantity the core reads in it ("one point five
    metres", "a metre and a half", "three quarters of a metre")."""
    said = meaning(text, mode)
    if said is None:
        return False
    if said[0] == "value":
        from parsec_tui.core.quantities import find_quantities
        from parsec_tui.core.units import DISPLAY_UNITS

        lifted = lifted_of(mode)
        for q in find_quantities(text, default_unit=DISPLAY_UNITS.get(lifted[0]) if len(lifted) == 1 else None):
            if q.lifted_type in lifted:
                text = text[:q.span[0]] + " " + text[q.span[1]:]  # the quantity's own words are fine
                break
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


# English number words that sound alike in pairs: "thirteen"/"thirty" ... "nineteen"/"ninety".
_TEEN_TY = {"thirteen": "thirty", "fourteen": "forty", "fifteen": "fifty", "sixteen": "sixty",
            "seventeen": "seventy", "eighteen": "eighty", "nineteen": "ninety"}
_TEEN_TY.update({v: k for k, v in list(_TEEN_TY.items())})

# When a reading is doubted, how many readings the confirmation offers (the first is the heard one)
MAX_CHOICES = 3
FUSION_POLICIES = ("all_agree", "one_agrees", "whisper_only")
# chosen on the older answer sets (bench/speech_engines.py tuning answers): "one_agrees" with
# Moonshine as a second free reading asked back 16 % with no confident-but-wrong answer, where
# "all_agree" asked back 34-37 % and "whisper_only" let 1-3 wrong answers through as sure
# ... and with yes/no answers PocketSphinx's small grammar is accurate (34/36) while a
# flipped yes/no misleads the dialogue most, so there every reading must agree: measured
# on 167 tuning answers, asked back 23 %, confident-but-wrong 0 (one_agrees everywhere: 20 %, 1)
FUSION_POLICY = {"yes_no": "all_agree", "value": "one_agrees"}


def sound_alike(text: str) -> str | None:
    """The reading with a -teen/-ty number swapped ("fifteen degrees" -> "fifty degrees"), or None."""
    words = text.split()
    for i, w in enumerate(words):
        if w in _TEEN_TY and not (i + 1 < len(words) and words[i + 1] in
                                  ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine")):
            return " ".join(words[:i] + [_TEEN_TY[w]] + words[i + 1:])
    return None


def grammar_can_say(text: str, mode: str) -> bool:
    """Whether the question's answer grammar holds ``text`` as one of its phrases: only then is a
    grammar recogniser's different reading evidence against it (it cannot hear "i think so")."""
    return " ".join(text.split()) in _phrases(mode)


@lru_cache(maxsize=16)
def _phrases(mode: str) -> frozenset[str]:
    from .grammar import answer_phrases

    return frozenset(answer_phrases(mode))


def fuse_readings(primary: str, primary_sure: bool, others: list[str], mode: str,
                  policy: str | None = None, grammar: str | None = None,
                  rules: frozenset[str] = frozenset({"grammar_scope", "two_others"})) -> tuple[str, bool, list[str]]:
    """(text to use, confident, alternatives) from a free recogniser's reading of an answer
    (``primary``, Whisper: ``primary_sure`` when its own scores raise no doubt), the other free
    recognisers' readings (``others``: Moonshine) and the answer grammar's (``grammar``:
    PocketSphinx; for older callers it may also be the first of ``others``).

    The primary reading is used when it is a well-formed answer of the question's kind, else
    the first other reading that is. It is confident when the primary was used, was sure, and
    (``policy``) every / at least one other reading means the same. ``rules``:

    - "grammar_scope": the grammar's different reading counts against the primary only when
      the grammar could have said the primary's phrase (a phrase outside it, "i think so",
      is one the grammar recogniser can only mishear);
    - "two_others": when the primary has no meaning of the asked kind, two other recognisers
      that mean the same, with none meaning something else, are sure together.

    Alternatives: the other readings with a different meaning, then the -teen/-ty twin of the
    used one, at most ``MAX_CHOICES - 1``, for a confirmation turn.
    """
    policy = policy or FUSION_POLICY["yes_no" if mode == "yes_no" else "value"]
    free_others = [r for r in others if r]
    if grammar is None and others:  # older callers: the grammar's reading first
        grammar, free_others = others[0], [r for r in others[1:] if r]
    grammar = grammar or ""
    readings = [r for r in [primary, grammar, *free_others] if r]
    chosen = next((r for r in readings if well_formed(r, mode)), None)
    if chosen is None:
        chosen = next((r for r in [grammar, *free_others] if r and meaning(r, mode) is not None), primary)
    said = meaning(chosen, mode)
    voters = list(free_others)
    if grammar:
        if "grammar_scope" not in rules or grammar_can_say(chosen, mode) or meaning(grammar, mode) == said:
            voters.append(grammar)
    other_meanings = [meaning(r, mode) for r in voters]
    agree = [m == said for m in other_meanings if m is not None]
    confident = chosen == primary and primary_sure and said is not None and (
        # sure needs corroboration: another recogniser that means the same (and, "all_agree",
        # none that means something else)
        (any(agree) and all(agree)) if policy == "all_agree" else any(agree) if policy == "one_agrees" else True)
    if not confident and "two_others" in rules and said is not None and chosen != primary \
            and meaning(primary, mode) is None:
        meanings = [meaning(r, mode) for r in [grammar, *free_others] if r]
        known = [m for m in meanings if m is not None]
        confident = len(known) >= 2 and all(m == said for m in known)
    alternatives: list[str] = []
    seen = {said}
    candidates = [r for r in readings if r != chosen]
    twin = sound_alike(chosen)
    if twin:
        candidates.append(twin)
    for r in candidates:
        m = meaning(r, mode)
        if m is None or m in seen:
            continue
        seen.add(m)
        alternatives.append(r)
        if len(alternatives) >= MAX_CHOICES - 1:
            break
    return chosen, confident, alternatives
