"""The Bayesian questioner: a posterior over leaves, questions by
expected information gain, values read from the sentence, several constraints at once.

Registered methods
------------------
* ``eig``        posterior over leaves + expected-information-gain questions + proposal
                 stop rule; values from the sentence are confirmed inside the leaf question;
                 failure-grounded when a Grounding is given; corrections and "not sure".
* ``eig-robust`` ``eig`` that accepts a proposal only at posterior ≥ 0.97 (noisy users).
* ``eig-multi``  ``eig``, then each further clause of the explanation ("... and stay away
                 from my head") is searched for its own constraint, with a "nothing more"
                 hypothesis that ends the search after one "no"; a sentence more likely
                 than not naming two fixes is first asked as one question
                 (``_whole_reading``: "So: ..., and .... Both right?").

The model (documented here because the numbers depend on it)
------------------------------------------------------------
Hypotheses are the leaves l (fully parameterised constraints). The posterior is

    P(l | E, G, A) ∝ P(E | l) · P(G | l) · Π_t P(a_t | q_t, l)

* Explanation E (semantic likelihood). A leaf's *components* are its predicate (the
  function, merged with its lifted type: "upright"/"tilt" both speak for the predicate)
  and each discrete argument. Each component of the intended constraint is mentioned
  with probability θ; any other element is mentioned spuriously with probability φ.
  The feedback scorer's v ∈ [0, 1] is read as the probability that the explanation
  mentions the element, so a component contributes the ratio
        r(v) = (θ·v + (1-θ)(1-v)) / (φ·v + (1-φ)(1-v)),
  which rewards mentioned components (r(1) = θ/φ) and mildly penalises unmentioned ones
  (r(0) = (1-θ)/(1-φ) < 1: an Occam factor against many-parameter leaves). Pronouns
  are weaker mentions than nouns (v halved), a possessive before a matched noun
  ("my coffee") is a modifier (v quartered). A quantity in the sentence is a mention
  of its lifted type, and its bound ("at least" vs "within") agrees or disagrees with
  the predicate's bound (min_distance is a minimum, max_* and upright a maximum). For
  two same-typed arguments of an asymmetric relation, English puts the figure before
  the relation word and the ground after it ("the cup over the bowl"), which orders them.
* Grounding G (failure evidence). If l is the fix, the failed plan violates it, up to a
  grounding error ε. Evidence about the other leaves does not depend on which one is
  intended, so only l's own predicate matters: a violated leaf gets (1-ε)/q, a satisfied
  one ε/(1-q), where q is the fraction of evaluated leaves the failed plan violates.
  Likewise the feasibility screen (``planning.feasibility``: each candidate
  re-planned alone): a leaf the robot cannot satisfy while doing its skill gets ε_f/(1-r), one it
  can (1-ε_f)/r. This evidence chooses among the instances of each kind of fix rather
  than shrinking the kind (``sensible_instance_prior``).
* Answers A. The user answers truthfully with probability 1-η (yes iff the node is part
  of l, as the simulated user and Algorithm 2 define relevance, or a leaf that gives l through
  a whole, ``core.grounding.gives``: "Should the robot arm stay away from Alex?" is a yes when
  l keeps it from Alex's head); leaves the scene makes one
  fix (``core.grounding.one_fix``: the held thing's speed and the hand's) keep their own
  answers but are proposed and accepted as one (their mass together); "not sure" has the same
  likelihood under every leaf, so it changes nothing; a correction is a "no" to the node
  plus a new explanation weighed like E.

What I noticed (``noticed.py``): when the explanation names no relation or quantity and
the posterior is not yet sure enough to propose, the first question is one CHOICE
question listing what the failed plan measured as likely wrong (one option per
relation, the most likely instance, and "something else"); the chosen option is a yes
to its leaf, "something else" a no to each listed one. It counts as one question
(``Outcome.choice_questions``), apart from the yes/no questions.

Question choice: the node (type, combination or leaf) with the largest expected
information gain H(P(yes)) - H(η) over the posterior. Stop rule: when the top leaf has
posterior ≥ PROPOSE, ask it (the proposal is a leaf question and counts as a yes/no
question); a "yes" that lifts it to ≥ ACCEPT ends the dialogue. Because no answer prunes
anything, a noisy "no" can be undone: a contradicted branch regains mass and is re-asked
(each node at most MAX_ASKS times).
"""

from __future__ import annotations

from __future__ import annotations

import logging
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.methods.base import QueryMethod, Run
from parsec_tui.core.methods.eig.evidence import PRONOUN_WEIGHT, Evidence, _own_things, clause_spans, evidence_from, \
    explained_by, is_report
from parsec_tui.core.grounding import fix_classes, gives, giving_keys, violation_probability
from parsec_tui.core.methods.eig.model import LeafModel, grounding_log_likelihood, leaf_log_likelihood, \
    one_fix_prior, sensible_instance_prior, with_fixes
from parsec_tui.core.methods.eig.noticed import apply_choice, noticed_question
from parsec_tui.core.methods.eig.search import ACCEPT, MAX_ASKS, USER_PRIOR, Search, correct, ranking, \
    run_search
from parsec_tui.core.methods.eig.values import leaf_question, value_from_sentence
from parsec_tui.core.methods.eig.clauses import MODALS, OPENERS, is_request  # noqa: F401 - re-exported
from parsec_tui.core.state import DialogueState
from parsec_tui.core.text import DETERMINERS, FURTHER_REQUEST_BREAK, OBJECT_PRONOUNS, POSSESSIVES, STOP_WORDS, words
from parsec_tui.core.tree import covers
from parsec_tui.core.turns import YES_NO, Question
from parsec_tui.logs import record

log = logging.getLogger(__name__)

USER_PRIOR_ROBUST = np.array([0.8, 0.2])  # eig-robust expects more careless answers
ACCEPT_ROBUST = 0.97  # eig-robust: for users whose answers may be wrong
CLAUSE_BUDGET = 2  # questions at most for each further clause of eig-multi
WHOLE_CANDIDATES = 40  # the likeliest leaves whose pairs may be the sentence's whole reading


