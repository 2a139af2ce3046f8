"""What one text says about the domain (explanation, clause or correction): element
mentions with pronoun and possessive discounts, the predicate's own words, and the
quantities in it."""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Callable, Sequence
from functools import lru_cache
from dataclasses import dataclass, field, replace

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.feedback import ElementScores, FeedbackScorer
from parsec_tui.core.grounding import FAMILY_BOUND
from parsec_tui.core.methods.eig.clauses import MODALS, OPENERS, is_request, pos_uses
from parsec_tui.core.quantities import Quantity, bound_after_length, find_quantities
from parsec_tui.core.state import DialogueState
from parsec_tui.core.units import lifted_type_of
from parsec_tui.core.wordnet_store import is_under
from parsec_tui.core.text import (CIRCUMSTANCE, CIRCUMSTANCE_END, CLAUSE_PUNCTUATION, CLAUSE_WORDS, TIME_SUBORDINATORS, DETERMINERS,
                                  EXPLAINED_CLAUSE_BREAK, OBJECT_PRONOUNS, PERSONAL_PRONOUNS, POSSESSIVES,
                                  QUANTITY_CLAUSE_BREAK, STOP_WORDS, expand_contractions, words)

PRONOUN_WEIGHT, MODIFIER_WEIGHT = 0.8, 0.3  # a pronoun is a weaker mention; "my coffee" a modifier


@dataclass
class Evidence:
    """What one text says about the domain: element mentions, predicate mentions, quantities."""

    text: str
    values: dict[str, float]  # element -> mention probability (after pronoun discounts)
    positions: dict[str, int]  # element -> token index of its evidence word
    function_scores: list[tuple[float, int | None]]  # per domain function variant
    quantities: list[Quantity]
    unknown: tuple[str, ...] = ()
    # function variants whose relation word the text negates ("don't carry it over the
    # laptop") and that have no quantity to bound: what went wrong, not the fix
    negated: frozenset[int] = frozenset()
    # indices into ``quantities`` of the ones that tell what the failed run did ("it was up
    # around half a metre"): a mention of their quantity, not the limit (``described_quantities``)
    described: frozenset[int] = frozenset()
    # token positions of relation words said of a ground of a kind their relation does not
    # relate ("swung the arm right into Sam": ``above`` relates objects): no mention of the
    # relation, but the two things were placed against each other
    placed: frozenset[int] = frozenset()
    # token position of a relation's or a distance's word -> the things named as its ground
    # right after it ("beside the plate", "away from Sam"): the word names its relation to
    # those (``relation_grounds``)
    grounds: dict[int, frozenset[str]] = field(default_factory=dict)
    # per function variant, every (token position, v) of a word that names it (its best is in
    # ``function_scores``): a relation said twice may be said with two grounds
    function_hits: list[tuple[tuple[int, float], ...]] = field(default_factory=list)
    # function variant -> (its score, position) where a report's relation word was read as no
    # request ("the tea went all over the table": ``reports``): what a later round's test of a
    # report (``eig._told_of_the_fix``) weighs, and nothing else
    reported: dict[int, tuple[float, int]] = field(default_factory=dict)
    # function variant in ``negated`` -> the mention probability of the strongest word that
    # negated it (missing: 1): a faint mention said under a negation ("not the empty air":
    # "air" is a faint word of ``above``) turns the relation round only as faintly
    negated_weight: dict[int, float] = field(default_factory=dict)
    # indices into ``quantities`` of the distances said from the place the action marks
    # ("about 30cm from where you let go", "30 cm further back than where you poured":
    # ``action_place_quantities``): how far the action's place was from where it should
    # have been, told (they are in ``described`` too); a mention of the relations the domain
    # holds during the action, not of a distance between two things
    at_action: frozenset[int] = frozenset()

    def named_negated(self) -> frozenset[int]:
        """The negated relations said by a word that names them outright (as a predicate's
        word is said when its score reaches 0.99): a faint word under a negation names none."""
        return frozenset(i for i in self.negated if self.negated_weight.get(i, 1.0) >= 0.99)

    def limits(self) -> list[Quantity]:
        """The quantities that may be the limit asked for (not those that describe the failure)."""
        return [q for i, q in enumerate(self.quantities) if i not in self.described]


def clause_spans(text: str) -> list[tuple[int, int]]:
    """The character spans of ``text``'s clauses (``EXPLAINED_CLAUSE_BREAK``), those with words."""
    spans, at = [], 0
    for m in list(EXPLAINED_CLAUSE_BREAK.finditer(text)) + [None]:
        end = m.start() if m is not None else len(text)
        if words(text[at:end]):
            spans.append((at, end))
        at = m.end() if m is not None else at
    return spans


def explained_by(state: DialogueState, text: str, in_force: Sequence[Constraint],
                 learned: dict[str, dict[str, float]] | None = None,
                 scores: ElementScores | None = None,
                 told: Callable[[str, Evidence], bool] | None = None) -> Evidence:
    """The evidence of ``text`` (``evidence_from(state, text, scores, learned)``) heard again
    once a fix is in force: a person explains
    again because something still goes wrong, and the words that named a constraint in force
    are explained by it, so they speak for no other leaf. Which words those are is read per
    clause (``EXPLAINED_CLAUSE_BREAK``):

    * a clause that names a constraint in force (its thing, its predicate or a quantity of
      its kind) and nothing else (no other thing, predicate or kind of quantity) is explained
      by it, all but its pronouns (they named none of the fix, and the next clause may share
      them: "you tipped the mug and came way too close to Alex's face": you came); when every
      clause is, the text says nothing more, its pronouns included (no clause is left to
      share them: "keep your arm away from Sam, you almost knocked into him" with the arm
      kept from Sam; "you" would still speak for the arm);
    * in a clause that names the whole pairing of one (every thing it relates, and its
      predicate or kind of quantity: "hand the tea over without tipping it") beside other
      words, the words of that pairing are explained, the others kept;
    * a clause that ``told`` says tells of the fault repaired (a report of what went wrong
      that the plan in force no longer does: ``eig._told_of_the_fix``) is heard as one a
      fix in force explains;
    * every other clause keeps all its words, those of the fix's kind too: "now keep 10 cm
      from the vase" with a distance from the laptop in force names another distance, and
      "keep the cup away from Alex" with the cup's tilt fixed is about the cup again.

    Each clause's evidence is read once, from its plain form (the tokens and character
    spans the masking below works on); the whole text's once, as it is heard."""
    if not in_force:
        return evidence_from(state, text, scores, learned)
    domain = state.domain
    spans = clause_spans(text)
    heard, changed, kept = [], False, 0
    at = 0
    for a, b in spans:
        heard.append(text[at:a])
        at = b
        clause = text[a:b]
        plain = expand_contractions(clause)  # the tokens evidence_from reads, in place
        pev = evidence_from(state, plain, None, learned)
        if any(_explains(domain, c, pev) for c in in_force) or (told is not None and told(plain, pev)):
            heard.append(re.sub(r"[^\W\d_]+(?:'[^\W\d_]+)?|\S", lambda m: m.group(0) if m.group(0).lower()
                                in PERSONAL_PRONOUNS else " " * len(m.group(0)), clause))
            changed = True
            continue
        kept += 1
        pairing = next((w for c in in_force if (w := _pairing_words(domain, c, pev)) is not None), None)
        if pairing is None:
            heard.append(clause)
            continue
        tokens, quantities = pairing
        chars = list(plain)
        for i, m in enumerate(re.finditer(r"[a-z]+", plain)):
            if i in tokens:
                chars[m.start():m.end()] = " " * (m.end() - m.start())
        for q in quantities:
            chars[q.span[0]:q.span[1]] = " " * (q.span[1] - q.span[0])
        lead, trail = clause[:len(clause) - len(clause.lstrip())], clause[len(clause.rstrip()):]
        heard.append(lead + "".join(chars) + trail)
        changed = True
    heard.append(text[at:])
    if not changed:
        return evidence_from(state, text, scores, learned)
    heard_text = "".join(heard)
    if not kept or not words(heard_text):
        # every clause named a fix in force: the text says nothing more (the pronouns an
        # explained clause keeps are for a clause after it that says more; none does)
        return Evidence(text, {}, {}, [(0.0, None)] * len(domain.functions), [])
    return replace(evidence_from(state, heard_text, None, learned), text=text)


def _own_things(domain, constraint: Constraint) -> list[set[str]]:
    """Per thing ``constraint`` relates: the thing, its parts and its whole."""
    return [domain.related_things({a}) for a, t in zip(constraint.args, constraint.function.params)
            if not domain.types[t].lifted]


def _pairing_words(domain, constraint: Constraint, ev: Evidence):
    """(token positions, quantities) that name ``constraint``'s whole pairing in the text of
    ``ev``: a word for every thing it relates and one for its predicate or its kind of
    quantity; None when the text does not name all of it."""
    own_lifted = set(constraint.lifted_types(domain))
    tokens: set[int] = set()
    for own in _own_things(domain, constraint):
        named = [e for e in own if ev.values.get(e, 0.0) >= 0.99 and e in ev.positions]
        if not named:
            return None
        tokens |= {ev.positions[e] for e in named}
    said = {where for fn, (v, where) in zip(domain.functions, ev.function_scores)
            if fn.name == constraint.function.name and v > CIRCUMSTANCE_MENTION and where is not None}
    said |= {ev.positions[e] for e in own_lifted if ev.values.get(e, 0.0) > CIRCUMSTANCE_MENTION
             and e in ev.positions}
    quantities = [q for q in ev.quantities if q.lifted_type in own_lifted]
    if not said and not quantities:
        return None
    return tokens | said, quantities


def _explains(domain, constraint: Constraint, ev: Evidence) -> bool:
    """Does the clause with evidence ``ev`` name ``constraint`` and nothing else (see
    ``explained_by``)? A thing is named by a word for it (an exact mention: "you" is the
    robot every motion is done by, a pronoun names nothing new); the constraint's own
    things are its arguments, their parts and wholes, and the kinds they are (a person, the
    robot). A predicate or a kind of quantity is named by a mention that speaks for it (v
    above ``CIRCUMSTANCE_MENTION``, where the mention ratio passes 1), and one word names one
    thing: another predicate said only by the word that names the constraint's ("keep it
    level": upright, and below by the same word; "20 degrees": the angle, and below by
    "degrees") is not named besides it."""
    own = {a for a, t in zip(constraint.args, constraint.function.params) if not domain.types[t].lifted}
    # twice: a part's whole's other parts count too (the hands' Alex's head)
    own = domain.related_things(domain.related_things(own))
    own |= {t for t in constraint.function.params if not domain.types[t].lifted}
    own_lifted = set(constraint.lifted_types(domain))
    things, lifted = set(), {q.lifted_type for q in ev.quantities}
    for e, v in ev.values.items():
        kind = domain.types[domain.values[e].type] if e in domain.values else domain.types.get(e)
        if kind is None:
            continue
        if kind.lifted and v > CIRCUMSTANCE_MENTION:
            lifted.add(e)
        elif not kind.lifted and v >= 0.99:
            things.add(e)
    name = constraint.function.name
    said_at = {where for fn, (v, where) in zip(domain.functions, ev.function_scores)
               if fn.name == name and v > CIRCUMSTANCE_MENTION}
    # the words that name it: its predicate's, its kind of quantity's ("degrees", "20 cm")
    its_words = said_at | {ev.positions[e] for e in lifted & own_lifted if e in ev.positions}
    for q in ev.quantities:
        if q.lifted_type in own_lifted:
            its_words |= set(range(len(words(ev.text[:q.span[0]])), len(words(ev.text[:q.span[1]]))))
    others = {fn.name for fn, (v, where) in zip(domain.functions, ev.function_scores)
              if fn.name != name and v > CIRCUMSTANCE_MENTION and where not in its_words}
    negated = {domain.functions[i].name for i in ev.negated if ev.negated_weight.get(i, 1.0) > CIRCUMSTANCE_MENTION}
    names_it = bool(things & own) or bool(said_at) or bool(lifted & own_lifted) or name in negated
    return names_it and things <= own and not others and not (negated - {name}) and lifted <= own_lifted


