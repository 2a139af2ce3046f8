from pathlib import Path

import pytest

from parsec_tui.core.tree import LEAF, ROOT, TYPE

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.domain import domain_from_doc, load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.tree import ParsecTree
from parsec_tui.yamlio import parse_yaml

TINY_DOMAIN = """
name: tiny
types:
  objects:
    noun: one of the objects
    exact: [object]
    values:
      cup: {label: the cup, exact: [mug]}
      bowl: {label: the bowl}
  humans:
    noun: a person
    exact: [person]
    values:
      alex: {label: Alex, exact: [me]}
  distance:
    kind: lifted
    unit: m
    noun: a distance
    phrase: some distance
    exact: [close, far]
functions:
  - name: above
    params: [objects, objects]
    question: Should {0} be above {1}?
    render: keep {0} above {1}
  - name: min_distance
    params: [objects, humans, distance]
    question: Should I keep {0} away from {1}?
    followup: How far should {0} stay from {1}?
    render: keep {0} at least {2} from {1}
"""


def make_domain(text: str = TINY_DOMAIN):
    return domain_from_doc(parse_yaml(text, "tiny.yaml"))


@pytest.fixture
def tiny():
    return make_domain()


def assert_parents_are_subsets(tree, domain):
    """Algorithm 3's invariant: every parent is a subset of each of its children."""
    for node in tree.nodes:
        for child in node.children:
            if node.kind == ROOT:
                continue
            if node.kind == TYPE:
                assert domain.values[child.params[0]].type == node.params[0]
            elif child.kind == LEAF:
                assert child.param_set == node.param_set
            else:
                assert node.param_set < child.param_set


REPO = Path(__file__).resolve().parents[2]
# A failed plan written for the tests of choice questions and "why?".
MEASURED = {"upright(cup, angle)": 62.0, "max_speed(cup, speed)": 0.9, "max_speed(arm, speed)": 1.0,
            "min_distance(arm, alex, distance)": 0.09}


class Measured:
    """A failed plan that broke the listed constraints, with what it measured."""

    def violated(self, c):
        return c.key in MEASURED if not c.lifted else None

    def measured(self, c):
        return MEASURED.get(c.key)

    def preview(self, c):
        return None

    def noticed(self, c):
        words = {"upright": "largest tilt", "max_speed": "top speed", "min_distance": "closest distance"}
        return f"{words[c.function.name]} {MEASURED[c.key]:g}" if c.key in MEASURED else None


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(REPO / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def measured_dialogue(kitchen, text, method="eig-multi"):
    """A dialogue on the kitchen domain after the ``Measured`` failed plan."""
    domain, tree, scorer = kitchen
    return Dialogue(tree, scorer, text, method, seed=0, grounding=Measured())
