"""Reading a person's answer to a question: yes, no, not sure, a correction, or a value.

The reading is lexical polarity with negation scope, not a list of accepted sentences:

- a few standard lexicons say which words affirm ("yes", "sure", "correct", "right"),
  deny ("no", "nope", "wrong"), hedge ("maybe", "partly", "perhaps"), are epistemic
  ("sure", "know", "idea", "certain") or are completeness adverbs ("really", "quite",
  "exactly", "entirely");
- a negator ("not", "never", "n't", and "no" right before a noun-like polarity word)
  flips the next polarity word within a short window: "not wrong" affirms, "not correct"
  denies; a negated epistemic word is uncertainty ("not sure", "I don't know", "no idea"),
  a negated intensifier is a soft denial ("not really"), a negated completeness word is
  a partial answer ("not quite", "not entirely") and so counts as unsure;
- belief verbs carry the polarity of what follows ("I think so", "I don't think so");
- when signals conflict, the last one wins (people self-correct: "yes... no, wait").

Words that are none of these and no function word are *content*: "no, the bowl" and
"not the cup, the plate" are corrections (``Answer.text`` keeps the raw words);
``correction_text`` is the content that was not negated ("the plate"), ``rejected_text``
the content that was ("the cup"), so the dialogue can jump from one to the other.

Quantities ("30 cm", "a bit farther") are read by :mod:`parsec_tui.core.quantities`.
On a yes/no question about a constraint with a lifted value, an answer that names a value
("yes, but 40 cm", "no, 40 cm", "a bit farther") confirms the constraint with that value:
it comes back as ``kind="value"``.
"""

from __future__ import annotations

import logging
import math
import re

from parsec_tui.core.grounding import THRESHOLD_RANGE
from parsec_tui.core.quantities import Quantity, find_quantities, parse_quantity
from parsec_tui.core.value_changes import (PLAIN_STEP, ValueChange, default_value, degree_only, display_round,
                                           read_value_change, value_words)
from parsec_tui.core.text import (ANSWER_SCOPE_BREAK, FUNCTION_WORDS, MAX_ANSWER_CHARS, NEGATORS, expand_contractions,
                                  quoted)
from parsec_tui.core.turns import Answer, Question
from parsec_tui.core.units import DISPLAY_UNITS, SI_UNITS, format_quantity, spoken_example
from parsec_tui.errors import AnswerError
from parsec_tui.logs import record

log = logging.getLogger(__name__)


AFFIRM = {
    "yes", "yeah", "yea", "yep", "yup", "ya", "yah", "aye", "y", "sure", "correct", "right",
    "ok", "okay", "k", "kk", "absolutely", "definitely", "certainly", "exactly", "indeed",
    "affirmative", "true", "totally", "precisely", "agreed", "agree", "fine", "good",
    "perfect", "yes please", "please", "do", "go", "uh-huh", "mhm", "course", "obviously",
    "confirm", "confirmed", "alright", "great", "yess", "yesss", "si", "ja",
}
DENY = {
    "no", "nope", "nah", "naw", "n", "nay", "wrong", "incorrect", "false", "negative",
    "never", "nix", "noo", "nooo", "disagree", "stop", "dont", "don't",
}
HEDGE = {
    "maybe", "perhaps", "possibly", "partly", "partially", "somewhat", "kinda", "sorta",
    "unsure", "uncertain", "unclear", "depends", "dunno", "idk", "hmm", "hm", "whatever",
    "mixed", "both", "either", "halfway", "somehow",
}
# Negated, these mean "I can't say": not sure, don't know, no idea, not certain.
EPISTEMIC = {"sure", "certain", "know", "idea", "clue", "positive", "remember", "tell", "say"}
# Negated, "really"/"particularly" soften a denial: "not really" is no.
INTENSIFIERS = {"really", "particularly", "especially", "actually", "much", "at_all"}
# Negated, these say "partly": not quite, not exactly, not entirely.
COMPLETENESS = {"quite", "exactly", "entirely", "completely", "fully", "totally", "all", "always"}
BELIEF = {"think", "believe", "guess", "suppose", "reckon", "expect", "hope"}
# Multi-word hedges whose words are each harmless: "sort of", "kind of", "in part".
HEDGE_PHRASES = ("sort of", "kind of", "in part", "to some extent",
                 "more or less", "up to you", "you decide", "you choose", "hard to say",
                 "who knows", "doesn't matter", "does not matter", "not sure")