class _PosteriorMethod(QueryMethod):
    uses_grounding = True  # the posterior weighs the failed plan and the feasibility check
    multi = False
    accept = ACCEPT
    # A careful user is never asked the same thing twice (the engine's promise);
    # eig-robust, for unreliable answers, re-asks contradicted ones up to MAX_ASKS times.
    reask_only_contradicted = True
    max_asks = 1
    user_prior = USER_PRIOR

    def run(self, state: DialogueState, explanation: str) -> Run:
        model = LeafModel.of(state.tree)
        # leaves that are one repair in this scene (the held thing's speed and the hand's)
        # are proposed and accepted together, and weigh as one in the prior
        model = with_fixes(model, fix_classes(state.grounding, state.domain, model.constraints))
        learned = state.lexicon.learned(state.domain) if state.lexicon is not None else {}
        # a later round (constraints in force): what is in force explains the words that named it
        in_force = [state.tree.by_key[k].constraint for k in sorted(state.excluded) if k in state.tree.by_key]
        told = _told_of_the_fix(state, model, in_force)
        ev = explained_by(state, explanation, in_force, learned, scores=state.scores, told=told)
        words = leaf_log_likelihood(model, state.domain, ev)
        _focus_on_words(state, model, words)

        def values_for(constraint: Constraint):
            return value_from_sentence(state, ev, constraint)

        ground, verdicts = grounding_log_likelihood(model, state, ev, values_for)
        prior = one_fix_prior(model, sensible_instance_prior(model, ground))
        log_post = prior + words
        # what is in force, and what it gives through a whole (the arm kept from Alex keeps it
        # from his head), is not asked for again
        given = _given_by(state.domain, model, in_force)
        search = Search(state, model, ev, log_post, exclude=set(state.excluded) | given,
                        accept=self.accept, user_prior=np.array(self.user_prior),
                        reask_only_contradicted=self.reask_only_contradicted, max_asks=self.max_asks)
        _hear_earlier_answers(state, search, in_force)
        state.leaf_ranking = ranking(search)
        _focus(state)
        if not _names_a_predicate(ev):
            # the explanation names no relation or quantity: ask what went wrong from
            # what the failed plan measured, in one choice question
            noticed = noticed_question(state, search, verdicts)
            if noticed is not None:
                answer = yield from state.pose(noticed)
                apply_choice(state, search, noticed, answer)
        clauses = self._clauses(state, model, explanation, in_force, learned, told) if self.multi else []
        wordnet = state.scorer.wn if state.scorer is not None else None

        def clause_search(clause_ev: Evidence, clause_log: np.ndarray, found: Sequence[Constraint],
                          refused: Sequence[int]) -> Search | None:
            """The search for a further clause's own constraint once ``found`` are agreed
            on, or None when the clause asks for nothing more."""
            done = _one_fix_with(model, found) | set(state.excluded) | _given_by(state.domain, model, found)
            likeliest = max((j for j, c in enumerate(model.constraints) if c.key not in done),
                            key=lambda j: clause_log[j], default=None)
            reading = model.constraints[likeliest] if likeliest is not None else None
            if not _names_a_relation(clause_ev) or not asks_for_more(state.domain, clause_ev, found, wordnet,
                                                                      reading):
                return None
            clause_log = clause_log + prior
            # "nothing more" is a priori as likely as all the clause's open leaves together when
            # the clause asks for a predicate outright (else as likely as they are after its
            # words), and a clause gets a few questions at most: it is an offer, not a new search
            none_log = nothing_more_log(model, prior, done) if names_a_fix_outright(clause_ev, wordnet) \
                else float(np.logaddexp.reduce(clause_log))
            more = Search(state, model, clause_ev, clause_log, none_log=none_log,
                          exclude=done, found=list(found),
                          budget=CLAUSE_BUDGET, accept=self.accept, user_prior=np.array(self.user_prior),
                          max_asks=self.max_asks)
            more.heard(refused)  # what the person already refused stays refused
            return more

        def further(first: Constraint):
            """The clauses after the one that best explains ``first`` (that one is done), by index."""
            if not clauses:
                return []
            j_first = next(j for j, c in enumerate(model.constraints) if c.key == first.key)
            explained = explaining_clause([log for _, log in clauses], j_first)
            return [(k, *c) for k, c in enumerate(clauses) if k != explained]

        found: list[Constraint] = []
        reading = self._whole_reading(state, model, explanation, search, clauses, wordnet, learned) \
            if clauses and not in_force and not state.heard else None
        order = reading.both() if reading is not None else None
        if reading is not None:
            # the first fix is searched for as any fix the sentence asks for, one or one of two
            either = reading.either()
            at = np.isfinite(either)
            search.log_post = search.log_post.copy()
            search.log_post[at] = either[at] + reading.norm
        if order is not None:
            parts = tuple(leaf_question(state, model.leaves[j], *values_for(model.constraints[j])) for j in order)
            # a part whose limit the failed run keeps is one a person would correct: asked alone
            if not any(q.keeps_limit_already for q in parts):
                question = whole_question(state, parts)
                answer = yield from state.pose(question)
                values = answer.part_values or (None,) * len(parts)
                for j, part, verdict, value in zip(order, parts, question.verdicts(answer), values):
                    if verdict:  # what the answer says of this part, as if it were asked alone
                        node = model.leaves[j]
                        search.update(node, verdict)
                        key = search.key(node)
                        search.asks[key] = search.asks.get(key, 0) + 1
                        search.said[key] = verdict
                    if verdict == "yes":
                        found.append(part.proposed if value is None else
                                     part.proposed.with_value(part.lifted_type, value))
                if answer.kind == "correction":  # its words are heard; which part they reject is not known
                    correct(state, search, model.leaves[order[0]], answer, refuse=False)
                # a plain no says one at least is wrong, not which: the search goes on as if
                # it had not been asked (the parts may be proposed one at a time)
        if not found:
            first = yield from run_search(state, search, values_for)
            if first is None:
                return None
            found.append(first)
        first = found[0]
        refused = search.refused
        if self.multi:
            for _, clause_ev, clause_log in further(first):
                # the clause heard with what is found in force, as a later round hears a
                # sentence (``explained_by``): a piece of it that names only a fix found ("you
                # got way too close to Alex's face, keep the cup upright") speaks for no other
                clause_ev = explained_by(state, clause_ev.text, [*in_force, *found], learned, told=told)
                clause_log = leaf_log_likelihood(model, state.domain, clause_ev)
                more = clause_search(clause_ev, clause_log, found, refused)
                if more is None:
                    continue

                def clause_values(constraint: Constraint, _ev=clause_ev):
                    return value_from_sentence(state, _ev, constraint)

                state.leaf_ranking = ranking(more)
                extra = yield from run_search(state, more, clause_values)
                refused = more.refused
                if extra is not None:
                    found.append(extra)
        resolved = []
        for constraint in found:
            if not constraint.is_resolved(state.domain):
                constraint = yield from state.resolve(constraint)
            resolved.append(constraint)
        if state.lexicon is not None and ev.unknown:
            for word, element, scene_specific in words_to_teach(state.domain, state.scorer, ev, resolved):
                state.lexicon.teach(state.domain, [word], [element], scene_specific=scene_specific)
        return resolved



    def _whole_reading(self, state: DialogueState, model: LeafModel, explanation: str, search: Search,
                       clauses, wordnet, learned) -> "Reading | None":
        """The sentence read as one fix or as two (``Reading``), or None when it has no
        reading as two.

        The hypotheses are the leaves (one fix, the sentence's words gathered for it) and
        the pairs of leaves that are different fixes (two), half the prior mass each: a
        sentence with a further clause says as often that one more thing is wrong as that
        nothing more is (the further clauses' "nothing more", ``clause_search``). A pair's
        prior is its two leaves' (normalised over the pairs); its likelihood is that of the
        sentence said in pieces (its clauses, ``pieces_of``), some asking for one fix and
        the rest for the other (every such sharing out alike): the words of a
        piece speak for its own fix, so "keep the cup upright and keep the arm away from
        Alex" reads the cup with the tilt, not with the distance. A pair is a reading only
        when each of its leaves is what a further clause asks for beside the other
        (``asks_for_more``, as eig-multi would search it)."""
        log_post = search.log_post.copy()
        log_post[search.excluded_mask] = -np.inf
        prior = log_post - leaf_log_likelihood(model, state.domain, search.ev)
        finite = np.isfinite(prior)
        if not finite.any():
            return None
        norm = np.logaddexp.reduce(prior[finite])
        prior = prior - norm
        pairs_norm = math.log(max((1.0 - float((np.exp(prior[finite]) ** 2).sum())) / 2.0, 1e-300))
        single = log_post - norm  # log P(l) P(E | l), the prior normalised
        classes = model.classes if model.classes is not None else np.arange(len(prior))
        spans = pieces_of(explanation)
        if len(spans) < 2:
            return None
        pieces = [_with_understood_subject(state, evidence_from(state, explanation[a:b], None, learned), wordnet)
                  for a, b in spans]
        offsets = [len(words(explanation[:a])) for a, _ in spans]
        # the pieces the first-said fix is given (the first piece always): with the pair's
        # other order, every way of sharing the pieces out between the two, each alike
        groups = [g for g in piece_groups(len(pieces)) if 0 in g]
        readings = []  # per sharing out: (the first fix's candidates, the other's, their log scores)
        for first_group in groups:
            rest_group = tuple(k for k in range(len(pieces)) if k not in first_group)
            first = prior + leaf_log_likelihood(model, state.domain, joined_evidence(pieces, offsets, first_group))
            rest = prior + leaf_log_likelihood(model, state.domain, joined_evidence(pieces, offsets, rest_group))
            a = np.array([j for j in np.argsort(-first)[:WHOLE_CANDIDATES] if np.isfinite(first[j])], dtype=np.int64)
            b = np.array([j for j in np.argsort(-rest)[:WHOLE_CANDIDATES] if np.isfinite(rest[j])], dtype=np.int64)
            readings.append((a, b, first[a][:, None] + rest[b][None, :] - pairs_norm - math.log(2 * len(groups))))
        # every candidate pair's score summed over the sharings out, as one matrix over the
        # candidates (first-said fix by row): the pairs that are one fix, or where one gives the
        # other through a whole, are no two fixes
        cand = np.unique(np.concatenate([np.concatenate([a, b]) for a, b, _ in readings]))
        at = {int(j): n for n, j in enumerate(cand)}
        gives_other = np.zeros((len(cand), len(cand)), dtype=bool)
        by_key = state.tree.by_key
        for n, j in enumerate(cand):
            for key in giving_keys(state.domain, model.constraints[int(j)]):
                node = by_key.get(key)
                m = at.get(model.index.get(node.id, -1)) if node is not None else None
                if m is not None:
                    gives_other[n, m] = gives_other[m, n] = True
        no_pair = (classes[cand][:, None] == classes[cand][None, :]) | gives_other
        score = np.full((len(cand), len(cand)), -np.inf)
        for a, b, pair_score in readings:
            rows, cols = np.array([at[int(j)] for j in a], dtype=np.int64), np.array([at[int(j)] for j in b], dtype=np.int64)
            block = np.where(no_pair[np.ix_(rows, cols)], -np.inf, pair_score)
            score[np.ix_(rows, cols)] = np.logaddexp(score[np.ix_(rows, cols)], block)
        # a pair either way round is one reading; said in the order of its likelier sharing out
        both = np.logaddexp(score, score.T)
        i_idx, j_idx = np.nonzero(np.triu(np.isfinite(both), 1))
        if not len(i_idx):
            return None
        pair_scores: dict[tuple[int, int], float] = {}
        order_of: dict[tuple[int, int], tuple[int, int]] = {}
        for m, n in zip(i_idx, j_idx):
            i, j = int(cand[m]), int(cand[n])
            key = (min(i, j), max(i, j))
            pair_scores[key] = float(both[m, n])
            order_of[key] = (i, j) if score[m, n] >= score[n, m] else (j, i)
        keys = sorted(pair_scores, key=lambda k: -pair_scores[k])
        # a pair no clause asks for is no reading: not a hypothesis
        keys = [k for k in keys[:WHOLE_CANDIDATES] if self._asks_for_both(state, model, clauses, *k, wordnet)]
        if not keys:
            return None
        # what a person who wants a pair says yes to: the pair asked, or one it gives through
        # its wholes or is one fix with, part by part ("keep the arm from Alex" is a yes for
        # the arm kept from Alex's head), as a proposal is accepted (``Search.satisfied``)
        def covered_by(asked: int) -> set[int]:
            asked_key = model.constraints[asked].key
            return {int(j) for j in cand if classes[int(j)] == classes[asked]
                    or asked_key in giving_keys(state.domain, model.constraints[int(j)])}
        covers = {}
        for k in keys:
            i, j = k
            by_i, by_j = covered_by(i), covered_by(j)
            covers[k] = float(np.logaddexp.reduce([pair_scores[m] for m in keys
                                                   if (m[0] in by_i and m[1] in by_j) or (m[0] in by_j and m[1] in by_i)]))
        return Reading(single, {k: pair_scores[k] for k in keys}, {k: order_of[k] for k in keys}, float(norm), covers)

    @staticmethod
    def _asks_for_both(state: DialogueState, model: LeafModel, clauses, i: int, j: int, wordnet) -> bool:
        """Is each of the two asked for beside the other, by a further clause than the one
        that best explains the other? ("the trajectory goes over the shelf; keep the cup
        below it": the report asks for nothing beside the request, so "above" and "below"
        are no two fixes). A clause asks for the other when it names the other's predicate or
        a quantity of its kind (``_names_its_predicate``: "keep it away from the bowl" asks
        for a distance, not for the cup kept close to the bowl), places two things with a
        relation word (``Evidence.placed``), or names every thing the other relates, two or more ("put the bowl
        on the plate": "on" is no word of above, yet the clause is about the bowl and the
        plate together; the sentence's pieces say which relation), unless it only tells what
        the robot did with them (``evidence.is_report``: "you carried the mug above the bowl")."""
        def asks(a: int, b: int) -> bool:
            first, other = model.constraints[a], model.constraints[b]
            explained = max(range(len(clauses)), key=lambda k: clauses[k][1][a] - clauses[k][1].max())
            return any(k != explained
                       and (_names_its_predicate(state.domain, clause_ev, other) or bool(clause_ev.placed)
                            or (_names_its_things(state.domain, clause_ev, other)
                                and not is_report(clause_ev.text, wordnet)))
                       and asks_for_more(state.domain, clause_ev, [first], wordnet, other)
                       for k, (clause_ev, _) in enumerate(clauses))
        return asks(i, j) and asks(j, i)

    @staticmethod
    def _clauses(state: DialogueState, model: LeafModel, explanation: str, in_force: Sequence[Constraint],
                 learned, told=None) -> list[tuple[Evidence, np.ndarray]]:
        """eig-multi's further clauses of the explanation, each with its evidence and
        log P(clause | leaf); in a later round a clause that names only a fix in force is heard,
        and so is one that tells of the fault repaired (``told``, ``_told_of_the_fix``)."""
        out = []
        for clause in further_clauses(explanation):
            clause_ev = explained_by(state, clause, in_force, learned, told=told)
            if in_force and not _says_anything(clause_ev):
                continue  # the clause named a fix in force and nothing more: it is heard
            out.append((clause_ev, leaf_log_likelihood(model, state.domain, clause_ev)))
        return out