def _function_scores(state: DialogueState, tokens: Sequence[str], things_at: frozenset[int] = frozenset(),
                     measures_end: frozenset[int] = frozenset(), complaint: frozenset[int] = frozenset(),
                     circumstance: frozenset[int] = frozenset(), kinds_at: dict[int, frozenset[str]] | None = None,
                     bounds_at: dict[int, str] | None = None, asking: frozenset[int] | None = None,
                     bound_words: frozenset[int] = frozenset(), reports: frozenset[int] = frozenset(),
                     attributive: frozenset[int] = frozenset()
                     ) -> tuple[list[tuple[float, int | None]], frozenset[int], frozenset[int],
                                list[tuple[tuple[int, float], ...]], dict[int, tuple[float, int]],
                                dict[int, float]]:
    """v for each function variant from its own exact/similar words (the domain's
    ``functions[].exact/similar``, meant for methods beyond the paper), and the variants
    whose words all stand under a negation. ``things_at``: the token positions that name
    a thing (a value or a type of things).

    A relation with no quantity relates its figure to a ground said after its preposition
    ("over the bowl", "above it"); the same preposition with no ground after it is a verb's
    particle ("bring the bottle over", "ease it over"), and names no relation, unless it is
    one that still says where a thing is with its ground understood (``LOCATIVE``: "keep it
    under", "come in from underneath").

    A relation with no quantity (above, below) said under a negation ("don't carry it
    over the laptop", "never above it", "around it rather than over it") names what the
    failed motion did and must not do: the domain has no leaf for "not above", so the
    relation's own leaves are the one thing the person ruled out, and its word is no
    mention of them (the things it relates still are). A predicate with a quantity keeps
    its reading ("don't tilt the cup" still asks for upright(cup)): its leaf is the bound.
    A question asking why the robot did it ("why did you fly the mug over the computer?",
    positions in ``complaint``) objects to it the same way.

    A relation's own word (an exact one) said in a clause that tells what the robot did
    (``reports``: "you carried the mug right above the computer", "the tea went all over the
    table") tells where the failed motion went, and asks for nothing: it names no relation
    (the things it relates still are named).

    A preposition right after a measure ("15 cm above the table", "a few centimetres over
    it"; ``measures_end``: the token positions that follow a quantity or a unit word) is
    the measure's direction, not a relation of its own.

    A word said in a clause that tells when ("when someone is that close to you",
    ``circumstance``) is the situation, not the change asked for: at most a neutral mention.

    A place preposition names the relation its goal form names (``goal_form``: "on" is
    "onto"'s, "in" is "into"'s: "put the bowl on the plate" asks for where "set it onto the
    plate" does) when the ground right after it is a thing of a kind the relation relates
    (``kinds_at``: the types named at each position); "in front of", "on top of" are
    prepositions of their own (``_complex_preposition``); and only in a clause that asks for
    something (``asking``: the token positions of clauses ``clauses.is_request`` reads as
    requests): a report's "on" says where it happened ("the sponge was dripping on the
    phone"), the goal of no placement.

    A relation's preposition names it only with a ground of a kind it relates (``kinds_at``:
    the types named at each position; a person's pronoun is a person): "you almost knocked
    into him", "swung the arm right into Sam" say where the arm went, a person, and name no
    above(objects, objects). The word still places its figure against that ground (the
    third set returned, its positions: ``Evidence.placed``).

    A word that bounds a quantity said right after it (``bounds_at``: its position and the
    bound the quantity reader gave, a negation before it read: "should not come within a
    foot" is at least a foot) is that bound's word: it names no predicate of the other
    bound ("within" is then no word of ``max_distance``). The words that say a quantity's
    bound after it (``bound_words``: "20 cm a second tops", "a foot or more") are that
    bound's and name no predicate ("tops" is no "top" of ``above``).

    A word said as an adjective before a noun that names nothing of the scene (``attributive``:
    "next time", "keep a close eye on it") modifies that noun: it names no relation between
    two things ("next" is "next to" only with its "to")."""
    scorer = state.scorer
    domain = state.domain
    out, negated, placed, all_hits = [], set(), set(), []
    negated_weight: dict[int, float] = {}
    reported: dict[int, tuple[float, int]] = {}
    persons = person_kinds(domain) if kinds_at else frozenset()
    for k, fn in enumerate(domain.functions):
        best, where = 0.0, None
        hits, said = [], []
        relation = not any(domain.types[t].lifted for t in fn.params)
        two_things = sum(not domain.types[t].lifted for t in fn.params) >= 2
        for i, word in enumerate(tokens):
            v = _function_word_score(scorer, fn, word) if i not in bound_words else 0.0
            if v > 0.0 and two_things and i in attributive:
                v = 0.0  # "next time": the adjective of a noun, no relation of two things
            if v == 0.0 and relation and kinds_at and (goal := goal_form(word)) is not None \
                    and (asking is None or i in asking) and not _complex_preposition(tokens, i) \
                    and _ground_kinds(tokens, i, kinds_at, persons) & set(fn.params):
                v = _function_word_score(scorer, fn, goal)
            if v > 0.0 and relation and word in PREPOSITIONS and (
                    i in measures_end or (word not in LOCATIVE and not _ground_follows(tokens, i, things_at))):
                v = 0.0
            if v > 0.0 and relation and word in PREPOSITIONS and kinds_at:
                ground = _ground_kinds(tokens, i, kinds_at, persons)
                if ground and not ground & set(fn.params):
                    v = 0.0
                    placed.add(i)
            if v > 0.0 and not relation and bounds_at and i in bounds_at \
                    and FAMILY_BOUND.get(fn.name, bounds_at[i]) != bounds_at[i]:
                v = 0.0  # the quantity's bound, said the other way round
            if i in circumstance:
                v = min(v, CIRCUMSTANCE_MENTION)
            if v >= 0.99 and relation and i in reports and i not in complaint:
                if v > reported.get(k, (0.0, i))[0]:
                    reported[k] = (v, i)
                v = 0.0  # what the failed motion did, told: no request for it
            if v > 0.0:
                hits.append(i)
                said.append((i, v))
            if v > best:
                best, where = v, i
        if relation and hits and all(negated_at(tokens, i) or i in complaint for i in hits):
            negated.add(k)
            if best < 1.0:
                negated_weight[k] = best
            best, where, said = 0.0, None, []
        out.append((best, where))
        all_hits.append(tuple(said))
    _read_margins(domain, scorer, tokens, out, all_hits, negated)
    return (out, frozenset(negated), frozenset(placed) - {where for _, where in out if where is not None}, all_hits,
            reported, negated_weight)


# WordNet's adverbs of a small margin: "just above the table" (barely.r.01: "by a small
# margin"), "slightly over it", "a little above it" (a_bit.r.01)
MARGIN_SENSES = frozenset({"barely.r.01", "slightly.r.01", "a_bit.r.01"})


def _small_margin(wordnet, tokens: Sequence[str], i: int) -> bool:
    """Is the preposition at ``i`` said with an adverb of a small margin before it ("just
    above", "slightly over", "a little above")?"""
    if wordnet is None:
        return False
    said = [tokens[i - 1]] if i >= 1 else []
    if i >= 2:
        said.append(tokens[i - 2] + "_" + tokens[i - 1])
    try:
        return any(s.name() in MARGIN_SENSES for w in said for s in wordnet.synsets(w, "r"))
    except Exception:  # noqa: BLE001 - no WordNet answer: no margin
        return False


def _read_margins(domain: Domain, scorer, tokens: Sequence[str], out: list, all_hits: list,
                  negated: set[int]) -> None:
    """A relation said with a small margin ("keep it skimming just above the table", "slightly
    over the bowl") says how far too: the figure stays near its ground. So the relation's word
    also names the closeness of the same things, the predicate with the relation's own things
    and one quantity whose bound is a maximum (the kitchen's ``max_distance``), at the
    relation's weight; the relation keeps its own."""
    from parsec_tui.core.grounding import FAMILY_BOUND

    wordnet = scorer.wn if scorer is not None else None
    if wordnet is None:
        return
    for r, fn in enumerate(domain.functions):
        if r in negated or any(domain.types[t].lifted for t in fn.params):
            continue
        margins = [(i, v) for i, v in all_hits[r] if tokens[i] in PREPOSITIONS and _small_margin(wordnet, tokens, i)]
        if not margins:
            continue
        for k, near in enumerate(domain.functions):
            things = [t for t in near.params if not domain.types[t].lifted]
            if FAMILY_BOUND.get(near.name) != "max" or len(things) != len(near.params) - 1 \
                    or things != list(fn.params):
                continue
            for i, v in margins:
                all_hits[k] = tuple(sorted(set(all_hits[k]) | {(i, v)}))
                if v > out[k][0]:
                    out[k] = (v, i)


def vocative_position(text: str) -> int | None:
    """The token position of a single word that opens the sentence calling its listener
    ("Robot, take your time", "Robot you lifted it", "hey robot, ..."): a word followed by
    a comma or by "you"/"your". It names the one spoken to, as "you" does (the domain's
    value whose words include "you"), which every request is made to: no stronger a
    mention of it than "you" is."""
    m = re.match(r"\s*(?:(?:hey|ok|okay|oh|so|now|well|listen)[\s,]+)?([A-Za-z]+)(\s*,|\s+(?=you\b|your\b))",
                 text, re.I)
    if not m:
        return None
    return len(words(text[:m.start(1)]))


# A mention inside a clause that says when the change applies is no evidence either way:
# the mention probability at which r(v) = 1 (θv + (1-θ)(1-v) = φv + (1-φ)(1-v) at v = 1/2).
CIRCUMSTANCE_MENTION = 0.5


def circumstance_positions(text: str) -> frozenset[int]:
    """Token positions of the clauses that say when ("slow down when you hand the bottle to
    Sam", "move slowly while a person is that close"): from after the subordinator to the
    next punctuation or coordinating conjunction. What they name is the situation the
    change is for ("to Sam", "that close"), not the thing or relation to change."""
    out: set[int] = set()
    for m in CIRCUMSTANCE.finditer(text):
        clause = CIRCUMSTANCE_END.split(m.group(0))[0]
        start = len(words(text[:m.start()]))
        out.update(range(start + 1, start + len(words(clause))))
    return frozenset(out)


def _is_thing(domain: Domain, element: str) -> bool:
    """Is ``element`` a thing (a discrete value, or a type of things), not a quantity?"""
    if element in domain.values:
        return not domain.types[domain.values[element].type].lifted
    return element in domain.types and not domain.types[element].lifted


