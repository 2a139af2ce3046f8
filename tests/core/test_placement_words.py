"""Where the carried thing should end up, said with words the domain does not list: a
whole named for its part ("aim for the bookcase" where the scene's shelf is the bookcase's
part by WordNet), a faint relation word under a negation ("not the empty air beside it":
"air" is a faint word of ``above``) and a preposition's ground in its own phrase ("over the
board before you let go": "you" opens the next clause). Sentences here are written for the
tests, not taken from any corpus."""

from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods.eig.evidence import _ground_follows, _ground_kinds, evidence_from
from parsec_tui.core.methods.eig.model import LeafModel, leaf_log_likelihood
from parsec_tui.core.state import DialogueState
from parsec_tui.core.text import words
from parsec_tui.core.tree import ParsecTree

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def shelf_kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen_shelf.yaml")
    return domain, FeedbackScorer(domain)


def test_a_whole_named_for_its_part_names_the_part(shelf_kitchen):
    _, scorer = shelf_kitchen
    s = scorer.score("aim for the bookcase")
    assert s["shelf"] == 1.0 and s["table"] == 0.0  # not the table, furniture as a bookcase is
    # only a thing's own sense counts, and a part the domain has a whole for is named as
    # that whole: a body's parts are Alex's head and hands (and arm.n.01, which the robot arm
    # only resembles)
    body = scorer.score("keep it away from my body")
    assert body["alex"] == 1.0 and body["arm"] == 0.0 and body["alex_head"] == 0.0
    # a word an element has as its own keeps its reading
    assert scorer.score("put it on the table")["table"] == 1.0
    assert scorer.score("put it on the table")["shelf"] == 0.0


def test_a_faint_word_under_a_negation_turns_its_relation_round_faintly(shelf_kitchen):
    domain, scorer = shelf_kitchen
    text = "aim for the bookcase, not the empty air beside it"
    tree = ParsecTree.build(domain)
    state = DialogueState(tree, scorer.score(text), 0, (), None, scorer, None)
    ev = evidence_from(state, text)
    above = next(i for i, fn in enumerate(domain.functions) if fn.name == "above" and fn.params == ("objects", "objects"))
    assert above in ev.negated and 0.0 < ev.negated_weight[above] < 0.5
    model = LeafModel.of(tree)
    ll = leaf_log_likelihood(model, domain, ev)
    at = {c.key: j for j, c in enumerate(model.constraints)}
    # "air" is a faint mention: the relation the book is aimed by loses little against its
    # opposite, which nothing names (the full turn-round is log(φ/θ) ≈ -3.1)
    assert ll[at["above(book, shelf)"]] - ll[at["below(book, shelf)"]] > -1.0
    # nor is it a relation named: "not in the empty air" alone names no predicate
    from parsec_tui.core.methods.eig import _names_a_predicate
    text = "not in the empty air"
    faint = evidence_from(DialogueState(tree, scorer.score(text), 0, (), None, scorer, None), text)
    assert faint.negated and not faint.named_negated() and not _names_a_predicate(faint)


def test_a_prepositions_ground_is_in_its_own_phrase():
    tokens = words("line it up over the board before you let go of it")
    over = tokens.index("over")
    you = tokens.index("you")
    assert not _ground_follows(tokens, over, frozenset({you}))
    assert not _ground_kinds(tokens, over, {you: frozenset({"robots"})})
    tokens = words("hold it over the bowl before you let go")
    bowl = tokens.index("bowl")
    assert _ground_follows(tokens, tokens.index("over"), frozenset({bowl}))


@pytest.fixture(scope="module")
def plain_kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def _evidence(kitchen, text):
    domain, tree, scorer = kitchen
    return evidence_from(DialogueState(tree, scorer.score(text), 0, (), None, scorer, None), text)


def test_a_distance_from_where_the_action_was_tells_how_far_off_its_place_was(plain_kitchen):
    domain, tree, _ = plain_kitchen
    model = LeafModel.of(tree)
    at = {c.key: j for j, c in enumerate(model.constraints)}
    for text in ("the bowl is 30 cm further back than where you poured",
                 "pour into the bowl, it is about 30cm from where you stopped",
                 "the bowl is 25cm further to the right than where you poured"):
        ev = _evidence(plain_kitchen, text)
        assert ev.at_action == frozenset({0}) and 0 in ev.described, text
        assert "distance" not in ev.values  # the unit is the measure's
        # "further" belongs to the measure: no word of a distance between two things
        assert not any(v > 0 for (v, _), fn in zip(ev.function_scores, domain.functions)
                       if fn.name in ("min_distance", "max_distance")), text
        ll = leaf_log_likelihood(model, domain, ev)
        assert ll[at["above(cup, bowl)"]] > ll[at["min_distance(cup, bowl, distance)"]], text
    # a distance between two things keeps its reading, and so does one from another's place
    for text in ("keep the cup 30 cm from the bowl", "keep the cup 30 cm from where Alex sits"):
        ev = _evidence(plain_kitchen, text)
        assert not ev.at_action and ev.values.get("distance", 0) == 1.0, text