@dataclass(frozen=True)
class Reading:
    """The sentence read as one fix or as two (``_PosteriorMethod._whole_reading``): per
    leaf log P(l) P(E | l), the prior normalised; per pair of leaves (hypothesis indices,
    the lower first) the log score of the two being the sentence's fixes, on the same
    scale (each kind of reading half the prior mass), and the order the sentence says them."""

    single: np.ndarray
    pairs: dict[tuple[int, int], float]
    order: dict[tuple[int, int], tuple[int, int]]
    norm: float  # what the prior was normalised by (the search's scale is single + norm)
    # per pair, the log score of the pairs a person says yes to it for (itself, and those it
    # gives through a whole or is one fix with, part by part); None: the pair alone
    covers: dict[tuple[int, int], float] | None = None

    def both(self) -> tuple[int, int] | None:
        """The pair to ask as one question: when a yes to both parts is more likely than
        not (a yes saves a question at least, a no costs one; the search then goes on as if
        it had not been asked), the two in the order said, else None."""
        total = np.logaddexp(np.logaddexp.reduce(self.single[np.isfinite(self.single)]),
                             np.logaddexp.reduce(np.array(list(self.pairs.values()))))
        top = max(self.pairs, key=lambda k: self.pairs[k])
        yes = self.covers[top] if self.covers is not None else self.pairs[top]
        if yes - total <= math.log(0.5):
            return None
        return self.order[top]

    def either(self) -> np.ndarray:
        """Per leaf, log P(it is a fix the sentence asks for): its reading alone and every
        pair it is in. A pair binds each fix's words to the clauses it is said in, so a
        word of one clause ("you spilled the tea") does not speak for another's fix ("and
        nearly hit Alex in the face") as it does when one fix gathers the whole sentence's
        words; a fix said across the clauses ("the cup went too high and too fast": the cup
        is the second clause's subject too) keeps its reading alone."""
        out = self.single.copy()
        for (i, j), score in self.pairs.items():
            out[i] = np.logaddexp(out[i], score)
            out[j] = np.logaddexp(out[j], score)
        return out


