"""Exact question sequences of the three methods on the tiny domain, checked by hand.

Scores are injected (cup 0.9, alex 0.6, distance 0.3) and seed=None keeps the domain's
node order for ties, so every sequence below follows from Alg. 1-3 and III-D by hand.
"""

import pytest

from parsec_tui.errors import AnswerError

from parsec_tui.core.dialogue import Dialogue

from parsec_tui.core.turns import VALUE, Answer
from parsec_tui.core.feedback import ElementScores
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree

SCORES = ElementScores("hand-made", {"cup": 0.9, "alex": 0.6, "distance": 0.3})
WANTED = "min_distance(bowl, alex, distance)"


def _run(tiny, method, wanted=WANTED, seed=None):
    tree = ParsecTree.build(tiny)
    target = tiny.constraint(wanted).with_value("distance", 0.4) if "distance" in wanted \
        else tiny.constraint(wanted)
    user = SimulatedUser(tiny, target)
    dialogue = Dialogue(tree, None, "hand-made", method, seed=seed, scores=SCORES)
    asked = []
    q = dialogue.question
    while q is not None:
        a = user.respond(q)
        asked.append((q.kind, q.node.label(tiny), a.kind))
        q = dialogue.answer(a)
    return dialogue.outcome, asked


def test_tree_method_walks_depth_first(tiny):
    outcome, asked = _run(tiny, "tree")
    assert asked == [
        ("yes_no", "objects", "yes"),
        ("yes_no", "cup", "no"),
        ("yes_no", "bowl", "yes"),
        ("yes_no", "bowl + alex", "yes"),  # {cup, bowl} was ruled out by "no" to cup
        ("yes_no", "bowl + alex + distance", "yes"),
        ("yes_no", WANTED, "yes"),
        ("value", WANTED, "value"),
    ]
    assert outcome.constraint.key == WANTED and outcome.constraint.value("distance") == 0.4
    assert (outcome.yes_no_questions, outcome.followups) == (6, 1)


def test_nlp_method_asks_leaves_by_score(tiny):
    outcome, asked = _run(tiny, "nlp")
    # md(cup,alex,d) scores 1.854; the other three leaves tie at 0.9 (domain order).
    assert [x[1] for x in asked] == [
        "min_distance(cup, alex, distance)", "above(cup, bowl)", "above(bowl, cup)", WANTED, WANTED]
    assert outcome.yes_no_questions == 4


def test_tree_nlp_jumps_to_the_best_node_and_prunes_on_no(tiny):
    outcome, asked = _run(tiny, "tree-nlp")
    assert asked == [
        ("yes_no", "cup + alex + distance", "no"),  # 1.854, the top-ranked node
        ("yes_no", "cup", "no"),  # 1.8; rules out {cup, alex} 1.77 and {cup, distance}
        ("yes_no", "alex", "yes"),  # 1.2
        ("yes_no", "alex + distance", "yes"),  # alex's best open child (0.99 > 0.6)
        ("yes_no", "bowl + alex + distance", "yes"),
        ("yes_no", WANTED, "yes"),
        ("value", WANTED, "value"),
    ]
    assert outcome.found


@pytest.mark.parametrize("method", ["nlp", "tree", "tree-nlp"])
def test_nothing_matched_when_the_user_says_no_to_everything(tiny, method):
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "x", method, seed=1, scores=SCORES)
    asked = set()
    while dialogue.question is not None:
        assert dialogue.question.node.id not in asked
        asked.add(dialogue.question.node.id)
        dialogue.answer(Answer.no())
    assert not dialogue.outcome.found and dialogue.outcome.constraint is None
    assert dialogue.outcome.yes_no_questions <= len(tree.nodes)