def adjunct_positions(state: DialogueState, text: str, tokens: Sequence[str], verbs: frozenset[int],
                      thing_words: set[str]) -> frozenset[int]:
    """Token positions of a place phrase that says where a one-thing request holds ("you need
    to go a lot slower with an open can of paint near a kid", "keep it upright across the
    bench"): in a clause that asks for a predicate of one thing (a function with one thing
    among its parameters: a top speed, a tilt), by a word not said as a verb ("slower",
    "upright"; "tilt it over the bowl" says the action, its "over the bowl" the place asked
    for), a preposition after that word with a thing after it (its ground, within
    ``GROUND_REACH``) cannot relate that one thing to its ground: the predicate has no
    second thing. It says where, as a when-clause does (``circumstance_positions``): the
    preposition and its phrase up to its ground."""
    scorer = state.scorer
    if scorer is None:
        return frozenset()
    domain = state.domain
    one_thing = [fn for fn in domain.functions if sum(not domain.types[t].lifted for t in fn.params) == 1]
    if not one_thing:
        return frozenset()
    plain = expand_contractions(text)
    ends = [len(words(plain[:b])) for _, b in clause_spans(plain)]
    out: set[int] = set()
    asked_at: int | None = None  # where the clause so far named a one-thing predicate
    clause_end = ends.pop(0) if ends else len(tokens)
    for i, token in enumerate(tokens):
        while i >= clause_end and ends:
            clause_end, asked_at = ends.pop(0), None
        if asked_at is None and i not in verbs and any(
                _function_word_score(scorer, fn, token) >= 0.99 for fn in one_thing):
            asked_at = i
            continue
        if asked_at is None or token not in PREPOSITIONS:
            continue
        for j in range(i + 1, min(clause_end, i + 1 + GROUND_REACH)):
            if tokens[j] in thing_words or tokens[j] in PERSON_PRONOUNS:
                out.update(range(i, j + 1))
                break
            if tokens[j] in PREPOSITIONS or tokens[j] in CLAUSE_WORDS:
                break
    return frozenset(out)


# Prepositions a noun phrase follows when it is a relation's other thing ("away from the child
# standing by the table", "hand it to the person sitting there"): English's closed class.
LOCATOR_AFTER = frozenset({"from", "to", "toward", "towards", "near", "past", "by", "beside", "with", "of"})
LOCATOR_REACH = 4  # "from [the little one] standing", "to [that tall guy] sitting"


def locator_positions(tokens: Sequence[str], wordnet=None) -> frozenset[int]:
    """Token positions of the phrase that says where a relation's other thing is ("stay away
    from the little one standing by the table", "hand it to the man sitting near the
    window"): after a verb's -ing form right after a noun phrase that follows a preposition,
    its own locating phrase (up to GROUND_REACH words after its preposition, not past a
    conjunction). What that names (the table) locates the thing; it is not the constraint,
    so it counts as a clause that says when does (at most a neutral mention). The participle
    itself still describes who is meant ("the person sitting there"). A participle after a verb's object ("keep the cup hovering over the
    bowl", "stop the arm swinging near my face") is that verb's complement and is read as
    usual. Without WordNet nothing is read this way."""
    if wordnet is None:
        return frozenset()
    out: set[int] = set()
    for i, token in enumerate(tokens):
        if not token.endswith("ing") or i < 2 or not _verb_form(wordnet, token):
            continue
        start = next((j for j in range(i - 1, max(-1, i - 2 - LOCATOR_REACH), -1)
                      if tokens[j] in DETERMINERS), None)
        if start is None or start < 1 or tokens[start - 1] not in LOCATOR_AFTER:
            continue
        if i == start + 1 or any(t in STOP_WORDS for t in tokens[start + 1:i]):
            continue  # the noun phrase's own words only ("the little one", "the person")
        # the locating phrase after the participle ("by the table", "next to the window");
        # the participle itself still says who it is ("the person sitting ...": the seated one)
        end = next((k for k in range(i + 1, len(tokens)) if tokens[k] in CLAUSE_WORDS), len(tokens))
        out.update(range(i + 1, min(end, i + 2 + GROUND_REACH)))
    return frozenset(out)


# Who does what: the subject pronouns a verb follows ("you hand it", "we face it"), and
# "to" of an infinitive ("to hand it over").
SUBJECTS = frozenset({"i", "you", "we", "they", "he", "she", "to"})


def verb_positions(tokens: Sequence[str], text: str, wordnet=None) -> frozenset[int]:
    """Token positions of words said as verbs where the word may also name a thing ("Hand
    the tea over", "while you hand it to me", "face it toward me"): English puts a verb
    before its object (a determiner or an object pronoun next), opening an imperative
    clause or after its subject pronoun, "to" or a modal. Read when WordNet has a verb
    sense of the word; without WordNet nothing is read this way."""
    if wordnet is None:
        return frozenset()
    plain = expand_contractions(text)
    spans = [m.span() for m in re.finditer(r"[a-z]+", plain)]
    out = set()
    for i, token in enumerate(tokens[:-1]):
        if tokens[i + 1] not in DETERMINERS and tokens[i + 1] not in OBJECT_PRONOUNS:
            continue
        opens = i == 0 or tokens[i - 1] in CLAUSE_WORDS or any(
            c in CLAUSE_PUNCTUATION for c in plain[spans[i - 1][1]:spans[i][0]])
        if not (opens or tokens[i - 1] in SUBJECTS or tokens[i - 1] in MODALS):
            continue
        if _has_verb_sense(wordnet, token):
            out.add(i)
    return frozenset(out)


@lru_cache(maxsize=4096)
def _has_verb_sense(wordnet, token: str) -> bool:
    try:
        base = wordnet.morphy(token, "v")
        return base is not None and bool(wordnet.synsets(base, "v"))
    except Exception:  # noqa: BLE001 - no WordNet answer: not a verb
        return False


@lru_cache(maxsize=4096)
def _verb_form(wordnet, token: str) -> bool:
    try:
        base = wordnet.morphy(token, "v")
    except Exception:  # noqa: BLE001 - no WordNet answer: not a verb form
        return False
    return base is not None and base != token


def report_positions(text: str, wordnet=None) -> frozenset[int]:
    """Token positions inside a clause that tells what the robot did ("you carried the mug
    right above the computer", "the tea went all over the table", "the cup went above that
    shelf"): a clause that asks for nothing (``clauses.is_request``) and tells of the past
    (``tells_the_past``), read as ``described_quantities`` reads a quantity's clause. A
    relation said there is what the failed motion did, objected to as a why-question's is
    (``complaint_positions``); from a negation or a contrast on ("it did not stay over the
    bowl", "... instead of under it") the clause tells what the motion lacked, so nothing
    there counts. Without WordNet nothing is read this way."""
    if wordnet is None:
        return frozenset()
    out: set[int] = set()
    at = 0
    for m in list(QUANTITY_CLAUSE_BREAK.finditer(text)) + [None]:
        end = m.start() if m is not None else len(text)
        clause = text[at:end]
        start = len(words(text[:at]))
        at = m.end() if m is not None else at
        tokens = words(clause)
        if not tokens or not _tells_what_was_done(clause, wordnet):
            continue
        for i, token in enumerate(tokens):
            if token in NEGATORS or token in CLAUSE_WORDS or token in ("than", "of") and i and tokens[i - 1] in (
                    "rather", "instead"):
                break
            out.add(start + i)
    return frozenset(out)


def complaint_positions(text: str) -> frozenset[int]:
    """Token positions inside a question that asks why the robot did something ("why did
    you carry it over the laptop?", "why go up and over the shelf?"), from "why" to the
    question mark: the person objects to what it did. A negation inside ("why didn't you
    keep it over the bowl?") asks for what it did not do, so from there on nothing counts."""
    out: set[int] = set()
    for m in re.finditer(r"[^.!?;]*\?", text):
        start = len(words(text[:m.start()]))
        question = words(m.group(0))
        if "why" not in question[:3]:
            continue
        for i in range(question.index("why") + 1, len(question)):
            if question[i] in NEGATORS:
                break
            out.add(start + i)
    return frozenset(out)


# A negation reaches a few words forward ("do not carry the coffee over"), not past a
# conjunction that starts another clause ("don't rush, and keep it over the bowl").
NEGATION_REACH = 5
CONTRAST = (("rather", "than"), ("instead", "of"))  # "around it rather than over it"
# "no" is left out: "no, keep it over the bowl" answers a question, it negates nothing
# ("not"/"never"; the tokenizer reads "don't" as "do not"). "without" is left out too:
# "carry it without passing over the laptop" forbids, "it poured without being over the
# bowl" reports what the failed motion lacked.
NEGATORS = frozenset({"not", "never"})
# A negation after a form of be, have or do reports what the failed motion did not do
# ("the glass was not above the container", "it didn't stay over the bowl"), as does
# "never" after its subject ("it never got over the bowl"): there the fix is the relation
# itself. A negation that forbids is imperative or modal ("do not carry it over", "should
# never be above", "never move drinks above", "... and not onto the table").
REPORTING = frozenset({"was", "were", "is", "are", "am", "did", "does", "had", "has", "have"})
PROHIBITING = frozenset({"do", "should", "must", "shall", "can", "could", "would", "will", "please", "to", "you"})


GROUND_REACH = 4  # "over [Alex's laptop]", "above [the open laptop]"
# Prepositions that, said with no ground, still name where something is, the ground left
# understood ("keep it under", "come in from underneath", "from above"); "over", "across",
# "in" and the like are then a verb's particle instead ("bring it over", "hand it over").
LOCATIVE = frozenset({"above", "below", "under", "beneath", "underneath"})
GROUND_PRONOUNS = frozenset({"it", "them", "him", "her", "me", "us", "this", "these", "those"})
# English's spatial prepositions (a closed class): only these take a ground after them;
# an adjective ("keep it low", "lower") names its relation with the ground unsaid.
PREPOSITIONS = frozenset({"above", "over", "under", "below", "beneath", "underneath", "into", "onto", "on",
                          "atop", "across", "past", "through", "around", "beside", "near", "inside", "outside",
                          "between", "behind", "in", "upon", "within", "next"})


def _request_positions(text: str, wordnet=None) -> frozenset[int]:
    """Token positions of the clauses (``clause_spans``) that ask for something
    (``clauses.is_request``: an imperative, a prohibition, a modal)."""
    out: set[int] = set()
    for a, b in clause_spans(text):
        if is_request(text[a:b], wordnet):
            start = len(words(text[:a]))
            out.update(range(start, start + len(words(text[a:b]))))
    return frozenset(out)


def goal_form(word: str) -> str | None:
    """The goal form of a place preposition: the compound of it and "to" when English has
    one ("on" -> "onto", "in" -> "into"; Merriam-Webster's "onto": "to a position on"), read
    from ``PREPOSITIONS`` (a closed class), not listed per word."""
    goal = word + "to"
    return goal if word in PREPOSITIONS and goal in PREPOSITIONS else None


def _complex_preposition(tokens: Sequence[str], i: int) -> bool:
    """Is ``tokens[i]`` the first word of a preposition, a bare noun and "of" ("in front
    of", "on top of", "in place of"): a complex preposition with a meaning of its own?"""
    return i + 2 < len(tokens) and tokens[i + 2] == "of" and tokens[i + 1] not in DETERMINERS \
        and tokens[i + 1] not in POSSESSIVES