def whole_question(state: DialogueState, parts: Sequence[Question]) -> Question:
    """One yes/no question proposing each part's constraint, with the values read."""
    said = ", and ".join(q.proposed.render(state.domain) for q in parts)
    first = parts[0]
    return Question(YES_NO, f"So: {said}. Both right?", first.node, parts=tuple(parts))


def _hear_earlier_answers(state: DialogueState, search: Search, in_force: Sequence[Constraint]) -> None:
    """What the person answered in the session's earlier dialogues still holds (a later
    round: ``state.heard``). A "no" says the node is part of no constraint they want, so it
    is not asked again (``Search.heard``). A "yes" to a node that no constraint in force is
    under says a constraint they want is still missing there ("is it about a person?" yes,
    and then the cup's tilt was found); a "yes" that a fix in force explains says nothing
    of what is left."""
    if not state.heard:
        return
    search.heard([node_id for node_id, kind in state.heard if kind == "no"])
    done = _one_fix_with(search.model, in_force)  # a leaf one fix with one in force is explained too
    for node_id, kind in state.heard:
        node = state.tree.nodes[node_id]
        if kind != "yes" or any(_under(state.domain, node, c) for c in in_force) or \
                (node.constraint is not None and node.constraint.key in done):
            continue
        search.update(node, "yes")
        key = search.key(node)
        search.asks[key] = search.asks.get(key, 0) + 1
        search.said[key] = "yes"