# Not a contraction: "not at all" is one negative-polarity intensifier.
_PHRASES = [(re.compile(r"\bat all\b"), "at_all")]
_TOKEN = re.compile(r"[a-z_]+(?:[-'][a-z]+)*|[0-9]+(?:\.[0-9]+)?|[,;.!?]")


def _normalise(text: str) -> str:
    text = expand_contractions(text)
    for pattern, replacement in _PHRASES:
        text = pattern.sub(replacement, text)
    return text


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text)


def polarity(text: str) -> str | None:
    """'yes', 'no', 'unsure' or None (no polarity word at all) for an answer's words."""
    normalised = _normalise(text)
    # "sort of", "up to you", ...: each is a hedge as a whole.
    signals: list[tuple[int, str]] = []
    for phrase in HEDGE_PHRASES:
        for match in re.finditer(r"\b" + re.escape(phrase) + r"\b", normalised):
            signals.append((match.start(), "unsure"))
    tokens = _tokens(normalised)
    # character offsets of tokens, to order phrase signals with token signals
    offsets, cursor = [], 0
    for token in tokens:
        cursor = normalised.index(token, cursor)
        offsets.append(cursor)
        cursor += len(token)
    i = 0
    pending_negation_at: int | None = None
    while i < len(tokens):
        token = tokens[i]
        if token in ANSWER_SCOPE_BREAK:
            if pending_negation_at is not None:
                signals.append((offsets[pending_negation_at], "no"))
            pending_negation_at = None
            i += 1
            continue
        negated = pending_negation_at is not None and i - pending_negation_at <= 3
        if token in NEGATORS:
            # "no" before a non-polarity word is itself a "no" ("no, the bowl"); before
            # an epistemic word it negates it ("no idea").
            nxt = tokens[i + 1] if i + 1 < len(tokens) else None
            if token == "no" and nxt not in EPISTEMIC | COMPLETENESS | INTENSIFIERS:
                if negated:
                    signals.append((offsets[i], "yes"))  # "not no" is rare; treat as double negation
                    pending_negation_at = None
                else:
                    signals.append((offsets[i], "no"))
                i += 1
                continue
            if negated:  # "not never": double negation cancels
                pending_negation_at = None
            else:
                pending_negation_at = i
            i += 1
            continue
        signal = None
        if token in BELIEF:
            # "I think so" carries the polarity of "so"/"not" that follows.
            rest = tokens[i + 1:i + 3]
            if "so" in rest or not rest:
                signal = "no" if negated else "yes"
            elif rest and rest[0] == "not":
                signal = "no"
                i += 1
            if signal:
                signals.append((offsets[i], signal))
                pending_negation_at = None
            i += 1
            continue
        if token in EPISTEMIC and negated:
            signal = "unsure"
        elif token in COMPLETENESS and negated:
            signal = "unsure"
        elif token in INTENSIFIERS and negated:
            # "not really" is no, but in "not really sure" the negation is of "sure": it
            # reaches past the intensifier to a polarity word that follows it
            nxt = tokens[i + 1] if i + 1 < len(tokens) else None
            if nxt in EPISTEMIC | COMPLETENESS | AFFIRM | BELIEF:
                pending_negation_at = i
                i += 1
                continue
            signal = "no"
        elif token in HEDGE:
            signal = "unsure"
        elif token in AFFIRM:
            # "do", "go", "please" affirm in "yes do it", "go ahead", not in "do the bowl"
            if token not in ("do", "go", "please") or _only_function_words_around(tokens, i):
                signal = "no" if negated else "yes"
        elif token in DENY:
            signal = "yes" if negated else "no"
        if signal is not None:
            signals.append((offsets[i], signal))
            pending_negation_at = None
        i += 1
    if pending_negation_at is not None:
        signals.append((offsets[pending_negation_at], "no"))
    if not signals:
        return None
    signals.sort()
    kinds = {kind for _, kind in signals}
    if "unsure" in kinds:
        return "unsure"
    return signals[-1][1]  # people self-correct: the last word stands