# Pronouns that refer to a person (English's personal pronouns of the first person and the
# gendered third: "him", "her"; "it", "them" may be things)
PERSON_PRONOUNS = frozenset({"me", "him", "her", "us", "myself", "himself", "herself"})


def person_kinds(domain: Domain) -> frozenset[str]:
    """The types of persons: those the speaker is of (a value or type whose words hold "me")."""
    return frozenset(name for name, t in domain.types.items() if not t.lifted and (
        "me" in t.exact or any("me" in v.exact for v in domain.values.values() if v.type == name)))


def _ground_kinds(tokens: Sequence[str], i: int, kinds_at: dict[int, frozenset[str]],
                  persons: frozenset[str] = frozenset()) -> frozenset[str]:
    """The types of the thing that heads the noun phrase after the preposition at ``i``
    (the first thing named before another preposition or the clause's end; a pronoun of a
    person is a person: ``persons``, unless a thing is named after it in the phrase: "over her
    laptop" is the laptop's); empty when none is said."""
    pronoun = False
    for j in range(i + 1, min(len(tokens), i + 1 + GROUND_REACH)):
        if j in kinds_at:
            return kinds_at[j]
        pronoun = pronoun or tokens[j] in PERSON_PRONOUNS
        if _ends_ground_phrase(tokens[j]):
            break
    return persons if pronoun else frozenset()


def _ground_follows(tokens: Sequence[str], i: int, things_at: frozenset[int]) -> bool:
    """Is a thing (or a pronoun of one) said after the preposition at ``i``, in its own
    phrase: before another preposition, a clause word or the clause's end, as
    ``_ground_kinds`` reads it ("line it up over the board before you let go": "you" is the
    next clause's subject, no ground of "over")."""
    for j in range(i + 1, min(len(tokens), i + 1 + GROUND_REACH)):
        if j in things_at or tokens[j] in GROUND_PRONOUNS:
            return True
        if _ends_ground_phrase(tokens[j]):
            return False
    return False


_GROUND_PHRASE_ENDS = frozenset(("to", "of", "from") + TIME_SUBORDINATORS)


def _ends_ground_phrase(token: str) -> bool:
    """Does ``token`` end the noun phrase after a preposition (another preposition, a clause
    word, a subordinator of time that opens a clause of its own: "before you let go")?"""
    return token in PREPOSITIONS or token in CLAUSE_WORDS or token in _GROUND_PHRASE_ENDS


def _prohibits(tokens: Sequence[str], j: int) -> bool:
    """Does the negator at ``tokens[j]`` forbid (imperative, modal) rather than report?"""
    before = tokens[j - 1] if j >= 1 else None
    if before is None or before in PROHIBITING:
        return True
    if before in REPORTING:
        return False
    return tokens[j] == "not"  # "never" after a subject reports; "and not onto the table" forbids


def negated_at(tokens: Sequence[str], i: int) -> bool:
    """Does a negation take the word at ``tokens[i]`` in its scope?"""
    for j in range(i - 1, max(-1, i - 1 - NEGATION_REACH), -1):
        if j >= 1 and (tokens[j - 1], tokens[j]) in CONTRAST:
            return True
        if tokens[j] in NEGATORS:
            return _prohibits(tokens, j)
        if tokens[j] in CLAUSE_WORDS:
            return False
    return False


_FN_CACHE: dict[tuple[int, str, str], float] = {}


def _function_word_score(scorer: FeedbackScorer | None, fn, word: str) -> float:
    if scorer is None:
        forms = {word, word[:-1]} if word.endswith("s") else {word}
        return 1.0 if forms & fn.exact else 0.0
    return _mention(scorer, scorer.function_similarity(fn, word))


def evidence_from(state: DialogueState, text: str, scores: ElementScores | None = None,
                  learned: dict[str, dict[str, float]] | None = None) -> Evidence:
    """The evidence in ``text``; ``learned``: words the person taught (word -> element weights).
    A misspelt domain word is read in its spelling, as the scorer reads it (``FeedbackScorer.respell``)."""
    if state.scorer is not None:
        text = state.scorer.respell(text)
    if scores is None:
        if state.scorer is None:
            scores = ElementScores(text, {})
        else:
            scores = state.scorer.score(text)
    # Every word, stop words included: relation words ("over", "above", "under") are on
    # the standard stop list, but they name the predicate.
    tokens = words(text)
    quantities = find_quantities(text)
    # words that are part of a quantity ("a foot", "two hands") name a size, not a thing
    outside = text
    for q in quantities:
        outside = outside[:q.span[0]] + " " * (q.span[1] - q.span[0]) + outside[q.span[1]:]
    # a word said as a verb ("hand it over", "you hand it to me") names no thing either
    verbs = verb_positions(tokens, text, state.scorer.wn if state.scorer is not None else None)
    said_as_verb = Counter(tokens[k] for k in verbs)
    outside_count = Counter(words(outside))
    outside_words = set(outside_count)
    thing_words = {w for w, n in outside_count.items() if n > said_as_verb.get(w, 0)}
    at_action, action_words, action_clause = action_place_quantities(text, quantities, state.domain)
    measured_types = {q.lifted_type for q in quantities}
    values: dict[str, float] = {}
    positions: dict[str, int] = {}
    phrase_last: dict[int, int] = {}  # a phrase's first token -> its last ("stay away", "keep clear")
    circumstance = circumstance_positions(text) | locator_positions(
        tokens, state.scorer.wn if state.scorer is not None else None) | adjunct_positions(
        state, text, tokens, verbs, {w for e, w in scores.evidence.items() if _is_thing(state.domain, e)}) \
        | action_clause
    addressed = vocative_position(text)
    # a phrase that scored an element ("drinking glass", "keep clear") spans these tokens
    spans = {" ".join(p): (a, b) for a, b, p in state.scorer.find_phrases(tokens)} \
        if state.scorer is not None and scores.phrases else {}
    for element, v in _explained_away(state.domain, scores, state.scorer).items():
        v = _mention(state.scorer, v)
        word = scores.evidence.get(element)
        span = spans.get(word) if word is not None else None
        index = span[0] if span else (tokens.index(word) if word in tokens else None)
        said = tokens[span[0]:span[1]] if span else [word]
        if word is not None and not all(w in thing_words for w in said) \
                and element in state.domain.values \
                and not state.domain.types[state.domain.values[element].type].lifted:
            v = 0.0
        elif word is not None and not any(w in outside_words for w in said) \
                and element in state.domain.types and state.domain.types[element].lifted \
                and element not in measured_types:
            # a unit said inside a measure of another kind ("a quarter metre a second" is a
            # speed): the measure names its own kind, not the unit's
            v = 0.0
        if word in PERSONAL_PRONOUNS:
            following = tokens[index + 1] if index is not None and index + 1 < len(tokens) else None
            matched_next = following is not None and any(
                w == following for e, w in scores.evidence.items() if e != element)
            v *= MODIFIER_WEIGHT if (word in POSSESSIVES and matched_next) else PRONOUN_WEIGHT
        elif addressed is not None and word == tokens[addressed] and tokens.count(word) == 1 \
                and "you" in getattr(state.domain.values.get(element), "exact", ()):
            v *= PRONOUN_WEIGHT  # "Robot, ..." calls the one every request is made to, as "you" does
        if v > CIRCUMSTANCE_MENTION and circumstance and word is not None:
            at = list(range(*span)) if span else [i for i, t in enumerate(tokens) if t == word]
            if at and all(i in circumstance for i in at):
                v = CIRCUMSTANCE_MENTION  # named only as the situation: neither for nor against
        values[element] = v
        if index is not None:
            positions[element] = index
            if span:
                phrase_last[index] = max(phrase_last.get(index, index), span[1] - 1)
    measured_at = frozenset(i for q in quantities
                            for i in range(len(words(text[:q.span[0]])), len(words(text[:q.span[1]]))))
    bound_at = _bound_words_after(text, quantities) | action_words
    _read_possessors(text, tokens, values, positions, state.domain, state.scorer, circumstance, measured_at | verbs)
    _modify_genitives(text, tokens, values, positions, state.domain)
    # Words this user taught in earlier sessions.
    for word in scores.unknown:
        for element, weight in (learned or {}).get(word, {}).items():
            if weight > values.get(element, 0.0):
                values[element] = weight
                if word in tokens:
                    positions[element] = tokens.index(word)
    _read_contents(state, scores.unknown, tokens, values, positions)
    _read_unsaid_referent(state, text, tokens, values, positions)
    _read_handled_object(state, text, scores, values, positions)
    _read_person_pronoun(state, text, values, positions)
    _read_doer_and_load(state, text, tokens, values, positions)
    height_directions = _read_heights(state, text, tokens, values, positions)
    domain = state.domain
    # a thing named twice ("over the shelf; ... below the shelf bottom") is named at both places
    said_at = _said_at(tokens, values, positions, scores, spans)
    things_at = frozenset(at for e, v in values.items() if v > 0 and e in positions and (
        (e in domain.values and not domain.types[domain.values[e].type].lifted)
        or (e in domain.types and not domain.types[e].lifted)) for at in said_at[e])
    kinds_at: dict[int, frozenset[str]] = {}
    for e, v in values.items():
        if v > 0 and e in positions and e in domain.values and not domain.types[domain.values[e].type].lifted:
            for at in said_at[e]:
                kinds_at[at] = kinds_at.get(at, frozenset()) | {domain.values[e].type}
    bounds_at = {}
    for q in quantities:
        at = len(words(text[:q.span[0]])) - 1
        if q.bound is not None and at >= 0 and tokens[at] in PREPOSITIONS:
            bounds_at[at] = q.bound  # "within a foot", "under 20 degrees"
    asking = _request_positions(text, state.scorer.wn if state.scorer is not None else None)
    complaint = complaint_positions(text)
    attributive = attributive_positions(tokens, frozenset(at for e, v in values.items() if v > 0 for at in said_at.get(e, ())),
                                        things_at, verbs, state.scorer.wn if state.scorer is not None else None)
    for e in [e for e, v in values.items() if v > 0 and e in domain.types and domain.types[e].lifted]:
        # a kind of quantity named only by such an adjective ("next time": no distance), when
        # only relations of two things measure it
        if said_at.get(e) and all(at in attributive for at in said_at[e]) and all(
                sum(not domain.types[t].lifted for t in fn.params) >= 2 for fn in domain.functions if e in fn.params):
            values[e] = 0.0
    function_scores, negated, placed, hits, reported, negated_weight = _function_scores(
        state, tokens, things_at, _after_measures(state, text, tokens, quantities) | height_directions, complaint,
        circumstance, kinds_at, bounds_at, asking, bound_words=bound_at,
        reports=report_positions(text, state.scorer.wn if state.scorer is not None else None),
        attributive=attributive)
    wordnet = state.scorer.wn if state.scorer is not None else None
    # the unit of a distance said from the action's place ("30cm from where ...") is that
    # measure's, as the measure itself is: no mention of its type's predicates either
    inside = {i for n in at_action for i in range(len(words(text[:quantities[n].span[0]])),
                                                   len(words(text[:quantities[n].span[1]])))}
    for e in [e for e in values if e in domain.types and domain.types[e].lifted and positions.get(e) in inside]:
        del values[e]
        positions.pop(e, None)
    return Evidence(text, values, positions, function_scores, quantities, tuple(scores.unknown), negated,
                    described_quantities(text, quantities, wordnet) | at_action, placed,
                    relation_grounds(domain, text, tokens, values, positions, hits, asking | complaint,
                                     phrase_last, wordnet), hits,
                    reported, negated_weight, at_action)