def _told_of_the_fix(state: DialogueState, model: LeafModel, in_force: Sequence[Constraint]):
    """In a later round, does a clause tell of the fault the fix in force repaired? A person
    explains again because something still goes wrong; a clause that reports what went
    wrong (no request, ``is_request``, naming a relation or a quantity: "the tea went all
    over the table", "the water almost spilled") while what it reports is most likely no
    longer so in the plan in force (its reading by its own words, the fixes in force and
    what they give left out, weighed by ``violation_probability`` on that plan: the cup is
    kept over the table, the still cup is not tipped) tells how the repaired fault showed,
    not what is left, and is heard as one the fix in force explains (``explained_by``). A
    report of what the plan in force still does ("you came way too close to Alex's face"
    while the arm still passes his face) keeps its words. Returns the test for
    ``explained_by``'s ``told``, or None outside a later round (or with no plan to read)."""
    if not in_force or state.grounding is None:
        return None
    domain = state.domain
    wordnet = state.scorer.wn if state.scorer is not None else None
    prior = one_fix_prior(model, sensible_instance_prior(model, np.zeros(len(model.constraints))))
    done = _one_fix_with(model, in_force) | _given_by(domain, model, in_force)
    open_leaves = np.array([c.key not in done for c in model.constraints])
    violation: dict[int, float | None] = {}

    def told(text: str, ev: Evidence) -> bool:
        if ev.reported:  # the report's own relation, which its reading otherwise takes away
            scores = list(ev.function_scores)
            for k, (v, at) in ev.reported.items():
                if v > scores[k][0]:
                    scores[k] = (v, at)
            ev = replace(ev, function_scores=scores)
        if not _names_a_predicate(ev) or is_request(text, wordnet):
            return False
        log_p = np.where(open_leaves, prior + leaf_log_likelihood(model, domain, ev), -np.inf)
        if not np.isfinite(log_p).any():
            return False
        p = np.exp(log_p - log_p.max())
        mass = weight = 0.0
        for j in np.argsort(-p)[:WHOLE_CANDIDATES]:
            if j not in violation:
                violation[j] = violation_probability(state.grounding, domain, model.constraints[j])
            if violation[j] is not None:
                mass += p[j] * violation[j]
                weight += p[j]
        return weight > 0 and mass / weight < 0.5

    return told


def _under(domain, node, constraint: Constraint) -> bool:
    """Is a "yes" to ``node`` true when ``constraint`` is wanted (the model's relevance)? A
    leaf that gives it through a whole (``core.grounding.gives``) is."""
    if node.constraint is not None:
        return gives(domain, node.constraint, constraint)
    return covers(node, constraint)


def nothing_more_log(model: LeafModel, prior: np.ndarray, done: set[str]) -> float:
    """The log score of a further clause's "nothing more" (it restates what is found, or asks
    for nothing), on the scale of the clause search's leaves (log prior + log P(clause | leaf),
    the likelihood relative to a clause whose every mention is spurious). A further clause is
    a priori as likely to ask for one more fix as for nothing more: "nothing more" gets the
    prior mass of the leaves the clause may still ask for together, and its own likelihood is
    the spurious one (a ratio of 1), so the clause's words weigh as evidence between the two:
    "... and way too fast" after a distance is found makes a speed likelier than nothing more,
    a clause whose words say nothing of any open leaf leaves the two even. Until session 15
    "nothing more" got the leaves' mass after the clause's words, so that however plainly a
    clause named a fix it stayed at one half, and its search asked the kind ("is it about a
    speed?") before proposing the fix.

    Only for a clause that names a fix outright (``names_a_fix_outright``); any other keeps
    "nothing more" as likely as the leaves after its words (``clause_search``)."""
    open_leaves = np.array([c.key not in done for c in model.constraints], dtype=bool)
    finite = open_leaves & np.isfinite(prior)
    if not finite.any():
        return float(np.logaddexp.reduce(prior[np.isfinite(prior)])) if np.isfinite(prior).any() else 0.0
    return float(np.logaddexp.reduce(prior[finite]))


def explaining_clause(clause_logs: Sequence[np.ndarray], j: int) -> int:
    """Which clause explains leaf ``j`` best: the one where it comes nearest the clause's own
    best reading, among the clauses whose words speak for it at all (log P(clause | leaf)
    above a clause of spurious words, 0). A clause that names nothing of it ("..., and his
    sleeve") has every leaf about as near its best, and was read as the one that explained
    the fix found, which left the clause that asked for it to be searched again (session 15:
    unseen10's "carry the bouquet level next time please, the water went all over the desk and
    his sleve" 4 -> 3). With no clause for it, the nearest of all, as before."""
    candidates = [k for k, log in enumerate(clause_logs) if log[j] > 0.0] or list(range(len(clause_logs)))
    return max(candidates, key=lambda k: clause_logs[k][j] - clause_logs[k].max())