def _only_function_words_around(tokens: list[str], i: int) -> bool:
    """'do', 'go', 'please' affirm only in 'yes do it', 'go ahead', 'please': not before content."""
    others = [t for j, t in enumerate(tokens) if j != i and t not in ANSWER_SCOPE_BREAK]
    return all(t in FUNCTION_WORDS or t in AFFIRM for t in others)


def content_words(text: str) -> list[str]:
    """Words that are neither polarity nor function words: what a correction names."""
    words = []
    for token in _tokens(_normalise(text)):
        if token in ANSWER_SCOPE_BREAK or token in FUNCTION_WORDS or token in NEGATORS:
            continue
        if token in AFFIRM | DENY | HEDGE | EPISTEMIC | INTENSIFIERS | COMPLETENESS | BELIEF:
            continue
        if re.fullmatch(r"[0-9.]+", token):
            continue
        words.append(token)
    return words


def correction_text(text: str) -> str:
    """The part of an answer that names what was meant, without what was negated.

    "not the cup, the plate" -> "the plate"; "no, the bowl" -> "the bowl";
    "the plate, not the cup" -> "the plate"; "no, not the cup" -> "".
    """
    normalised = _normalise(text)
    clauses = re.split(r"[,;.!?]|\bbut\b|\brather\b|\binstead\b|\bi meant\b|\bi mean\b", normalised)
    kept = []
    for clause in clauses:
        words = _tokens(clause)
        if not words:
            continue
        if any(w in ("not", "never", "n't") for w in words):
            continue  # the negated part names what was wrong
        if words[0] == "no" and len(words) > 1 and words[1] not in EPISTEMIC:
            words = words[1:]  # "no the bowl" without a comma
        if content_words(" ".join(words)):
            kept.append(" ".join(words))
    return " ".join(kept).strip()


def rejected_text(text: str) -> str:
    """The negated content of an answer: "not the cup, the plate" -> "the cup"."""
    normalised = _normalise(text)
    rejected = []
    for clause in re.split(r"[,;.!?]|\bbut\b|\brather\b|\binstead\b", normalised):
        words = _tokens(clause)
        for k, w in enumerate(words):
            if w in ("not", "never", "n't"):
                tail = " ".join(words[k + 1:])
                if content_words(tail):
                    rejected.append(tail)
                break
    return " ".join(rejected)


# --------------------------------------------------------------------------- Answer


def _make(kind: str, text: str, value: float | None = None) -> Answer:
    return Answer(kind=kind, value=value, text=text)


def _question_attr(question, name, default=None):
    return getattr(question, name, default) if question is not None else default


def _proposed_value(question) -> float | None:
    proposed = _question_attr(question, "proposed")
    lifted = _question_attr(question, "lifted_type")
    if proposed is None or lifted is None:
        return None
    try:
        return proposed.value(lifted)
    except Exception as exc:  # a question without a readable proposal: no value to resolve against
        record(log, "the proposed value", exc, logging.DEBUG)
        return None


def _quantity_value(quantity: Quantity, question) -> float | None:
    """SI value of an answer's quantity; relative ones resolve against the question's value."""
    if quantity.relative is None:
        return quantity.value
    return quantity.relative.resolve(_proposed_value(question))


