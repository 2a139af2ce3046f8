"""Algorithm 3 on a domain small enough to check by hand."""

from parsec_tui.core.tree import COMBO, ROOT, TYPE, ParsecTree
from tests.core.conftest import assert_parents_are_subsets


def _by_params(tree):
    return {(n.kind, n.params if n.constraint is None else n.constraint.key): n for n in tree.nodes}


def test_tiny_tree_nodes_and_edges(tiny):
    tree = ParsecTree.build(tiny)
    kinds = [n.kind for n in tree.nodes]
    assert kinds.count(ROOT) == 1
    assert kinds.count(TYPE) == 3
    # {cup} {bowl} {alex} {distance}; {cup,bowl} {cup,alex} {bowl,alex} {cup,distance}
    # {bowl,distance} {alex,distance}; {cup,alex,distance} {bowl,alex,distance}
    assert kinds.count(COMBO) == 12
    assert sorted(n.constraint.key for n in tree.leaves) == [
        "above(bowl, cup)", "above(cup, bowl)",
        "min_distance(bowl, alex, distance)", "min_distance(cup, alex, distance)",
    ]
    nodes = _by_params(tree)
    objects = nodes[(TYPE, ("objects",))]
    assert [c.params for c in objects.children] == [("cup",), ("bowl",)]
    assert [c.params for c in nodes[(TYPE, ("distance",))].children] == [("distance",)]
    cup_alex_d = nodes[(COMBO, ("cup", "alex", "distance"))]
    assert sorted(p.params for p in cup_alex_d.parents) == [
        ("alex", "distance"), ("cup", "alex"), ("cup", "distance")]
    assert [c.constraint.key for c in cup_alex_d.children] == ["min_distance(cup, alex, distance)"]
    cup_bowl = nodes[(COMBO, ("cup", "bowl"))]
    assert sorted(c.constraint.key for c in cup_bowl.children) == ["above(bowl, cup)", "above(cup, bowl)"]
    # a value never fills two slots: there is no above(cup, cup)
    assert "above(cup, cup)" not in tree.by_key


def test_every_parent_is_a_subset_of_its_children(tiny):
    assert_parents_are_subsets(ParsecTree.build(tiny), tiny)


def test_symmetric_functions_get_one_leaf_per_pair():
    from tests.core.conftest import TINY_DOMAIN, make_domain

    text = TINY_DOMAIN.replace("  - name: above\n    params: [objects, objects]\n",
                               "  - name: apart\n    params: [objects, objects]\n    symmetric: true\n")
    tree = ParsecTree.build(make_domain(text))
    assert [k for k in tree.by_key if k.startswith("apart")] == ["apart(cup, bowl)"]


def test_questions_read_naturally(tiny):
    tree = ParsecTree.build(tiny)
    nodes = _by_params(tree)
    assert nodes[(TYPE, ("humans",))].question(tiny) == "Is the problem about a person?"
    assert nodes[(COMBO, ("cup", "distance"))].question(tiny) == "Is it about the cup and a distance?"
    leaf = tree.leaf("min_distance(cup, alex, distance)")
    assert leaf.question(tiny) == "Should I keep the cup away from Alex?"
    c = leaf.constraint.with_value("distance", 0.3)
    assert c.render(tiny) == "keep the cup at least 30 cm from Alex"


def _objects_domain(count: int):
    from tests.core.conftest import make_domain

    values = "\n".join(f"      thing{i}: {{label: thing {i}}}" for i in range(count))
    return make_domain(f"""
name: many
types:
  objects:
    noun: one of the objects
    values:
{values}
functions:
  - name: above
    params: [objects, objects]
    question: Should {{0}} be above {{1}}?
    render: keep {{0}} above {{1}}
""")


def test_a_domain_past_the_size_limit_is_refused_in_one_line_before_building():
    import pytest

    from parsec_tui.core.tree import MAX_CONSTRAINTS, DomainTooLarge, constraint_count

    small = _objects_domain(30)
    assert constraint_count(small) == 900 >= len(ParsecTree.build(small).leaves)
    big = _objects_domain(1001)
    assert constraint_count(big) > MAX_CONSTRAINTS
    with pytest.raises(DomainTooLarge) as refused:
        ParsecTree.build(big)
    message = refused.value.user_message
    assert "1,002,001 possible constraints (1001 objects)" in message and "\n" not in message
    assert refused.value.exit_code == 2


def test_derived_is_built_once_per_key_and_again_when_no_longer_valid(tiny):
    tree = ParsecTree.build(tiny)
    built = []

    def build():
        built.append(1)
        return len(built)

    assert tree.derived("k", build) == 1 and tree.derived("k", build) == 1  # kept
    assert tree.derived("k", build, valid=lambda kept: kept == 1) == 1
    assert tree.derived("k", build, valid=lambda kept: False) == 2  # rebuilt and kept
    assert tree.derived("k", build) == 2 and len(built) == 2