def names_a_fix_outright(ev: Evidence, wordnet=None) -> bool:
    """Does a further clause name a predicate (``_names_a_predicate``: a relation or quantity
    word, a quantity, a relation forbidden) without telling what the robot did
    (``evidence.is_report``)? "... and way too fast", "keep it away from the laptop" do; "his
    sleeve" names things only, and "the water went all over the desk" is a report, which of
    the fault found names the places it showed at: under "nothing more" their words are no
    spurious mentions, so they are no evidence against it."""
    return _names_a_predicate(ev) and not is_report(ev.text, wordnet)


def _given_by(domain, model: LeafModel, found: Sequence[Constraint]) -> set[str]:
    """The keys of the leaves ``found`` gives through a whole (``core.grounding.gives``): a
    person who has the arm kept from Alex has it kept from his head, so that is no further fix."""
    keys = {c.key for c in found}
    return {c.key for c in model.constraints if keys & set(giving_keys(domain, c))} if keys else set()


def _one_fix_with(model: LeafModel, found: Sequence[Constraint]) -> set[str]:
    """The keys of the leaves that are one fix with a constraint found (``with_fixes``)."""
    keys = {c.key for c in found}
    if model.classes is None:
        return keys
    reps = {int(model.classes[j]) for j, c in enumerate(model.constraints) if c.key in keys}
    return keys | {c.key for j, c in enumerate(model.constraints) if int(model.classes[j]) in reps}


FOCUS = 24  # the leaves a running feasibility check is asked to plan next


def _focus(state: DialogueState) -> None:
    """Tell the grounding which leaves the posterior ranks highest (optional: a running
    feasibility check plans those next, so the verdicts this dialogue needs come first)."""
    focus = getattr(state.grounding, "focus", None)
    if callable(focus) and state.leaf_ranking is not None:
        try:
            focus([node.constraint for node, _ in state.leaf_ranking()[:FOCUS]])
        except Exception as exc:  # noqa: BLE001 - a focus that fails only leaves the check's order
            record(log, "grounding focus", exc)


def _focus_on_words(state: DialogueState, model: LeafModel, words: np.ndarray) -> None:
    """A first focus from the words alone, before the failed plan's evidence is weighed
    (``_focus`` follows with the posterior): with a check still running, that evidence is
    hundreds of questions to the planner process, and the check plans what the sentence
    names meanwhile (a grounding with no check being made ignores it)."""
    focus = getattr(state.grounding, "focus", None)
    if not callable(focus):
        return
    score = words + one_fix_prior(model, sensible_instance_prior(model, np.zeros(len(model.constraints))))
    top = np.argsort(-score, kind="stable")[:FOCUS]
    try:
        focus([model.constraints[j] for j in top])
    except Exception as exc:  # noqa: BLE001 - a focus that fails only leaves the check's order
        record(log, "grounding focus", exc)


MAX_PIECES = 6  # a longer sentence is shared out between two fixes at its first pieces only


def pieces_of(explanation: str) -> list[tuple[int, int]]:
    """The character spans of the pieces a sentence's words are shared out in between two
    fixes: its clauses (``evidence.clause_spans``), at most MAX_PIECES."""
    spans = clause_spans(explanation)
    if len(spans) > MAX_PIECES:
        spans = spans[:MAX_PIECES - 1] + [(spans[MAX_PIECES - 1][0], spans[-1][1])]
    return spans


def piece_groups(n: int) -> list[tuple[int, ...]]:
    """Every way to give some of ``n`` pieces to one fix and the rest to the other: the
    pieces the first fix's words are said in (each non-empty subset but all)."""
    return [tuple(k for k in range(n) if mask >> k & 1) for mask in range(1, 2 ** n - 1)]


def joined_evidence(pieces: Sequence[Evidence], offsets: Sequence[int], group: Sequence[int]) -> Evidence:
    """What the pieces in ``group`` say together: each element and predicate as strongly as
    the strongest of them says it (token positions in the whole sentence), their
    quantities, and a relation negated where it is said."""
    values: dict[str, float] = {}
    positions: dict[str, int] = {}
    n_fn = len(pieces[group[0]].function_scores)
    fn = [(0.0, None)] * n_fn
    quantities, described, negated, said = [], set(), set(), set()
    negated_weight: dict[int, float] = {}
    at_action: set[int] = set()
    grounds: dict[int, frozenset[str]] = {}
    hits: list[list[tuple[int, float]]] = [[] for _ in range(n_fn)]
    for k in group:
        ev, off = pieces[k], offsets[k]
        grounds.update({at + off: ground for at, ground in ev.grounds.items()})
        for i, words_of_fn in enumerate(ev.function_hits):
            hits[i].extend((at + off, v) for at, v in words_of_fn)
        for e, v in ev.values.items():
            if v > values.get(e, -1.0):
                values[e] = v
                if e in ev.positions:
                    positions[e] = ev.positions[e] + off
        for i, (v, where) in enumerate(ev.function_scores):
            if v > fn[i][0]:
                fn[i] = (v, where + off if where is not None else None)
            if v > 0:
                said.add(i)
        described |= {len(quantities) + n for n in ev.described}
        at_action |= {len(quantities) + n for n in ev.at_action}
        quantities.extend(ev.quantities)
        for i in ev.negated:  # the strongest negation said of it in the group
            negated_weight[i] = max(negated_weight.get(i, 0.0) if i in negated else 0.0, ev.negated_weight.get(i, 1.0))
        negated |= set(ev.negated)
    negated_weight = {i: w for i, w in negated_weight.items() if w < 1.0}
    return Evidence(" ".join(pieces[k].text for k in group), values, positions, fn, quantities,
                    negated=frozenset(negated - said), described=frozenset(described), grounds=grounds,
                    function_hits=[tuple(h) for h in hits], negated_weight=negated_weight,
                    at_action=frozenset(at_action))