def attributive_positions(tokens: Sequence[str], named_at: frozenset[int], things_at: frozenset[int],
                          verbs: frozenset[int] | set[int], wordnet) -> frozenset[int]:
    """The positions of words said as an adjective of the noun right after them ("next time",
    "a close eye"): a word WordNet has an adjective sense of, not said as a verb, before a word
    that is said mostly as a noun (its noun senses used more than all its others, by WordNet's
    counts) and names nothing of the scene (``named_at``). English puts an attributive
    adjective right before its noun; a relation said of a thing has a preposition, a
    determiner or the thing there ("next to the plate", "close to it", "near Alex")."""
    if wordnet is None:
        return frozenset()
    out = set()
    for i in range(len(tokens) - 1):
        if i in verbs or i + 1 in named_at or i in things_at:
            continue
        if tokens[i] in PREPOSITIONS and not _mostly_adjective(wordnet, tokens[i]):
            continue  # "above waist height": a preposition with an unused adjective sense
        if _adjective(wordnet, tokens[i]) and _mostly_noun(wordnet, tokens[i + 1]):
            out.add(i)
    return frozenset(out)


@lru_cache(maxsize=4096)
def _adjective(wordnet, word: str) -> bool:
    try:
        return bool(wordnet.synsets(word, "a"))
    except Exception:  # noqa: BLE001 - no WordNet answer: no adjective
        return False


def _mostly_noun(wordnet, word: str) -> bool:
    return _mostly(wordnet, word, "n")


def _mostly_adjective(wordnet, word: str) -> bool:
    """"next" (31 uses as an adjective, 11 as an adverb), not "above" (0 and 41)."""
    return _mostly(wordnet, word, "a")


@lru_cache(maxsize=4096)
def _mostly(wordnet, word: str, pos: str) -> bool:
    """Are ``word``'s senses of ``pos`` used more than all its others (WordNet's SemCor counts)?"""
    try:
        uses = pos_uses(wordnet, word)
    except Exception:  # noqa: BLE001 - no WordNet answer: not mostly anything
        return False
    return uses[pos] > sum(n for p, n in uses.items() if p != pos)


def _said_at(tokens: Sequence[str], values: dict[str, float], positions: dict[str, int],
             scores: ElementScores, spans: dict[str, tuple[int, int]]) -> dict[str, list[int]]:
    """Every position an element is said at: its first (``positions``) and each later one of
    the word that named it, where that word is a single token (a phrase keeps its first)."""
    out: dict[str, list[int]] = {}
    for e in values:
        if e not in positions:
            continue
        at = [positions[e]]
        word = scores.evidence.get(e)
        if word is not None and word not in spans and word == tokens[positions[e]]:
            at += [i for i, t in enumerate(tokens) if t == word and i > positions[e]]
        out[e] = at
    return out


GROUND_LINKS = frozenset({"from", "to", "of"})  # "away from Sam", "close to the laptop", "clear of it"


def relation_grounds(domain: Domain, text: str, tokens: Sequence[str], values: dict[str, float],
                     positions: dict[str, int], hits: Sequence[tuple[tuple[int, float], ...]],
                     asking: frozenset[int], phrase_last: dict[int, int] | None = None,
                     wordnet=None) -> dict[int, frozenset[str]]:
    """Per word that names a relation or a distance (a function's word, or a lifted type's
    word of a function with two things), the things named as its ground right after it:
    "beside the plate", "away from Sam", "close to Alex's face" (a word that is no
    preposition takes its ground after "from", "to" or "of"), the first thing named within
    ``GROUND_REACH`` in its clause, before another preposition, a clause word or a pronoun. English says a
    relation with its ground: "drop the bowl beside the plate" names the bowl's place by the
    plate, no closeness to the vase. Read in clauses that ask for something (``asking``: a
    request, or a question asking why it was done); a report's relation says where it went
    wrong ("you poured onto the table", "it went all over the table"), and the fix may be the
    same relation to another ground. A person's pronoun as the ground ("keep the arm away from
    him", "stay clear of her") is a person, one of the domain's persons (``person_kinds``),
    unless a thing is named right after it ("away from her laptop" is the laptop's). Words
    with no thing named after them have no entry. A word said as a phrase ("stay away from
    him", "keep clear of her": ``phrase_last``, its first token to its last) takes its ground
    after the phrase, as its last word does. A verb's -ing form after words that named no
    thing ("away from the little one standing by the table") opens a clause that tells more of
    the ground already said, which was no thing of the domain: the words after it are not the
    ground (WordNet's base form of the verb tells the -ing form; without WordNet none is read)."""
    at: dict[int, set[str]] = {}
    for e, v in values.items():
        if v >= 0.99 and e in positions and e in domain.values and not domain.types[domain.values[e].type].lifted:
            at.setdefault(positions[e], set()).add(e)
    kinds = person_kinds(domain)
    persons = frozenset(name for name, value in domain.values.items() if value.type in kinds)
    for k, token in enumerate(tokens):
        if token in PERSON_PRONOUNS and k not in at and k + 1 not in at and persons:
            at[k] = set(persons)  # "away from him": a person, which one the pronoun does not say
    if not at:
        return {}
    two_thing = [fn for fn in domain.functions if sum(not domain.types[t].lifted for t in fn.params) == 2]
    words_at = {at for said, fn in zip(hits, domain.functions) if fn in two_thing
                for at, v in said if v > CIRCUMSTANCE_MENTION}
    words_at |= {positions[t] for fn in two_thing for t in fn.params if domain.types[t].lifted
                 and values.get(t, 0.0) > CIRCUMSTANCE_MENTION and t in positions}
    # in a clause that asks for something or asks why it was done; a report's relation says
    # where it went wrong ("it went all over the table"), the fix's ground may be another
    words_at &= asking
    out: dict[int, frozenset[str]] = {}
    ends = sorted({len(words(expand_contractions(text)[:b])) for _, b in clause_spans(expand_contractions(text))})
    for i in words_at:
        clause_end = next((e for e in ends if e > i), len(tokens))  # a ground is said in its clause
        last = (phrase_last or {}).get(i, i)
        j = last + 1
        if j < len(tokens) and tokens[last] not in PREPOSITIONS and tokens[j] in GROUND_LINKS:
            j += 1
        for k in range(j, min(clause_end, j + GROUND_REACH)):
            if k > j and k + 1 not in at and _participle(wordnet, tokens[k]) \
                    and tokens[k - 1] not in DETERMINERS and tokens[k - 1] not in POSSESSIVES:
                break
            if k in at:
                out[i] = frozenset(at[k])
                break
            if tokens[k] in PREPOSITIONS or tokens[k] in CLAUSE_WORDS or tokens[k] in GROUND_LINKS \
                    or tokens[k] in GROUND_PRONOUNS or tokens[k] in PERSON_PRONOUNS or tokens[k] == "with":
                break
    return out


def _participle(wordnet, token: str) -> bool:
    """Is ``token`` a verb's -ing form ("standing", "sitting"), by WordNet's base form?"""
    return wordnet is not None and token.endswith("ing") and _other_verb_base(wordnet, token)


@lru_cache(maxsize=4096)
def _other_verb_base(wordnet, token: str) -> bool:
    """Is ``token`` a form of a verb whose base is another word ("standing", "held"), by WordNet?"""
    try:
        base = wordnet.morphy(token, "v")
    except Exception:  # noqa: BLE001 - no WordNet answer: not read as a verb form
        return False
    return base is not None and base != token


# What introduces a height's own ground right after it: a spatial preposition ("low over the bowl"),
# a comparison ("lower than the shelf"), a source ("high off the table"); "too high for her" has none.
HEIGHT_GROUND = PREPOSITIONS | {"than", "from", "off"}
HEIGHT = "height.n.01"  # the attribute high.a.02 and low.a.02 value: "distance from the base of something to the top"
SURFACE = "surface"  # what a height at a table is measured from (the domain's word for the thing)


def _read_heights(state: DialogueState, text: str, tokens: Sequence[str], values: dict[str, float],
                  positions: dict[str, int]) -> frozenset[int]:
    """A height said with no ground ("don't lift it so high", "hold it lower"): an adjective
    WordNet links to the attribute height (high, low, and their comparatives by morphy) is a
    distance (the vertical one) from what the thing stands over, the surface under it: the
    domain's value named "surface" (the table). The distance is named by it as a measure's
    unit would be (the lifted type whose unit is a length), the surface as an understood
    ground, no stronger than a pronoun. A ground said right after it in its clause by a
    preposition or "than" ("lower than the shelf", "low over the bowl") is the height's own.
    A height is a measure: by a spatial preposition ("keep the soup low over the table",
    "high above the laptop") its ground is what the distance is from, and the preposition
    says which way the measure goes, as after a quantity ("15 cm above the table",
    ``_after_measures``): the distance is named and the preposition names no relation of its
    own. Returns those prepositions' positions. Without WordNet nothing is read this way."""
    wordnet = state.scorer.wn if state.scorer is not None else None
    if wordnet is None:
        return frozenset()
    said = [i for i, t in enumerate(tokens) if t not in STOP_WORDS and _height_word(wordnet, t)]
    if not said:
        return frozenset()
    domain = state.domain
    things = frozenset(positions[e] for e, v in values.items() if v > 0 and e in positions and (
        (e in domain.values and not domain.types[domain.values[e].type].lifted)
        or (e in domain.types and not domain.types[e].lifted)))
    ends = sorted(len(words(text[:b])) for a, b in clause_spans(text))

    def grounded(i: int) -> bool:  # its own ground in its clause ("low over the bowl", "lower than the shelf")
        end = next((e for e in ends if e > i), len(tokens))
        clause = tokens[:end]
        return i + 1 < len(clause) and clause[i + 1] in HEIGHT_GROUND and _ground_follows(clause, i + 1, things)

    lengths = [name for name, t in domain.types.items() if t.lifted and lifted_type_of(t.unit) == "distance"]
    if len(lengths) != 1:
        return frozenset()
    measured_from = [i for i in said if grounded(i) and tokens[i + 1] in PREPOSITIONS]
    if measured_from and values.get(lengths[0], 0.0) < 1.0:  # "low over the table": a distance from it
        values[lengths[0]] = 1.0
        positions.setdefault(lengths[0], measured_from[0])
    said = [i for i in said if not grounded(i)]
    directions = frozenset(i + 1 for i in measured_from)
    if not said:
        return directions
    surface = [e for e, v in state.scorer.score(SURFACE).values.items()
               if v >= 1.0 and e in domain.values and not domain.types[domain.values[e].type].lifted]
    if len(surface) != 1:
        return directions
    for element, v in ((lengths[0], 1.0), (surface[0], PRONOUN_WEIGHT)):
        if values.get(element, 0.0) < v:
            values[element] = v
            positions.setdefault(element, said[0])
    return directions


@lru_cache(maxsize=4096)
def _height_word(wordnet, token: str) -> bool:
    try:
        base = wordnet.morphy(token, "a") or token
    except Exception:  # noqa: BLE001 - no WordNet answer: no height
        return False
    return HEIGHT in _adjective_attributes(wordnet, base)