# "why", "why?", "why do you ask", "why is that", "how come": a question about the question
# (only a short text: "why did you tilt it" is an explanation)
_WHY = re.compile(r"\s*(?:but\s+|and\s+)?(?:why(?:\s+(?:do|did|would)\s+you\s+(?:ask|want\s+to\s+know)(?:\s+(?:that|this))?"
                  r"|\s+(?:is|was)\s+(?:that|this)|\s+(?:that|this)(?:\s+question)?|\s+not)?|how\s+come|what\s+for)"
                  r"\s*[?!.]*\s*", re.I)

# Asking what the question means ("what do you mean by offset?", "what does that mean",
# "I don't understand"): no yes and no no. Read as an answer, its words were a correction
# (a "no" to the proposal, and "offset" its new evidence: the phone's place on the pad was
# dropped for the arm's).
_MEANING = re.compile(r"\s*(?:sorry,?\s+|but\s+|and\s+)?(?:what\s+(?:do|did)\s+you\s+mean\b[^.?!,;]*"
                      r"|what\s+(?:does|do|did)\b.*\bmean\s*[?!.]*"
                      r"|what(?:'s|\s+is)\s+(?:the\s+|an?\s+)?(?:meaning|point)\b[^.?!,;]*"
                      r"|i\s+(?:do\s*n[o']?t|dont)\s+(?:understand|get|follow)(?:\s+(?:it|that|this|you|the\s+question"
                      r"|what\s+you\s+mean))?\s*[?!.]*"
                      r"|(?:huh|what|pardon|come\s+again|sorry)\s*[?!.]*)\s*", re.I)


def asks_why(text: str) -> bool:
    """Is ``text`` a question about the question ("why?", "why do you ask", "what do you
    mean by offset?")? The question stays, and why it is asked is said."""
    return bool(_WHY.fullmatch(text or "") or _MEANING.fullmatch(text or ""))


def parse_answer(text: str, question: Question | None = None) -> Answer:
    """Read ``text`` as the answer to ``question`` (an engine Question, or None for yes/no).

    Returns an engine ``Answer``; raises :class:`AnswerError` with a message for the user
    when the text is neither an answer of the question's kind nor "not sure".
    """
    raw = (text or "").strip()
    kind = _question_attr(question, "kind", "yes_no")
    lifted = _question_attr(question, "lifted_type")
    if not raw:
        raise AnswerError("I didn't get an answer. Please say yes, no or not sure.")
    if len(raw) > MAX_ANSWER_CHARS:
        raise AnswerError(f"That answer is too long for me ({len(raw):,} characters); please "
                          "answer in a few words: yes, no, not sure, or what you meant.")

    if asks_why(raw):  # a question about the question: not an answer, the question stays
        return Answer("why", text=raw)
    if kind == "choice":
        return _choice_answer(raw, question)

    if kind == "value":
        change = _value_change(raw, question)
        if change is not None:
            return _from_change(change, raw)
        said = polarity(raw)
        step = degree_only(raw)
        if step is not None or said == "unsure" or said == "no" and not content_words(raw):
            # "not sure", "just a little": the robot chooses, from the failed run, and says so
            chosen = unsure_value(question, step or PLAIN_STEP, raw)
            return chosen if chosen is not None else _make("unsure", raw)
        if said == "yes" and _proposed_value(question) is not None:
            return _make("value", raw, _proposed_value(question))
        other = [q for q in find_quantities(raw) if q.lifted_type != lifted]
        if other:
            raise AnswerError(
                f"That sounds like {other[0].lifted_type}, but I asked for {quantity_noun(lifted)}: "
                f"say it like {spoken_example(lifted)}, or 'not sure'.")
        raise AnswerError(
            f"I need {quantity_noun(lifted)}: say it like {spoken_example(lifted)}, or 'not sure'.")

    # yes/no question. A bare 1 or 0 is the answer as a truth value, the first button
    # (Yes) or false, never a value in the shown unit: nobody asks a speed of 1 cm/s by
    # typing "1" at "Should the arm move more slowly?" (a unit makes it a value: "1 cm/s").
    truth = BARE_TRUTH.fullmatch(raw)
    if truth:
        return _make("yes" if truth.group(1) == "1" else "no", raw)
    parts = _question_attr(question, "parts", ()) or ()
    if parts:
        whole = _whole_answer(raw, parts)
        if whole is not None:
            return whole
    # A value for the proposal's own lifted parameter ("20 degrees",
    # "yes, but 40 cm", "a bit farther", "30 cm is enough") confirms it with that value;
    # the dialogue turns it into a correction when it also names something else.
    said = polarity(raw)
    if lifted and said != "unsure":
        change = _value_change(raw, question)
        if change is not None and not (said == "no" and other_content(raw)):
            return _from_change(change, raw)
    content = correction_text(raw)
    if content and said in ("no", None):
        # the raw words: correction_text()/rejected_text() split them for the dialogue
        return _make("correction", raw)
    if said in ("yes", "no", "unsure"):
        return _make(said, raw)
    raise AnswerError(
        f"I didn't catch a yes or a no in \"{quoted(raw)}\". Please answer yes, no or not sure, "
        "or say what you meant, like \"no, the bowl\".")