def _with_understood_subject(state: DialogueState, ev: Evidence, wordnet) -> Evidence:
    """A piece that is an imperative with no object ("stop a foot away from Alex's head", "stay
    at least 30 cm away from Sam") has the one spoken to as its subject, and so as the figure
    of its relation: English's understood "you" (the domain's value whose words hold "you"),
    no stronger a mention than "you" said (``evidence.PRONOUN_WEIGHT``). Read in the two-fix
    reading's pieces, where a piece's figure is otherwise taken from another piece's thing
    ("hold the cup straight, ..., and stop a foot away from Alex's head": the cup's distance)."""
    if wordnet is None:
        return ev
    tokens = words(ev.text)
    k = 0
    while k < len(tokens) and tokens[k] in OPENERS:
        k += 1
    if k >= len(tokens) or not is_request(" ".join(tokens[k:k + 1]), wordnet) or tokens[k] in ("do", "never", "dont", "don"):
        return ev
    quantity_words = {i for q in ev.quantities
                      for i in range(len(words(ev.text[:q.span[0]])), len(words(ev.text[:q.span[1]])))}
    things_at = {at for e, at in ev.positions.items() if ev.values.get(e, 0.0) > 0 and (
        e in state.domain.values or e in state.domain.types) and not _lifted(state.domain, e)}
    after = k + 1
    if after < len(tokens) and after not in quantity_words and (
            tokens[after] in DETERMINERS or tokens[after] in OBJECT_PRONOUNS or tokens[after] in POSSESSIVES
            or after in things_at):
        return ev  # "keep the cup upright": the verb's object is the figure
    addressee = next((name for name, value in state.domain.values.items() if "you" in value.exact), None)
    if addressee is None or ev.values.get(addressee, 0.0) >= PRONOUN_WEIGHT:
        return ev
    values, positions = dict(ev.values), dict(ev.positions)
    values[addressee] = PRONOUN_WEIGHT
    positions[addressee] = k
    return replace(ev, values=values, positions=positions)


def _lifted(domain, element: str) -> bool:
    kind = domain.types[domain.values[element].type] if element in domain.values else domain.types.get(element)
    return kind is not None and kind.lifted


def further_clauses(explanation: str) -> list[str]:
    """The coordinated clauses after the first ("keep it upright and stay away from me")."""
    parts = FURTHER_REQUEST_BREAK.split(explanation)
    parts = [p.strip(" ,.!") for p in parts if p and len(p.split()) >= 2]
    return parts if len(parts) >= 2 else []


def _says_anything(ev: Evidence) -> bool:
    """Does ``ev`` mention any element, predicate or quantity at all?"""
    return any(v > 0 for v in ev.values.values()) or any(v > 0 for v, _ in ev.function_scores) \
        or bool(ev.quantities) or bool(ev.negated)


def _names_a_predicate(ev: Evidence) -> bool:
    """A clause asks for its own constraint only if it names a relation or a quantity."""
    return any(v >= 0.99 for v, _ in ev.function_scores) or bool(ev.quantities) or bool(ev.named_negated())


def _names_its_predicate(domain, ev: Evidence, constraint: Constraint) -> bool:
    """Does a clause name ``constraint``'s predicate: a word of its function's family, its
    relation forbidden, or its kind of quantity (a word or a quantity of that kind) when no
    word names another predicate of that kind ("away" names a minimum distance, not the
    maximum one "distance" alone could be)?"""
    name = constraint.function.name
    lifted = set(constraint.lifted_types(domain))
    named = {fn.name for fn, (v, _) in zip(domain.functions, ev.function_scores) if v >= 0.99}
    if name in named or any(domain.functions[i].name == name for i in ev.named_negated()):
        return True
    same_kind = {fn.name for fn in domain.functions if lifted & {t for t in fn.params if domain.types[t].lifted}}
    kind_said = any(ev.values.get(t, 0.0) >= 0.99 for t in lifted) or any(q.lifted_type in lifted for q in ev.quantities)
    return kind_said and not (named & same_kind)


def _names_a_relation(ev: Evidence) -> bool:
    """Does a further clause name a relation or a quantity (``_names_a_predicate``), or place
    one thing against another with a relation word said of a ground its relation does not
    relate (``Evidence.placed``: "why did you swing the arm right into Sam")? Such a clause
    asks for something of the two things; which relation, the questions find."""
    return _names_a_predicate(ev) or bool(ev.placed)



def _names_its_things(domain, ev: Evidence, constraint: Constraint) -> bool:
    """Does a further clause name every thing ``constraint`` relates, two or more (a word for
    each, the thing or a part or whole of it: "put the bowl on the plate")?"""
    own = _own_things(domain, constraint)
    return len(own) >= 2 and all(any(ev.values.get(e, 0.0) >= 0.99 for e in names) for names in own)


def asks_for_more(domain, ev: Evidence, found: Sequence[Constraint], wordnet=None,
                  reading: Constraint | None = None) -> bool:
    """Does a further clause ask for something the constraints found so far do not hold?
    It does when it names a thing none of them is about, or only predicates none of them
    is ("keep it upright and stay away from my head": a distance, and my head). A clause
    that restates a part of what was found ("clearance between the arm and the child",
    split at its "and"; "...; go around further from him") offers nothing new, nor does
    one that only tells what happened to the things found ("you lifted the cup above the
    shelf and nearly clipped it": a report, not a request, ``is_request``, whose likeliest
    reading, ``reading``, is about the found things only), which is the fault just
    repaired seen another way. A report about another thing is offered: "you spilled the
    tea and came too close to my face" are two faults."""
    names = {c.function.name for c in found} | {t for c in found for t in c.lifted_types(domain)}
    args = {a for c in found for a in c.args}
    forbidden = {domain.functions[i].name for i in ev.named_negated()}
    named = {fn.name for fn, (v, _) in zip(domain.functions, ev.function_scores) if v >= 0.99}
    if forbidden and forbidden <= names and not named and not ev.quantities:
        # "into the bowl and not onto the table": the found relation, forbidden elsewhere,
        # is the contrast that completes it, which the found constraint already holds
        return False
    things = {e for e, v in ev.values.items() if v >= 0.99 and e in domain.values
              and not domain.types[domain.values[e].type].lifted}
    # a word that names a found argument and another thing alike ("arm": the robot's, or
    # Alex's) names nothing new
    said_for_found = {ev.positions.get(a) for a in args} - {None}
    if any(ev.positions.get(e) not in said_for_found for e in things - args):
        return True
    if reading is not None and _about(domain, reading, args, said=things, text=ev.text) \
            and not is_request(ev.text, wordnet):
        return False
    said = {fn.name for fn, (v, _) in zip(domain.functions, ev.function_scores) if v >= 0.99}
    said |= {q.lifted_type for q in ev.quantities}
    said |= {domain.functions[i].name for i in ev.named_negated()}
    return bool(said) and not (said & names)


