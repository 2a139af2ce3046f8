"""What the per-user lexicon may learn, and that a damaged lexicon file never costs a dialogue."""

import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods.eig import domain_words, learnable_word
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.text import STOP_WORDS
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import Answer
from parsec_tui.scenario import load_scenario
from parsec_tui.session.lexicon import UserLexicon


@pytest.fixture(scope="module")
def kitchen():
    scenario = load_scenario("handoff")
    return scenario.domain, ParsecTree.build(scenario.domain), FeedbackScorer(scenario.domain)


def _dialogue(kitchen, text, intended, lexicon, seed=0, method="eig"):
    domain, tree, scorer = kitchen
    c = domain.constraint(intended)
    for t in c.lifted_types(domain):
        c = c.with_value(t, {"distance": 0.3, "angle": 20.0, "speed": 0.2}[t])
    user = SimulatedUser(domain, [c])
    dialogue = Dialogue(tree, scorer, text, method, seed=seed, lexicon=lexicon)
    q, n = dialogue.question, 0
    while q is not None and n < 300:
        q, n = dialogue.answer(user.respond(q)), n + 1
    return dialogue.outcome


def test_only_unknown_content_words_are_learned_and_only_for_the_confirmed_value(kitchen, tmp_path):
    lexicon = UserLexicon("robin", tmp_path, scenario="handoff")
    _dialogue(kitchen, "keep the blorp upright", "upright(cup, angle)", lexicon)
    _dialogue(kitchen, "give it like half the way ok, keep it upright", "upright(cup, angle)", lexicon)
    _dialogue(kitchen, "tip the mug into the tupperware", "above(cup, bowl)", lexicon)
    learned = lexicon.learned(kitchen[0])
    assert learned == {"blorp": {"cup": pytest.approx(0.9)}, "tupperware": {"bowl": pytest.approx(0.9)}}


def test_function_and_filler_words_are_not_learnable(kitchen):
    domain, _, scorer = kitchen
    for word in ("keep", "give", "like", "way", "half", "ok", "please", "the", "over", "mug", "child"):
        assert not learnable_word(domain, scorer, word), word
    for word in ("blorp", "tupperware", "thermos"):
        assert learnable_word(domain, scorer, word), word


def test_a_name_written_with_a_capital_is_kept_for_its_scenario_only(kitchen, tmp_path):
    domain = kitchen[0]
    here = UserLexicon("robin", tmp_path, scenario="child_nearby")
    here.teach(domain, ["jamie"], ["child"], scene_specific=True)
    assert "jamie" in here.learned(domain)
    assert "jamie" not in UserLexicon("robin", tmp_path, scenario="handoff").learned(domain)
    assert [r[0] for r in here.entries(domain)] == ["scenario child_nearby"]
    assert here.forget(domain, "jamie") == 1 and not here.learned(domain)


WORDS = st.sampled_from(sorted(STOP_WORDS)[:60] + ["blorp", "tupperware", "keep", "give", "mug", "half", "zorp",
                                                    "flibber", "ok", "way", "cup", "over", "gizmo"])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(sentence=st.lists(WORDS, min_size=1, max_size=6), carrier=st.sampled_from(
    [("keep the {} upright", "upright(cup, angle)"), ("put the mug into the {}", "above(cup, bowl)"),
     ("stay away from the {}", "min_distance(arm, child, distance)"), ("{} slower", "max_speed(arm, speed)")]),
    seed=st.integers(0, 3))
def test_property_the_lexicon_never_holds_a_stop_word_or_a_domain_word(kitchen, tmp_path_factory, sentence,
                                                                       carrier, seed):
    domain, _, scorer = kitchen
    folder = tmp_path_factory.mktemp("lexicon")
    lexicon = UserLexicon("prop", folder, scenario="handoff")
    text = carrier[0].format(" ".join(sentence))
    _dialogue(kitchen, text, carrier[1], lexicon, seed=seed)
    known = domain_words(domain)
    for path in folder.glob("*.json"):
        data = json.loads(path.read_text())
        parts = [data["domain"], *data["scenarios"].values()]
        for part in parts:
            for word, per in part.items():
                assert word not in STOP_WORDS and word not in known, (text, word)
                assert len(per) == 1  # one value per taught word
                assert all(e in domain.values for e in per)


@pytest.mark.parametrize("content", [
    '{"blorp": {"cup": 1, "bowl": "x"}}',   # L03
    '{"blorp": 5}',                          # L04
    '{"blorp": {"cup": NaN}}',               # L05
    '[1, 2]', 'not json', '{"version": 2, "domain": 7, "scenarios": []}',
])
def test_a_malformed_lexicon_never_crashes_nor_loses_the_dialogue(kitchen, tmp_path, content):
    lexicon = UserLexicon("robin", tmp_path, scenario="handoff")
    path = lexicon.path(kitchen[0])
    path.write_text(content)
    outcome = _dialogue(kitchen, "keep the blorp upright", "upright(cup, angle)", lexicon)
    assert outcome.constraint is not None and outcome.constraint.key == "upright(cup, angle)"
    for word, per in lexicon.learned(kitchen[0]).items():  # what is used is sound, whatever the file says
        assert all(0 < w <= 0.9 for w in per.values()), (word, per)
    assert lexicon.notices  # said (once per message)
    assert len(lexicon.notices) == len(set(lexicon.notices))


def test_an_unwritable_lexicon_is_said_once_and_leaves_nothing_behind(kitchen, tmp_path):
    blocker = tmp_path / "lexicon"
    blocker.write_text("")  # a file where the folder should be
    lexicon = UserLexicon("robin", blocker, scenario="handoff")
    outcome = _dialogue(kitchen, "keep the blorp upright", "upright(cup, angle)", lexicon)
    outcome2 = _dialogue(kitchen, "tip the mug into the tupperware", "above(cup, bowl)", lexicon)
    assert outcome.constraint and outcome2.constraint
    assert len(lexicon.notices) == 1 and "cannot save" in lexicon.notices[0]
    assert sorted(os.listdir(tmp_path)) == ["lexicon"]


def test_entries_the_rules_ignore_leave_the_file_at_the_next_forget(kitchen, tmp_path):
    domain = kitchen[0]
    lexicon = UserLexicon("robin", tmp_path)
    path = lexicon.path(domain)
    path.write_text('{"keep": {"child": 1.0}, "blorp": {"cup": 1.0}}')  # "keep" is a stop word
    assert lexicon.entries(domain) == [("domain", "blorp", "cup", 1.0)]
    assert len(lexicon.notices) == 1 and "next teach or forget" in lexicon.notices[0]
    assert lexicon.forget(domain, "nothing-taught") == 0
    assert "keep" not in path.read_text() and "blorp" in path.read_text()  # the sound entry is kept
    again = UserLexicon("robin", tmp_path)
    assert again.entries(domain) == [("domain", "blorp", "cup", 1.0)] and not again.notices