BARE_TRUTH = re.compile(r"\s*([01])\s*[.!]?\s*")

_ONLY = re.compile(r"\b(?:only|just)\b")


def _whole_answer(raw: str, parts) -> Answer | None:
    """An answer to a whole reading (``Question.parts``: "So: keep the cup upright, and
    keep the arm 30 cm from Alex's head. Both right?") that says more than yes or no: which
    parts are meant, by their place ("no, not the second", "only the first one"), or a
    value for the part of its kind ("yes, but 40 cm": both, that one with 40 cm; "20
    degrees and 40 cm"). None: read it as any yes/no answer (a plain no says one at least
    is wrong, not which)."""
    said = polarity(raw)
    if said == "unsure":
        return None
    places = raw  # a place word inside a quantity is none ("20 cm a second", "a third of a metre")
    for q in find_quantities(raw):
        places = places[:q.span[0]] + " " * (q.span[1] - q.span[0]) + places[q.span[1]:]
    if any(w in _PART_PLACES for w in _tokens(_normalise(places))):
        rejected = {_PART_PLACES[w] for w in _tokens(_normalise(rejected_text(places))) if w in _PART_PLACES}
        kept = {_PART_PLACES[w] for w in _tokens(_normalise(correction_text(places))) if w in _PART_PLACES}
        if (rejected or kept) and max(rejected | kept) < len(parts) and not rejected & kept:
            if kept and not rejected and said == "yes" and not _ONLY.search(_normalise(raw)):
                others = ""  # "yes, the first": the others are not said
            else:
                others = "no" if kept else "yes"  # "only the first" / "no, not the second": the rest stand
            verdicts = tuple("no" if i in rejected else "yes" if i in kept else others for i in range(len(parts)))
            if all(v == "yes" for v in verdicts):
                return _make("yes", raw)
            return Answer("no", text=raw, verdicts=verdicts)
        raise AnswerError(f"I asked about {len(parts)} fixes at once; say which you mean, like \"no, not the "
                          "second\", or say no and I will ask them one at a time.")
    changes = {i: change for i, part in enumerate(parts) if _question_attr(part, "lifted_type")
               and (change := _value_change(raw, part)) is not None}
    if not changes or said == "no" and other_content(raw):
        return None
    kinds = [_question_attr(parts[i], "lifted_type") for i in changes]
    if len(set(kinds)) < len(kinds):
        raise AnswerError(f"\"{quoted(raw)}\" could be for either fix. Say no, and I will ask them one at a time.")
    answers = {i: _from_change(change, raw) for i, change in changes.items()}
    first = answers[min(answers)]
    return Answer("value", first.value, raw, note=" ".join(a.note for a in answers.values() if a.note),
                  part_values=tuple(answers[i].value if i in answers else None for i in range(len(parts))))