# What a vessel holds: WordNet's bowl.n.01 is "used chiefly for holding food or liquids",
# vessel.n.03 "a container (especially for liquids)".
CONTENTS = ("food.n.01", "food.n.02", "liquid.n.01", "liquid.n.03")
CONTAINER = "container.n.01"


def _read_contents(state: DialogueState, unknown: Sequence[str], tokens: Sequence[str],
                   values: dict[str, float], positions: dict[str, int]) -> None:
    """A word for what a container holds names the container the robot carries ("hoist the
    soup", "the soup goes on the plate": the bowl of soup): English names a vessel by its
    contents (metonymy), and what the robot carries is the one container whose contents
    the person saw. Read for a word that names no element of its own (the domain's words
    come first: "tea" is the cup's), whose most frequent noun sense is food or a liquid
    (under ``CONTENTS`` in WordNet), when the failed plan's scene says what the robot holds
    (the one thing of the domain's objects the motion carries: ``carried_with``) and that
    thing is a container (one of its ``similar`` senses is under ``container.n.01``). It
    is an exact mention of that thing. Without WordNet or a scene nothing is read this way."""
    wordnet = state.scorer.wn if state.scorer is not None else None
    if wordnet is None or state.grounding is None:
        return
    said = [w for w in unknown if w in tokens and _names_contents(wordnet, w)]
    held = _held_container(state, wordnet)
    if held is None:
        return
    if not said:
        # a domain word for contents that names a container the motion does not carry ("water"
        # is the kitchen's cup's, but the robot carried the fishbowl): what the person saw
        # spill or slosh was in the container that moved
        from parsec_tui.core.grounding import carried_with
        said = [w for e, w in (state.scores.evidence.items() if state.scores is not None else ())
                if e != held and e in state.domain.values and values.get(e, 0.0) > 0.0
                and w in tokens and _names_contents(wordnet, w)
                and not carried_with(state.grounding, e) and _is_container(state, wordnet, e)]
    if not said or values.get(held, 0.0) >= 1.0:
        return
    values[held] = 1.0
    positions[held] = tokens.index(said[0])


@lru_cache(maxsize=4096)
def _names_contents(wordnet, word: str) -> bool:
    try:
        senses = wordnet.synsets(word, "n")
        return bool(senses) and is_under(senses[0], CONTENTS)
    except Exception:  # noqa: BLE001 - no WordNet answer: no contents
        return False


# The pronouns of a thing (not of a person, not the robot's "you"), said as an object or a subject;
# after a form of "do" the pronoun is what was done ("do it like the other video"), after "let"
# the one let do the next verb ("never let it run like that"): no thing handled.
THING_PRONOUNS = frozenset({"it", "them"})
DOING = frozenset({"do", "does", "did", "doing", "done", "let"})


def _read_unsaid_referent(state: DialogueState, text: str, tokens: Sequence[str], values: dict[str, float],
                          positions: dict[str, int]) -> None:
    """A thing's pronoun said in a request before any thing is named ("Move it onto the
    charging mat", "hand it over more gently"): a request is made to the robot, "you", so its
    "it" is a thing (in a report "it" may be the robot itself: "it swung right at me"); with no
    antecedent in the sentence it refers to what the
    person watched the robot handle, the one thing the failed motion carries (``_held_thing``),
    at a pronoun's weight. A pronoun after a word for a thing refers to it (a thing the
    domain names, "the laptop ... stay clear of it", or another physical thing by WordNet,
    "the merlot ... it"); one after a form of "do" is the deed ("do it again"), one after "let"
    the doer of the next verb ("let it run").
    Without a scene nothing is read this way."""
    if state.grounding is None:
        return
    wordnet = state.scorer.wn if state.scorer is not None else None
    asking = _request_positions(text, wordnet) if wordnet is not None else frozenset()
    said = [i for i, t in enumerate(tokens) if t in THING_PRONOUNS and i in asking
            and not (i and tokens[i - 1] in DOING)]
    if not said:
        return
    domain = state.domain
    robot = {v.type for v in domain.values.values() if "you" in v.exact}
    first = said[0]
    named_before = any(at < first and v > 0.0 and e in domain.values and domain.values[e].type not in robot
                       and not domain.types[domain.values[e].type].lifted
                       for e, v in values.items() for at in [positions.get(e, len(tokens))])
    if named_before or wordnet is None or any(_names_a_body(wordnet, t) for t in tokens[:first]
                                              if t not in STOP_WORDS):
        return  # its antecedent is said: a thing the domain knows, or another ("the merlot ... it")
    held = _held_thing(state)
    if held is None or values.get(held, 0.0) >= PRONOUN_WEIGHT:
        return
    values[held] = PRONOUN_WEIGHT
    positions[held] = first


# What may come before a request's verb (with ``clauses.OPENERS``): its modal words and its subject.
REQUEST_LEAD = MODALS | {"can", "could", "would", "will", "you", "to"}
OBJECT_REACH = 2  # words between a request's verb and its object's noun ("keep those tulips", "line the cell up")


def _read_handled_object(state: DialogueState, text: str, scores: ElementScores, values: dict[str, float],
                         positions: dict[str, int]) -> None:
    """A request's object named by a word that names no element ("keep those tulips well
    back from her head", "line the cell up over the charger"): the thing a request asks the
    robot to move is one it handles, and the failed motion carries one (``_held_thing``), so a
    noun WordNet reads as a physical thing (``_names_a_body``), right after the request's
    opening verb and a determiner, names it at a pronoun's weight (it may also be another
    thing the domain lacks). Without WordNet or a scene nothing is read this way."""
    wordnet = state.scorer.wn if state.scorer is not None else None
    if wordnet is None or state.grounding is None:
        return
    # the words that name an element outright: the object is said by none of them
    naming = {w for e, w in scores.evidence.items() if values.get(e, 0.0) >= 0.99}
    held = _held_thing(state)
    if held is None or values.get(held, 0.0) >= PRONOUN_WEIGHT:
        return
    for a, b in clause_spans(text):
        clause = text[a:b]
        if not is_request(clause, wordnet):
            continue
        tokens = words(clause)
        start = len(words(text[:a]))
        k = 0
        while k < len(tokens) and (tokens[k] in OPENERS or tokens[k] in REQUEST_LEAD):
            k += 1  # to the verb: "just", "please", "can you", "you need to" come first
        if k + 2 >= len(tokens) or tokens[k + 1] not in DETERMINERS and tokens[k + 1] not in POSSESSIVES:
            continue
        for j in range(k + 2, min(len(tokens), k + 2 + OBJECT_REACH)):
            token = tokens[j]
            if token in STOP_WORDS or token in naming:
                break  # the object is past, or a thing the domain names
            if j + 1 < len(tokens) and tokens[j + 1] not in STOP_WORDS and _has_adjective_sense(wordnet, token):
                continue  # an adjective before a noun modifies it ("my personal space": the space)
            if _names_a_body(wordnet, token):
                values[held] = PRONOUN_WEIGHT
                positions[held] = start + j
                return


def _read_doer_and_load(state: DialogueState, text: str, tokens: Sequence[str], values: dict[str, float],
                        positions: dict[str, int]) -> None:
    """The robot's "you" as the subject of a clause that asks for nothing ("you brushed right
    through the flowers", "you almost hit the lamp"): the one that did it is the robot with
    what it carries, and what met the thing may be its arm or the held thing its hand moves
    (``_held_thing``: the one thing the failed motion carries), so the held thing is named as
    the robot is there, no more strongly. A request made to "you" asks the robot ("you should
    go slower", "can you slow down"), and "your arm" names the arm: neither is read so. The
    subject is "you" right before a verb (WordNet has a verb sense of it), an adverb of degree
    between or not. Read only where the sentence as said names neither the held thing nor the
    robot or a part of it by a noun ("you nearly hit Sam with your arm", "you got way too close
    to her face, keep the cup upright": it says which did it, and a piece of it searched alone
    must not read the other). Without WordNet or a scene nothing is read this way."""
    wordnet = state.scorer.wn if state.scorer is not None else None
    if wordnet is None or state.grounding is None or "you" not in tokens:
        return
    domain = state.domain
    robot = [e for e, v in domain.values.items() if "you" in v.exact and values.get(e, 0.0) > 0.0]
    held = _held_thing(state)
    if len(robot) != 1 or held is None:
        return
    # the sentence as said, not only this piece of it: one that names the held thing, or the
    # robot or a part of it by a noun ("with your arm", "keep the cup upright"), says which did it
    said = state.scores
    if said is not None and said.values.get(held, 0.0) > 0.0:
        return
    kind = domain.values[robot[0]].type
    nouns = set().union(*(v.exact for v in domain.values.values() if v.type == kind)) - PERSONAL_PRONOUNS
    if any(state.scorer.lemmas(w) & nouns for w in words(getattr(said, "explanation", None) or text)):
        return
    at = None
    for a, b in clause_spans(text):
        clause = text[a:b]
        if is_request(clause, wordnet):
            continue
        part = words(clause)
        start = len(words(text[:a]))
        for i, token in enumerate(part):
            if token != "you":
                continue
            k = i + 1
            if k < len(part) and _adverb_only(wordnet, part[k]):
                k += 1
            if k < len(part) and part[k] not in STOP_WORDS and _has_verb_sense(wordnet, part[k]):
                at = start + i
                break
        if at is not None:
            break
    if at is None:
        return
    v = values[robot[0]]
    if values.get(held, 0.0) >= v:
        return
    values[held] = v
    positions.setdefault(held, at)


@lru_cache(maxsize=4096)
def _has_verb_sense(wordnet, token: str) -> bool:
    try:
        return bool(wordnet.synsets(token, "v")) or bool(wordnet.morphy(token, "v"))
    except Exception:  # noqa: BLE001 - no WordNet answer: no verb
        return False


# A third person's object pronouns: "keep it away from him", "stay back from her".
THIRD_PERSON_OBJECTS = frozenset({"him", "her"})


def _read_person_pronoun(state: DialogueState, text: str, values: dict[str, float],
                         positions: dict[str, int]) -> None:
    """A third person's pronoun said before any person is named ("keep the cleaning stuff far
    from him"): someone in the scene, a person, not the speaker ("me" is the speaker's word);
    so it mentions the type of persons (``person_kinds``) at a pronoun's weight, and the
    failed plan tells which of them. "her" before a word is a possessive ("her head"), read
    elsewhere. The antecedent is looked for in the whole explanation as said (``state.scores``):
    a piece of it, or a clause a fix in force blanked out, may leave it out. After a person's
    word (exact: one of a person's, or a part of one's, ``exact`` words) the pronoun is that
    person's, as before."""
    domain = state.domain
    kinds = person_kinds(domain)
    scorer = state.scorer
    if not kinds or scorer is None:
        return
    at = _unheralded_person_pronoun(text)
    if at is None:
        return
    said = getattr(state.scores, "explanation", None) or text
    first = _unheralded_person_pronoun(said)
    if first is None:
        return
    person_words = set().union(*(v.exact for v in domain.values.values() if v.type in kinds),
                               *(domain.types[k].exact for k in kinds))
    if any(scorer.lemmas(w) & person_words for w in words(said[:first])):
        return
    i = len(words(text[:at]))
    for kind in kinds:
        if values.get(kind, 0.0) < PRONOUN_WEIGHT:
            values[kind] = PRONOUN_WEIGHT
            positions[kind] = i


