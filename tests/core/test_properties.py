"""Properties of the tree and the engine on random domains (hypothesis)."""

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from parsec_tui.core.domain import domain_from_doc
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import ElementScores
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from tests.core.conftest import assert_parents_are_subsets
from parsec_tui.yamlio import Doc

TYPES = {"objects": "discrete", "humans": "discrete", "distance": "lifted", "angle": "lifted"}


@st.composite
def domains(draw):
    n_objects = draw(st.integers(1, 4))
    n_humans = draw(st.integers(1, 3))
    types = {
        "objects": {"values": {f"o{i}": {} for i in range(n_objects)}},
        "humans": {"values": {f"h{i}": {} for i in range(n_humans)}},
        "distance": {"kind": "lifted", "unit": "m"},
        "angle": {"kind": "lifted", "unit": "deg"},
    }
    signatures = draw(st.lists(
        st.lists(st.sampled_from(sorted(TYPES)), min_size=1, max_size=3), min_size=1, max_size=4))
    functions, seen = [], set()
    for i, params in enumerate(signatures):
        lifted = [p for p in params if TYPES[p] == "lifted"]
        if len(lifted) != len(set(lifted)) or tuple(params) in seen:
            continue  # one value per lifted type: it cannot fill two slots
        seen.add(tuple(params))
        fn = {"name": f"f{i}", "params": params, "question": "q?", "render": "r"}
        if lifted:
            fn["followup"] = "how much?"
        functions.append(fn)
    if not functions:
        functions = [{"name": "f", "params": ["objects"], "question": "q?", "render": "r"}]
    data = {"name": "random", "types": types, "functions": functions}
    return domain_from_doc(Doc(path=__import__("pathlib").Path("random.yaml"), data=data, lines={}))


def _reachable(tree):
    seen, stack = set(), [tree.root]
    while stack:
        node = stack.pop()
        if node.id in seen:
            continue
        seen.add(node.id)
        stack.extend(node.children)
    return seen


settings.register_profile("parsec", deadline=None, max_examples=60,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("parsec")


@given(domains())
def test_every_leaf_is_reachable_and_parents_are_subsets(domain):
    tree = ParsecTree.build(domain)
    reachable = _reachable(tree)
    assert all(leaf.id in reachable for leaf in tree.leaves)
    assert_parents_are_subsets(tree, domain)


@given(domains(), st.data())
def test_simulated_user_always_reaches_the_intended_leaf(domain, data):
    tree = ParsecTree.build(domain)
    assume(tree.leaves)  # e.g. f(objects, objects) with a single object has no leaf
    leaf = data.draw(st.sampled_from(tree.leaves))
    intended = leaf.constraint
    for t in intended.lifted_types(domain):
        intended = intended.with_value(t, 0.5)
    values = {name: data.draw(st.sampled_from([0.0, 0.3, 0.8, 1.0]))
              for name in list(domain.types) + list(domain.values)}
    method = data.draw(st.sampled_from(["nlp", "tree", "tree-nlp"]))
    seed = data.draw(st.integers(0, 1000))
    dialogue = Dialogue(tree, None, "random", method, seed=seed, scores=ElementScores("random", values))
    user = SimulatedUser(domain, intended)
    asked = []
    while dialogue.question is not None:
        q = dialogue.question
        if q.kind == "yes_no":
            asked.append(q.node.id)
        dialogue.answer(user.respond(q))
    assert dialogue.outcome.found
    assert dialogue.outcome.constraint == intended
    assert len(asked) == len(set(asked)), "a question was asked twice"
    assert dialogue.outcome.yes_no_questions <= len(tree.nodes)


@given(domains())
def test_every_combination_hangs_under_exactly_the_previous_level_nodes_line_21_names(domain):
    """Algorithm 3, line 21, checked the slow way: a combination's parents are every node of
    the level above whose parameters are a proper subset of it (at the first level, the type
    of its value); the tree finds them by lookup, and must find exactly these, in level order."""
    tree = ParsecTree.build(domain)
    levels: dict[int, list] = {}
    for node in tree.nodes:
        levels.setdefault(node.level, []).append(node)
    for node in tree.nodes:
        if node.kind != "combo":
            continue
        above = levels[node.level - 1]
        if node.level == 2:
            (value,) = node.params
            expected = [p for p in above if p.kind == "type" and value in domain.types[p.params[0]].values]
        else:
            expected = [p for p in above if p.kind == "combo" and p.param_set < node.param_set]
        assert [p.id for p in node.parents] == [p.id for p in expected]