def test_value_questions_reject_yes_no_and_non_positive(tiny):
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "x", "nlp", seed=None, scores=SCORES)
    dialogue.answer(Answer.yes())  # the first leaf, md(cup, alex, distance)
    assert dialogue.question.kind == VALUE
    with pytest.raises(AnswerError):
        dialogue.answer(Answer.no())
    with pytest.raises(AnswerError):
        dialogue.answer(Answer.of_value(-1))
    assert dialogue.question.kind == VALUE  # nothing lost: the question is still pending
    assert dialogue.answer(Answer.of_value(0.25)) is None
    assert dialogue.outcome.constraint.value("distance") == 0.25


def test_not_sure_to_a_value_question_gets_a_value_the_robot_says(tiny):
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "x", "nlp", seed=None, scores=SCORES)
    dialogue.answer(Answer.yes())
    assert dialogue.answer(Answer.unsure()) is None  # offered, so never refused
    chosen = dialogue.state.turns[-1][1]
    assert chosen.kind == "value" and "say another value" in chosen.note
    assert dialogue.outcome.constraint.value("distance") == chosen.value


def test_yes_no_questions_reject_values(tiny):
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "x", "tree", seed=None, scores=SCORES)
    with pytest.raises(AnswerError):
        dialogue.answer(Answer.of_value(3.0))
    assert dialogue.question is not None


def test_excluded_constraints_are_never_proposed(tiny):
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "x", "nlp", seed=None, scores=SCORES,
                        exclude=["min_distance(cup, alex, distance)"])
    assert dialogue.question.proposed.key != "min_distance(cup, alex, distance)"


def test_unknown_method_is_a_clear_error(tiny):
    with pytest.raises(ValueError, match="unknown method"):
        Dialogue(ParsecTree.build(tiny), None, "x", "magic", scores=SCORES)


@pytest.mark.parametrize("method", ["tree", "tree-nlp"])
@pytest.mark.parametrize("answer", [Answer.yes(), Answer.no()])
def test_a_single_valued_type_and_its_value_are_one_question(tiny, method, answer):
    # "Is the problem about a distance?" and "Is it about a distance?" ask the same thing.
    tree = ParsecTree.build(tiny)
    assert tree.twin  # humans (only Alex) and distance (lifted) have twins
    for seed in range(5):
        dialogue = Dialogue(tree, None, "x", method, seed=seed, scores=ElementScores("x", {}))
        asked = set()
        while dialogue.question is not None and dialogue.question.kind == "yes_no":
            node = dialogue.question.node
            assert tree.twin.get(node.id) not in asked
            asked.add(node.id)
            dialogue.answer(answer if node.kind != "leaf" else Answer.no())


def test_an_answer_naming_nothing_is_no_answer_and_a_corrected_no_prunes(tiny):
    # "banana" names nothing in the domain and says neither yes nor no: asked again.
    # "no, the plate" says no to the node as well as naming something else.
    tree = ParsecTree.build(tiny)
    dialogue = Dialogue(tree, None, "hand-made", "tree-nlp", seed=None, scores=SCORES)
    first = dialogue.question
    with pytest.raises(AnswerError, match="yes or a no"):
        dialogue.answer("banana")
    assert dialogue.question is first and dialogue.state.yes_no_questions == 0
    no_with_words = Dialogue(tree, None, "hand-made", "tree-nlp", seed=None, scores=SCORES)
    no_with_words.answer("nope, something else")  # nothing named: a plain no
    assert no_with_words.state.turns[-1][1].kind == "no"
    corrected = Dialogue(tree, None, "hand-made", "tree-nlp", seed=None, scores=SCORES)
    corrected.answer("no, alex")
    assert corrected.state.turns[-1][1].kind == "correction"
    assert corrected.state.pruned[first.node.id]


def test_simulated_user_says_values_with_their_unit(tiny):
    # transcripts and --json records show "40 cm", not the bare SI number "0.4"
    outcome, _ = _run(tiny, "tree")
    question, answer = outcome.turns[-1]
    assert question.kind == VALUE and answer.value == 0.4 and answer.text == "40 cm"