# Pronouns that refer back to what was already said ("you came down over it", "that's asking
# for a spill"): a clause that names no thing but one of these is about the things found.
# "you" is the robot, every motion's agent, and refers to no thing.
REFERRING_BACK = frozenset({"it", "its", "itself", "them", "this", "that", "these", "those"})


def _about(domain, constraint: Constraint, things: set[str], said: set[str] | None = None,
           text: str = "") -> bool:
    """Is ``constraint`` about ``things`` only (a part or the whole of one counts)? With
    ``said``, only its arguments the clause names count: the others are the questioner's
    filling in. A clause that names none of its arguments is about ``things`` only when it
    refers back to them ("you came down over it": "you" is the robot every motion is done
    by, "it" the thing found); one that names no thing and refers to none ("... and came
    way too close") is not known to be about them."""
    related = domain.related_things(things)
    discrete = [a for a, t in zip(constraint.args, constraint.function.params) if not domain.types[t].lifted]
    if said is not None:
        discrete = [a for a in discrete if a in said]
        if not discrete:
            return any(w in REFERRING_BACK for w in words(text))
    return all(a in related for a in discrete)


def words_to_teach(domain: Domain, scorer, ev: Evidence, confirmed: Sequence[Constraint]
                   ) -> list[tuple[str, str, bool]]:
    """(word, value, scene-specific) for each word worth remembering after a confirmed dialogue.

    A word is taught only for the one value the person confirmed and the explanation did
    not name ("tip the mug into the tupperware" -> bowl): when two arguments went unnamed
    and the sentence has a pronoun, the pronoun names the first (the thing moved, "put
    it in the tupperware"); otherwise nothing is learned rather than a guess. Only words
    that may name a thing are taught (``learnable_word``). A word written with a capital
    inside the sentence ("Jamie") names someone or something of this scene, so it is
    remembered for the scenario only."""
    unnamed: list[str] = []
    first_args: set[str] = set()
    for c in confirmed:
        discrete = [(a, t) for a, t in zip(c.args, c.function.params) if not domain.types[t].lifted]
        if discrete:
            first_args.add(discrete[0][0])
        for arg, _ in discrete:
            if ev.values.get(arg, 0.0) < 0.5 and arg not in unnamed:
                unnamed.append(arg)
    tokens = words(ev.text)
    if len(unnamed) > 1 and any(t in OBJECT_PRONOUNS | {"this", "that"} for t in tokens):
        unnamed = [a for a in unnamed if a not in first_args] or unnamed
    if len(unnamed) != 1:
        return []
    capitalised = {m.lower() for m in re.findall(r"(?<![.!?]\s)(?<!^)\b([A-Z][a-z]+)\b", ev.text.strip())}
    out = []
    for word in dict.fromkeys(ev.unknown):
        if learnable_word(domain, scorer, word):
            out.append((word, unnamed[0], word in capitalised))
    return out


def learnable_word(domain: Domain, scorer, word: str) -> bool:
    """May ``word`` be remembered as a name of a thing? Not a stop word, not a word the
    domain already knows anywhere (another value's E list, a type, a label), and not a
    word WordNet knows as a verb, adjective or adverb ("keep", "give", "half", "ok"): a
    thing's name is a noun, or a word the dictionary does not know at all ("blorp")."""
    if not re.fullmatch(r"[a-z][a-z'-]{2,}", word) or word in STOP_WORDS:
        return False
    if word in domain_words(domain):
        return False
    if scorer is None:
        return True
    try:
        senses = scorer.wn.synsets(word)
    except Exception:  # noqa: BLE001 - no WordNet: the other rules still hold
        return True
    return all(s.pos() == "n" for s in senses)


def domain_words(domain: Domain) -> frozenset[str]:
    """Every word the domain already uses for something (never learned as another thing)."""
    cached = getattr(domain, "_known_words", None)
    if cached is None:
        cached = frozenset(domain.vocabulary())
        try:
            object.__setattr__(domain, "_known_words", cached)
        except (AttributeError, TypeError):
            pass
    return cached


class EIGMethod(_PosteriorMethod):
    name = "eig"
    description = "posterior over leaves (explanation + failed plan), information-gain questions, values confirmed in the question"
    multi = False


class EIGMultiMethod(_PosteriorMethod):
    name = "eig-multi"
    description = "eig, and one more constraint per further clause of the explanation"
    multi = True


class EIGRobustMethod(_PosteriorMethod):
    name = "eig-robust"
    description = "eig for an unreliable user: a yes ends the dialogue only at posterior 0.97"
    """Same model; it asks for more confirmation before accepting (for noisy answers,
    e.g. speech recognition), at the price of about one more question."""

    accept = ACCEPT_ROBUST
    user_prior = USER_PRIOR_ROBUST
    reask_only_contradicted = False  # confirming again is the point
    max_asks = MAX_ASKS


METHODS = (EIGMethod, EIGMultiMethod, EIGRobustMethod)