_ORDINALS = {"one": 1, "first": 1, "1st": 1, "two": 2, "second": 2, "2nd": 2, "three": 3, "third": 3, "3rd": 3,
             "four": 4, "fourth": 4, "4th": 4, "five": 5, "fifth": 5, "5th": 5}
_ELSE = re.compile(r"\b(?:something else|anything else|none|neither|nothing|other|another thing|none of (?:them|those|these))\b")
# the parts of a whole reading by their place ("not the second", "only the first one"): the
# ordinals, not the numbers ("one of them is wrong" names no part)
_PART_PLACES = {w: n - 1 for w, n in _ORDINALS.items() if w not in ("one", "two", "three", "four", "five")} \
    | {"former": 0, "latter": 1}


def _choice_answer(raw: str, question) -> Answer:
    """A CHOICE answer: the option's number ("2", "the second one"), its key letter ("b"),
    "something else" (the last option, which names no constraint), or words of one
    option ("the tilt"), the option whose words it shares most of."""
    options = list(_question_attr(question, "options", ()) or ())
    n = len(options)
    said = polarity(raw)
    lowered = expand_contractions(raw.lower()).strip(" .!?")
    if said == "unsure":
        return _make("unsure", raw)
    m = re.fullmatch(r"(?:option |number |no\.? ?|#)?(\d+)[.)]?", lowered)
    if m is None and re.fullmatch(r"[a-z][.)]?", lowered) and n <= 26:
        index = ord(lowered[0]) - ord("a")
        if index < n:
            return Answer.of_choice(index, raw)
    tokens = re.findall(r"[a-z0-9]+", lowered)
    number = int(m.group(1)) if m else next((_ORDINALS[t] for t in tokens if t in _ORDINALS), None)
    if number is None and len(tokens) <= 3:
        number = next((int(t) for t in tokens if t.isdigit()), None)
    if number is not None:
        if 1 <= number <= n:
            return Answer.of_choice(number - 1, raw)
        raise AnswerError(f"There are {n} options; say a number from 1 to {n}, or what you noticed.")
    if _ELSE.search(lowered) or said == "no" and not content_words(raw):
        other = next((i for i, (_, c) in enumerate(options) if c is None), None)
        if other is not None:
            return Answer.of_choice(other, raw)
    said_words = set(content_words(raw))
    overlap = [len(said_words & set(content_words(text))) for text, _ in options]
    best = max(overlap, default=0)
    if best > 0 and overlap.count(best) == 1:
        return Answer.of_choice(overlap.index(best), raw)
    raise AnswerError(f"I didn't catch which one in \"{quoted(raw)}\". Say a number from 1 to {n}, "
                      "or 'something else'.")


def _value_change(raw: str, question) -> ValueChange | None:
    lifted = _question_attr(question, "lifted_type")
    if not lifted:
        return None
    current = _proposed_value(question)
    if current is None:
        current = _question_attr(question, "suggested")
    return read_value_change(raw, lifted, current=current, measured=_question_attr(question, "measured"),
                             bound=_question_attr(question, "bound"))


def _from_change(change: ValueChange, raw: str) -> Answer:
    note = ""
    if change.relative:
        note = f"I will use {change.describe()}; say another value to change it."
    return Answer("value", change.value, raw, note=note)