def _unheralded_person_pronoun(text: str) -> int | None:
    """The character position of the first third person's object pronoun in ``text`` ("her"
    only at the end or before a stop word), or None."""
    for m in re.finditer(r"[^\W\d_]+(?:'[^\W\d_]+)?", text):
        token = m.group(0).lower()
        if token not in THIRD_PERSON_OBJECTS:
            continue
        after = words(text[m.end():])
        if token == "her" and after and after[0] not in STOP_WORDS:
            continue
        return m.start()
    return None


@lru_cache(maxsize=4096)
def _has_adjective_sense(wordnet, token: str) -> bool:
    try:
        return bool(wordnet.synsets(token, "a") or wordnet.synsets(token, "s"))
    except Exception:  # noqa: BLE001 - no WordNet answer: no adjective
        return False


@lru_cache(maxsize=4096)
def _names_a_body(wordnet, token: str) -> bool:
    """Is the most frequent noun sense of ``token`` a physical thing (under WordNet's
    ``physical_entity.n.01``: "merlot", "bouquet"; not "way", "time")? What a pronoun may refer
    back to."""
    try:
        senses = wordnet.synsets(token, "n")
        return bool(senses) and is_under(senses[0], ("physical_entity.n.01",))
    except Exception:  # noqa: BLE001 - no WordNet answer: no thing
        return False


def _held_thing(state: DialogueState) -> str | None:
    """The one thing the failed motion carries that is not the robot's (the robot is the
    type of the value "you" names); None when there is none or more than one."""
    from parsec_tui.core.grounding import carried_with

    domain = state.domain
    robot = {v.type for v in domain.values.values() if "you" in v.exact}
    held = [name for name, v in domain.values.items() if v.type not in robot
            and not domain.types[v.type].lifted and carried_with(state.grounding, name)]
    return held[0] if len(held) == 1 else None


def _held_container(state: DialogueState, wordnet) -> str | None:
    """The one thing the failed motion carries that is not the robot's (``_held_thing``),
    when it is a container; else None."""
    domain = state.domain
    held = _held_thing(state)
    if held is None:
        return None
    return held if _is_container(state, wordnet, held) else None


def _is_container(state: DialogueState, wordnet, name: str) -> bool:
    """Is one of the value's ``similar`` senses under ``container.n.01``?"""
    senses = []
    for sense in state.domain.values[name].similar:
        try:
            senses.append(wordnet.synset(sense))
        except Exception:  # noqa: BLE001 - a plain lemma or a sense WordNet lacks
            continue
    return any(is_under(s, (CONTAINER,)) for s in senses)


GENITIVE = re.compile(r"\b([^\W\d_]+)['\u2019]s\b")  # "Alex's", "the kid’s"

# The prepositions of English's possessor-raising construction, where a body part's owner is
# the verb's object said right before it and the part takes "the": "hit Alex in the face",
# "bumped me on the arm", "grabbed him by the hand", "slapped him across the face" (a closed class).
RAISED_POSSESSOR = frozenset({"in", "on", "by", "across"})
MODIFIER_REACH = 2  # words between a determiner and its noun ("the robot's big arm", "my left hand")


def _read_possessors(text: str, tokens: Sequence[str], values: dict[str, float], positions: dict[str, int],
                     domain: Domain, scorer, circumstance: frozenset[int] = frozenset(),
                     measured_at: frozenset[int] = frozenset()) -> None:
    """Whose part a word for a part names. A word that exactly names parts of different
    wholes ("arm": the robot arm, Alex's arms; "hand": the robot's gripper, Alex's hands)
    names the part of the whole its possessor says: a genitive ("Alex's arm"), a possessive
    pronoun ("my hand": the speaker, the value whose words include "my"; "your arm": the one
    spoken to, whose words include "you"; "his"/"her"/"their": a third, not the one spoken
    to, nor the speaker when another has the part), or, in English's possessor raising
    ("hit Alex in the face", "bumped me on the arm"), the verb's object before the
    preposition. Said with a determiner and no possessor ("the arm", "keep the hand away")
    it is the one spoken to's: English names a person's body part with its owner, and the
    robot is the one every request is made to and the doer of every motion, as "you" is
    ("its arm" decides nothing; "you hand it to me" says a verb, which names no part:
    ``verb_positions``). The other wholes' parts
    lose that word's mention (one word names one thing) unless another word of the sentence
    names them; the possessor's part keeps it even where the sentence's other words took it
    as a tie ("you bumped my arm": "you" is the robot's, the arm Alex's). A raised possessor
    is a modifier of the part, as a genitive is (``_modify_genitives``): in "hit Alex in the
    face" the face is meant. A domain's wholes and parts are its values and their
    ``part_of``; a domain whose robot has no "you" among its words reads only the said
    possessors."""
    things = {name: v for name, v in domain.values.items() if not domain.types[v.type].lifted}
    if not any(v.part_of for v in things.values()):
        return

    def forms(token: str) -> set[str]:
        return scorer.lemmas(token) if scorer is not None else {token}

    def root(name: str) -> str:
        return things[name].part_of or name

    # a word inside a measure ("a hand's width") names a size, no part
    hits = [[] if i in measured_at else [n for n, v in things.items() if forms(t) & v.exact]
            for i, t in enumerate(tokens)]
    addressee = {root(n) for n, v in things.items() if "you" in v.exact}
    speaker = {root(n) for n, v in things.items() if {"my", "me"} & set(v.exact)}
    genitive_at = {}
    for m in GENITIVE.finditer(text):
        at = len(words(text[:m.start()]))
        if at < len(tokens) and tokens[at] == m.group(1).lower():
            genitive_at[at] = {root(n) for n in hits[at]}

    def third(wholes: set[str]) -> set[str]:
        """Whose part "his", "her", "him" says: not the one spoken to's, nor the speaker's
        when another has the part."""
        return (wholes - addressee - speaker) or (wholes - addressee)

    def raised_before(j: int, wholes: set[str]) -> tuple[set[str], int] | None:
        """The whole a raised possessor names right before the preposition at ``j`` (the
        verb's object: "hit Alex in the face", "bumped me on the arm", "grabbed him by the
        hand"), and where."""
        k = j - 1
        if k < 0:
            return None
        if tokens[k] in ("me", "myself"):
            return (speaker, k) if speaker else None
        if tokens[k] in ("him", "her", "them"):
            return third(wholes), k
        owners = {root(n) for n in hits[k]}
        return (owners, k) if owners and not owners & addressee else None

    def possessor(i: int, wholes: set[str]) -> tuple[set[str] | None, int | None]:
        """The wholes the possessor of the word at ``i`` names (None: not said), and the
        position of a raised possessor."""
        for j in range(i - 1, max(-1, i - 2 - MODIFIER_REACH), -1):
            if j in genitive_at:
                return genitive_at[j], None
            word = tokens[j]
            if word in POSSESSIVES:
                if word == "my":
                    return speaker, None
                if word == "your":
                    return addressee, None
                if word in ("its", "our"):
                    return None, None
                return third(wholes), None
            if word in DETERMINERS:
                if j >= 1 and tokens[j - 1] in RAISED_POSSESSOR:
                    raised = raised_before(j - 1, wholes)
                    if raised is not None:
                        return raised
                return addressee, None
            if word in CLAUSE_WORDS or word in PERSONAL_PRONOUNS or hits[j]:
                return None, None
        return None, None

    kept: dict[str, tuple[float, int]] = {}  # element -> its strongest mention left, and where
    lost: set[str] = set()
    owned: dict[str, tuple[float, int]] = {}  # element -> the mention its possessor gives it, and where
    raised_owners: set[int] = set()  # positions of raised possessors (modifiers of a part)
    for i, named in enumerate(hits):
        wholes = {root(n) for n in named}
        if not any(things[n].part_of for n in named):
            owner, raised_at = None, None
        else:
            owner, raised_at = possessor(i, wholes)
        decides = owner is not None and len(wholes) > 1 and bool(owner & wholes)
        if raised_at is not None and owner is not None and any(things[n].part_of in owner for n in named):
            raised_owners.add(raised_at)
        said = CIRCUMSTANCE_MENTION if i in circumstance else 1.0  # an exact word's mention
        for n in named:
            if not decides or root(n) in owner:
                strength = PRONOUN_WEIGHT if tokens[i] in PERSONAL_PRONOUNS else 1.0
                if strength > kept.get(n, (0.0, -1))[0]:
                    kept[n] = (strength, i)
                if decides and said > owned.get(n, (0.0, -1))[0]:
                    owned[n] = (said, i)
            else:
                lost.add(n)
    for name in lost:
        strength, at = kept.get(name, (0.0, -1))
        if values.get(name, 0.0) <= strength:
            continue
        values[name] = strength
        if at >= 0:
            positions[name] = at
        else:
            positions.pop(name, None)
    for name, (said, at) in owned.items():
        if values.get(name, 0.0) < said:
            values[name] = said
            positions[name] = at
    for k in raised_owners:
        for name in hits[k]:
            if values.get(name, 0.0) > MODIFIER_WEIGHT and positions.get(name) == k and not things[name].part_of:
                values[name] = MODIFIER_WEIGHT  # as "my face" is said of me


def _modify_genitives(text: str, tokens: Sequence[str], values: dict[str, float], positions: dict[str, int],
                      domain: Domain) -> None:
    """A genitive before a word that names another thing ("Alex's face", "Sam's cup") is
    a modifier of that thing, as a possessive pronoun is ("my coffee"): the face is meant,
    the genitive says whose (MODIFIER_WEIGHT). When that word names a part of another
    whole ("the kid's head" where the only head the domain knows is Alex's), the genitive
    says it is not that whole's part: the part is the weaker reading, the genitive's own
    thing stays. The tokens drop the "'s", so it is read from the text."""
    things = {e: at for e, at in positions.items() if e in domain.values and values.get(e, 0.0) >= 0.99
              and not domain.types[domain.values[e].type].lifted}
    for m in GENITIVE.finditer(text):
        at = len(words(text[:m.start()]))
        if at >= len(tokens) or tokens[at] != m.group(1).lower():
            continue
        heads = [e for e, where in things.items() if where == at + 1]
        owners = [e for e, where in things.items() if where == at and e not in heads]
        if not heads or not owners:
            continue
        related = domain.related_things(owners)
        others = [e for e in heads if domain.values[e].part_of and domain.values[e].part_of not in related]
        for e in others or owners:
            values[e] *= MODIFIER_WEIGHT


# A quantity's clause ends at punctuation or a conjunction that starts another (core.text
# QUANTITY_CLAUSE_BREAK: "carry it low, it was up around half a metre and that's asking for a spill").
# The past forms of be, have and do (a closed class; "was" also names a US state in WordNet).
PAST_AUXILIARIES = frozenset({"was", "were", "had", "did", "been"})


def described_quantities(text: str, quantities: Sequence[Quantity], wordnet=None) -> frozenset[int]:
    """The quantities that describe what the failed run did rather than ask for a limit:
    said in a clause that is no request (``clauses.is_request``: no modal, no imperative) and
    tells of the past ("it was up around half a metre", "you came within 10 cm of me") or
    gives a size ("the kid is like a meter tall": ``_gives_a_size``).
    Such a value is what the robot did, not what the person wants: read as the limit it
    would be one the failed run already keeps ("within 50 cm" of a run that reached 45 cm).
    A relative quantity ("half that speed") always asks for a change. Without WordNet
    nothing is read as a description (the reading before this rule)."""
    if wordnet is None or not quantities:
        return frozenset()
    out = set()
    for i, q in enumerate(quantities):
        if q.relative is not None:
            continue
        start = max((m.end() for m in QUANTITY_CLAUSE_BREAK.finditer(text, 0, q.span[0])), default=0)
        after = QUANTITY_CLAUSE_BREAK.search(text, q.span[1])
        clause = text[start:after.start() if after else len(text)]
        if not is_request(clause, wordnet) and (tells_the_past(wordnet, words(clause))
                                                or _gives_a_size(wordnet, text, q)):
            out.add(i)
    return frozenset(out)


