"""Domain words from WordNet (core/domain_words.py), against the real WordNet 3.0."""

import pytest
import yaml

from parsec_tui.core.domain import domain_from_doc
from parsec_tui.core.domain_words import DomainWordProposer, proposal_diff, proposed_text, reviewed_words
from parsec_tui.yamlio import parse_yaml

# Each element style the file format allows: a block mapping with a flow exact list, a
# flow mapping with and without one, a block exact list.
DOMAIN = """\
name: tiny
types:
  objects:
    noun: one of the objects
    values:
      cup: {label: the cup, exact: [cup], similar: [cup.n.01, glass.n.02]}
      bowl: {label: the bowl, similar: [bowl.n.01]}
      plate:
        label: the plate
        exact:
          - plate
          - dish
        similar: [plate.n.04]
  angle:
    kind: lifted
    unit: deg
    exact: [angle]
    similar: [tilt.n.04, vertical.a.01]
  distance:
    kind: lifted
    unit: m
    exact: [distance]
    similar: [far.a.01, stand_back.v.01]
functions:
  - name: upright
    params: [objects, angle]
    question: Should I keep {0} upright?
    followup: How far may {0} tilt?
    render: keep {0} upright
"""


def _domain(text=DOMAIN):
    return domain_from_doc(parse_yaml(text, "tiny.yaml"))


@pytest.fixture(scope="module")
def proposer(wordnet):
    return DomainWordProposer(_domain(), wordnet)


@pytest.fixture(scope="module")
def wordnet():
    from parsec_tui.core.wordnet_data import load_wordnet

    return load_wordnet()


@pytest.fixture(scope="module")
def proposals(proposer):
    return {(p.element, p.word): p for g in proposer.propose(DOMAIN) for p in g.proposals}


def test_a_quantity_gets_its_verbs_adjectives_and_adverbs(proposals):
    accepted = {w for (e, w), p in proposals.items() if e == "angle" and p.accepted}
    # tilt.n.04's verb (tilt, lean), vertical's similar adjective (upright), its adverb
    assert {"tilt", "lean", "upright", "vertically"} <= accepted
    assert proposals[("angle", "tilt")].relation in ("synonym", "derivation")
    assert proposals[("angle", "vertically")].relation == "adverb"


def test_an_antonym_names_the_same_quantity(proposals):
    assert proposals[("angle", "horizontal")].accepted
    assert proposals[("angle", "horizontal")].relation == "antonym"
    assert proposals[("distance", "near")].accepted  # far's antonym is still a distance


def test_a_multi_word_lemma_becomes_a_phrase(proposals):
    assert proposals[("cup", "drinking glass")].accepted
    assert proposals[("distance", "stay away")].accepted  # from stand_back.v.01
    assert proposals[("distance", "keep one's distance")].accepted


def test_a_rare_sense_is_proposed_but_rejected_with_its_reason(proposals):
    # "list" is a lemma of tilt.n.04, but a list is almost always something else
    p = proposals[("angle", "list")]
    assert not p.accepted and "SemCor" in p.reason
    assert "rejected" in p.comment and "tilt.n.04" in p.comment


def test_a_thing_gets_synonyms_only(proposals):
    cup = {p.relation for (e, _), p in proposals.items() if e == "cup"}
    assert cup == {"synonym"}


def test_a_word_that_names_another_element_is_rejected(wordnet):
    text = DOMAIN.replace("exact: [angle]", "exact: [angle, glass]")
    groups = DomainWordProposer(_domain(text), wordnet).propose(text)
    glass = next(p for g in groups for p in g.proposals if p.element == "cup" and p.word == "glass")
    assert not glass.accepted and glass.reason == "already names angle"


def test_the_proposed_file_loads_with_the_accepted_words_only(proposer):
    groups = proposer.propose(DOMAIN)
    new = proposed_text(DOMAIN, groups)
    domain = _domain(new)  # still a valid domain file
    for g in groups:
        exact = domain.element(g.element).exact
        for p in g.proposals:
            assert (p.word in exact) == p.accepted, p
    # nothing the author wrote is lost or changed: only exact lists grow
    old = _domain()
    for name in [el.name for el in old.elements()]:
        el, grown = old.element(name), domain.element(name)
        assert grown.exact >= el.exact and grown.similar == el.similar
        assert getattr(grown, "label", None) == getattr(el, "label", None)
    assert [f.variant for f in domain.functions] == [f.variant for f in old.functions]
    assert yaml.safe_load(new)["types"]["objects"]["values"]["plate"]["exact"][:2] == ["plate", "dish"]


def test_a_second_run_proposes_nothing_new(proposer, wordnet):
    new = proposed_text(DOMAIN, proposer.propose(DOMAIN))
    again = DomainWordProposer(_domain(new), wordnet).propose(new)
    assert again == []
    # the rejected words are remembered from their commented-out lines
    assert ("list",) in reviewed_words(new, _domain(new))["angle"]


def test_the_diff_is_a_unified_diff_of_additions(proposer):
    diff = proposal_diff(DOMAIN, proposer.propose(DOMAIN), "tiny.yaml")
    assert diff.startswith("--- a/tiny.yaml\n+++ b/tiny.yaml (proposed)\n")
    removed = [line for line in diff.splitlines() if line.startswith("-") and not line.startswith("---")]
    # the only lines replaced are the exact lists (and flow mappings) that grow
    assert all("exact" in line or "{" in line for line in removed)
    assert "+          drinking glass," in diff


def test_the_shipped_domain_is_reviewed(wordnet):
    # the kitchen domain was rebuilt with the command: every proposal is in or reviewed out
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "scenarios/domains/kitchen.yaml"
    text = path.read_text()
    domain = domain_from_doc(parse_yaml(text, path))
    assert DomainWordProposer(domain, wordnet).propose(text) == []