def unsure_value(question, step: float = PLAIN_STEP, text: str = "not sure") -> Answer | None:
    """The value a person who leaves it to the robot gets ("not sure", "just a little").

    A plain "not sure" ("no idea, you decide"): the middle of the limits people plausibly
    ask for past the failed run's measurement, on the side the constraint asks (the prior's
    range, ``THRESHOLD_RANGE``: a larger minimum or a smaller maximum), its geometric middle
    as the prior is log-uniform, so as likely too mild as too strict for the person. The
    range's edge, taken before, is the mildest limit and too mild for everyone who wants
    more: a tin carried at 1.3 m/s got 50 cm/s for "no idea, you decide" where 30 cm/s was
    meant (dev8's varnish_bench), and the next round went on it. It is the same middle a
    plain "farther" takes past a limit in force (``session.repair``), and a pick the planner
    cannot do gives way to the nearest value it can, unasked (``Answer.chosen``). A degree
    ("just a little", "a lot") moves the measurement ``step`` times toward what the
    constraint asks. Without a measurement, the middle of the whole range. The answer's
    ``note`` says which."""
    lifted = _question_attr(question, "lifted_type")
    if not lifted or lifted not in THRESHOLD_RANGE:
        return None
    measured, bound = _question_attr(question, "measured"), _question_attr(question, "bound")
    unit = SI_UNITS[lifted]
    low, high = THRESHOLD_RANGE[lifted]
    chosen = default_value(lifted, measured, bound, step, text)
    if chosen is not None:
        seen = format_quantity(unit, measured)
        past = (max(measured, low), high) if bound == "min" else (low, min(measured, high))
        if step == PLAIN_STEP and past[0] < past[1]:
            value = display_round(lifted, math.sqrt(past[0] * past[1]))
            side = "above" if bound == "min" else "below"
            note = (f"I will use {format_quantity(unit, value)}, the middle of the limits people usually ask "
                    f"for {side} the {seen} the failed run measured; say another value to change it.")
            return Answer("value", value, text, note=note, chosen=True)
        way = "more" if bound == "min" else "less"
        note = (f"I will use {format_quantity(unit, chosen.value)}, {'a little ' if step < PLAIN_STEP else ''}"
                f"{way} than the {seen} the failed run measured; say another value to change it.")
        return Answer("value", chosen.value, text, note=note, chosen=step == PLAIN_STEP)
    middle = display_round(lifted, math.sqrt(low * high))
    note = (f"I will use {format_quantity(unit, middle)}, a middle value for {quantity_noun(lifted)} limit; "
            "say another value to change it.")
    return Answer("value", middle, text, note=note, chosen=step == PLAIN_STEP)


_VALUE_FILLERS = frozenset("""enough plenty fine good ok okay sufficient suffice suffices will do works work
then instead use say let lets put set change changed just make keep stay be go try it that this actually
is be would fine great perfect alright right sure""".split())


def other_content(raw: str) -> bool:
    """Words beyond a value and its comparatives: "no, the bowl, 40 cm" has some."""
    rest = raw
    for q in find_quantities(raw, default_unit="cm"):
        rest = rest[:q.span[0]] + " " * (q.span[1] - q.span[0]) + rest[q.span[1]:]
    vocabulary = value_words()
    return any(w not in vocabulary and w not in _VALUE_FILLERS and not re.fullmatch(r"\d+", w)
               for w in content_words(correction_text(rest)))


def correction_text_without_quantities(raw: str, quantity: Quantity) -> str:
    """Content left once the quantity is taken out: "no, 40 cm" has none, "no, the bowl, 40 cm" has."""
    start, end = quantity.span
    rest = raw[:start] + " " + raw[end:]
    # unit words and comparatives are part of the value, not a correction
    words = [w for w in content_words(correction_text(rest)) if not find_quantities(w) and
             w not in ("farther", "further", "closer", "nearer", "slower", "faster", "away",
                       "more", "less", "slowly", "quickly", "bit", "little", "lot", "make", "it")]
    return " ".join(words)


def quantity_noun(lifted_type: str | None) -> str:
    return {"distance": "a distance", "angle": "an angle", "speed": "a speed"}.get(lifted_type or "", "a value")


__all__ = ["AnswerError", "parse_answer", "unsure_value", "polarity", "content_words", "correction_text",
           "rejected_text"]