# "from where", "than where", "of where": a place told by the clause after "where"
PLACE_LINKS = frozenset({"from", "than", "of"})
ACTION_PLACE_REACH = 6  # "25 cm [further to the right than] where": the words between, the link's included
# the where-clause tells the action's place when its subject is "you" or "it" ("where you let
# go", "where it landed"); "where Alex sits" is Alex's place. A noun subject ("where the cup
# landed") is not read as the action's place yet
ACTION_SUBJECTS = frozenset({"you", "it"})


def action_place_quantities(text: str, quantities: Sequence[Quantity], domain: Domain
                            ) -> tuple[frozenset[int], frozenset[int], frozenset[int]]:
    """The distances said from a place a clause tells ("about 30cm from where you let go",
    "30 cm further back than where you poured"): English's "where" after "from", "than" or
    "of" in the quantity's phrase opens a clause that says a place, the place of the action
    the person watched when its subject is the robot or what it handled ("you", "it"). Such a distance tells how far off that place was (what the
    failed run did), no limit between two things. Returned: the quantities' indices, the
    token positions of the words between each and its "where" (they belong to the measure
    and name no predicate: "further", "away"), and those of the where-clause to its end
    (it says where, as a when-clause says when: ``circumstance_positions``)."""
    found, between, clause = set(), set(), set()
    for n, q in enumerate(quantities):
        t = domain.types.get(q.lifted_type)
        if t is None or not t.unit or q.unit != t.unit:
            continue
        end = QUANTITY_CLAUSE_BREAK.search(text, q.span[1])
        rest = text[q.span[1]:end.start() if end else len(text)]
        after = words(rest)
        k = next((k for k in range(1, min(len(after) - 1, ACTION_PLACE_REACH + 1))
                  if after[k] == "where" and after[k - 1] in PLACE_LINKS and after[k + 1] in ACTION_SUBJECTS), None)
        if k is None:
            continue
        at = len(words(text[:q.span[1]]))
        found.add(n)
        between.update(range(at, at + k + 1))
        clause.update(range(at + k + 1, at + len(after)))
    return frozenset(found), frozenset(between), frozenset(clause)


def _gives_a_size(wordnet, text: str, q: Quantity) -> bool:
    """Is the quantity the degree of an adjective right after it ("a meter tall", "two feet
    long", "40 cm high"): a measure phrase before a gradable adjective (one WordNet links to
    the attribute it values: tall -> stature, wide -> width) says how big something is."""
    after = words(text[q.span[1]:])
    return bool(after) and _attribute_adjective(wordnet, after[0])


def _attribute_adjective(wordnet, token: str) -> bool:
    return bool(_adjective_attributes(wordnet, token))


@lru_cache(maxsize=4096)
def _adjective_attributes(wordnet, word: str) -> frozenset[str]:
    """The attributes WordNet says ``word``'s adjective senses value ("tall": stature.n.02,
    "low": height.n.01): what a size (``_gives_a_size``) and a height (``_height_word``) read."""
    try:
        return frozenset(a.name() for s in wordnet.synsets(word, "a") for a in s.attributes())
    except Exception:  # noqa: BLE001 - no WordNet answer: no attribute
        return frozenset()


# The pronouns a finite verb follows as its subject ("you raised it", "it tipped"), and the
# adverbs of degree that may stand between ("you nearly hit it", "you almost tipped it").
SUBJECT_PRONOUNS = frozenset({"i", "you", "he", "she", "it", "we", "they"})


def is_report(clause: str, wordnet=None) -> bool:
    """Does the clause tell what the robot did, asking for nothing ("you carried the mug
    above the bowl", "the tea went all over the table")? Each of its parts (cut as a
    quantity's clause is, ``QUANTITY_CLAUSE_BREAK``: "you missed the plate, put the bowl on
    it" asks) has no request (``clauses.is_request``) and a past form (``tells_the_past``).
    Without WordNet no clause is."""
    if wordnet is None:
        return False
    parts = [part for part in QUANTITY_CLAUSE_BREAK.split(clause) if words(part)]
    return bool(parts) and all(_tells_what_was_done(part, wordnet) for part in parts)


def _tells_what_was_done(part: str, wordnet) -> bool:
    return not is_request(part, wordnet) and tells_the_past(wordnet, words(part))


def tells_the_past(wordnet, tokens: Sequence[str]) -> bool:
    """Does a clause of these tokens tell of the past? A past form by WordNet (``_past_form``:
    was/were/had/did, or an inflected verb with no other reading: "went", "carried"), or an
    inflected verb form right after a subject pronoun, an adverb between or not ("you raised
    it", "you nearly lifted it", "it tipped"): after its subject a word that also reads as an
    adjective ("raised", "lifted", "held") is the verb."""
    for i, token in enumerate(tokens):
        if _past_form(wordnet, token):
            return True
        before = [t for t in tokens[max(0, i - 2):i]]
        if before and (before[-1] in SUBJECT_PRONOUNS or (
                len(before) == 2 and before[0] in SUBJECT_PRONOUNS and _adverb_only(wordnet, before[1]))) \
                and _inflected_verb(wordnet, token):
            return True
    return False


@lru_cache(maxsize=4096)
def _inflected_verb(wordnet, token: str) -> bool:
    """An inflected verb form of another base, not a present or progressive one ("raised",
    "held", "tipped"; not "moves", "going")."""
    return not token.endswith(("s", "ing")) and token not in STOP_WORDS and _other_verb_base(wordnet, token)


@lru_cache(maxsize=4096)
def _adverb_only(wordnet, token: str) -> bool:
    """A word WordNet reads only as an adverb ("nearly", "almost", "really")."""
    try:
        senses = wordnet.synsets(token)
    except Exception:  # noqa: BLE001
        return False
    return bool(senses) and all(s.pos() == "r" for s in senses)


@lru_cache(maxsize=4096)
def _past_form(wordnet, token: str) -> bool:
    if token in PAST_AUXILIARIES:
        return True
    if token.endswith(("s", "ing")):
        return False  # present and progressive forms ("is", "moves", "going")
    try:
        base = wordnet.morphy(token, "v")
        # an inflected verb form with no other reading ("went", "lifted", "held"; not
        # "left", "rose" or "ground", which also name things)
        return base is not None and base != token and all(s.pos() == "v" for s in wordnet.synsets(token))
    except Exception:  # noqa: BLE001 - no WordNet answer: not a past form
        return False


def _bound_words_after(text: str, quantities) -> frozenset[int]:
    """Token positions of the words that say a quantity's bound right after it ("20 cm a
    second tops", "a foot or more": ``quantities.bound_after_length``)."""
    out: set[int] = set()
    for q in quantities:
        if q.bound is None:
            continue
        at = len(words(text[:q.span[1]]))
        out.update(range(at, at + bound_after_length(words(text[q.span[1]:])[:3])))
    return frozenset(out)


def _after_measures(state: DialogueState, text: str, tokens: Sequence[str], quantities) -> frozenset[int]:
    """Token positions right after a quantity ("15 cm") or a unit of one of the domain's
    lifted types ("a few centimetres"): where a measure's direction goes."""
    out = {len(words(text[:q.span[1]])) for q in quantities}
    units = tuple(sorted({t.unit for t in state.domain.types.values() if t.lifted and t.unit}))
    for i, token in enumerate(tokens):
        if _is_unit(token, units):
            out.add(i + 1)
    return frozenset(out)


@lru_cache(maxsize=4096)
def _is_unit(token: str, units: tuple[str, ...]) -> bool:
    """Is ``token`` a unit of one of ``units``' quantities ("centimetres", "inches")?
    Short and function words are not ("in", "a", "s" are units to pint)."""
    if len(token) < 2 or token in STOP_WORDS:
        return False
    from parsec_tui.core.units import may_be_unit_of

    if not may_be_unit_of(token, units):  # told without loading pint
        return False
    return _pint_reads_unit(token, units)


def _pint_reads_unit(token: str, units: tuple[str, ...]) -> bool:
    """pint's own answer to ``_is_unit`` (loads pint)."""
    from parsec_tui.core.units import pint_registry

    registry = pint_registry()
    try:
        unit = registry.parse_units(token)
    except Exception:  # noqa: BLE001 - not a unit pint knows
        return False
    for si in units:
        try:
            reference = registry.parse_units({"deg": "degree"}.get(si, si))
        except Exception:  # noqa: BLE001
            continue
        if reference.dimensionality:
            if unit.dimensionality == reference.dimensionality:
                return True
        elif unit == reference:  # an angle: pint's degree is dimensionless, so only the degree itself
            return True
    return False


def _mention(scorer, v: float) -> float:
    """A WordNet similarity as a mention probability: 1 for an exact word, falling to 0
    at the scorer's threshold (below which it already counts nothing), so that a
    similarity just above it ("safe" ~ bowl 0.82) is a faint mention, not a strong one."""
    if v >= 1.0 or scorer is None or v <= 0.0:
        return v
    t = getattr(scorer, "threshold", 0.0)
    return max(0.0, (v - t) / (1.0 - t)) if t < 1.0 else v


def _explained_away(domain: Domain, scores: ElementScores, scorer=None) -> dict[str, float]:
    """One word names one thing. The scorer already gives a word only to the values it
    names best (its default rule): "cup" scores the cup, not the bowl it resembles. What
    is left here is a tie: a word that exactly names several values ("arm": the robot arm,
    Alex's arms) goes to the one the rest of the sentence also names ("robot arm").
    With a scorer that lets every element score (``assign="all"``, kept for the study),
    a word's similarity to the siblings of the value it names exactly is discounted here."""
    by_word: dict[str, list[str]] = {}
    for element, word in scores.evidence.items():
        if element in domain.values and not domain.types[domain.values[element].type].lifted:
            by_word.setdefault(word, []).append(element)
    values = dict(scores.values)
    explains_away = getattr(scorer, "assign", "all") != "all"
    if scorer is not None:
        # A word that exactly names several values ("arm": the robot arm, Alex's arms)
        # goes to the one the rest of the sentence also names ("robot arm").
        support: dict[str, int] = {}
        exact_by_token = []
        for token in scores.tokens:
            forms = scorer.lemmas(token)
            hits = [name for name, value in domain.values.items()
                    if not domain.types[value.type].lifted and forms & value.exact]
            exact_by_token.append(hits)
            for name in hits:
                support[name] = support.get(name, 0) + 1
        for hits in exact_by_token:
            if len(hits) > 1:
                most = max(support[h] for h in hits)
                for h in hits:
                    if support[h] < most and values.get(h, 0.0) >= 1.0:
                        values[h] = 0.0 if explains_away else support[h] / most
    if explains_away:
        return values
    for word, elements in by_word.items():
        best = max(values[e] for e in elements)
        for e in elements:
            if values[e] < best:
                values[e] *= 1.0 - best
    return values
