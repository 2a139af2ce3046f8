"""The issue-7 methods (eig, eig-multi): posterior, information-gain questions, values in
the question, corrections, "not sure", grounding, learned words, noisy users.

Sentences here are written for the tests, not taken from any corpus."""

from pathlib import Path

import pytest

from parsec_tui.core.domain import load_domain
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.turns import Answer
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods import available_methods
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_VALUES = {"distance": 0.3, "angle": 20.0, "speed": 0.1}


@pytest.fixture(scope="module")
def kitchen():
    domain = load_domain(ROOT / "scenarios/domains/kitchen.yaml")
    return domain, ParsecTree.build(domain), FeedbackScorer(domain)


def run(kitchen, text, intended, method="eig", noise=0.0, seed=0, grounding=None, lexicon=None):
    domain, tree, scorer = kitchen
    wanted = []
    for key in intended:
        c = domain.constraint(key)
        for lifted in c.lifted_types(domain):
            c = c.with_value(lifted, DEFAULT_VALUES[lifted])
        wanted.append(c)
    user = SimulatedUser(domain, wanted, noise=noise, seed=seed)
    dialogue = Dialogue(tree, scorer, text, method, seed=seed, grounding=grounding, lexicon=lexicon)
    q = dialogue.question
    while q is not None:
        q = dialogue.answer(user.respond(q))
    return dialogue.outcome


def test_registered_for_eval():
    assert {"eig", "eig-multi"} <= set(available_methods())


@pytest.mark.parametrize("text, key, most", [
    ("the mug must stay upright all the way", "upright(cup, angle)", 2),
    ("put the cup over the bowl before pouring", "above(cup, bowl)", 2),
    ("robot arm, keep away from me", "min_distance(arm, alex, distance)", 3),
    ("the gripper moves too fast", "max_speed(gripper, speed)", 2),
])
def test_clear_explanations_take_one_or_two_questions(kitchen, text, key, most):
    outcome = run(kitchen, text, [key])
    assert outcome.constraint.key == key
    assert outcome.yes_no_questions <= most


def test_value_from_the_sentence_is_confirmed_inside_the_question(kitchen):
    outcome = run(kitchen, "keep the mug upright, it may tilt fifteen degrees at most",
                  ["upright(cup, angle)"])
    assert outcome.constraint.value("angle") == pytest.approx(15.0)
    assert outcome.followups == 0
    asked = [q for q, _ in outcome.turns if q.proposed is not None and q.proposed.key == "upright(cup, angle)"]
    assert "15°" in asked[-1].text


def test_value_in_feet_is_converted(kitchen):
    outcome = run(kitchen, "robot arm, stay two feet away from me", ["min_distance(arm, alex, distance)"])
    assert outcome.constraint.value("distance") == pytest.approx(0.6096)
    assert outcome.followups == 0


def test_without_a_value_a_followup_is_asked(kitchen):
    outcome = run(kitchen, "the mug must stay upright", ["upright(cup, angle)"])
    assert outcome.followups == 1


def _drive(kitchen, text, replies, method="eig"):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, text, method, seed=0)
    asked = []
    for reply in replies:
        if dialogue.question is None:
            break
        asked.append(dialogue.question)
        dialogue.answer(reply(dialogue.question) if callable(reply) else reply)
    return dialogue, asked


def test_correction_jumps_to_the_named_object(kitchen):
    # the first proposal is about the cup and the plate; the correction moves to the bowl
    dialogue, asked = _drive(kitchen, "the cup should be over the plate",
                             ["not the plate, the bowl", "yes", "yes", "yes"])
    assert asked[0].proposed is not None and asked[0].proposed.key == "above(cup, plate)"
    assert "bowl" in asked[1].node.params and "plate" not in asked[1].node.params
    assert dialogue.outcome.constraint.key == "above(cup, bowl)"


def test_bare_correction_keeps_what_was_not_replaced(kitchen):
    dialogue, asked = _drive(kitchen, "the cup should be over the plate", ["no, the bowl", "yes", "yes"])
    assert asked[1].proposed is not None and "bowl" in asked[1].proposed.args


def test_correction_typed_as_text(kitchen):
    # the engine parses the raw reply; no exception reaches the caller
    dialogue, asked = _drive(kitchen, "keep the mug upright", ["not the mug, the bottle", "yes", "20 degrees"])
    assert asked[1].proposed.key == "upright(bottle, angle)"
    assert dialogue.outcome.constraint.key == "upright(bottle, angle)"


def test_not_sure_is_neutral_not_a_no(kitchen):
    dialogue, asked = _drive(kitchen, "the cup should be over the bowl", ["not sure", "yes"])
    # "not sure" did not rule the leaf out: it is proposed again after one other question
    keys = [q.proposed.key if q.proposed is not None else None for q in asked]
    assert keys[0] == "above(cup, bowl)"
    dialogue2, asked2 = _drive(kitchen, "the cup should be over the bowl",
                               ["not sure"] + ["yes"] * 6)
    assert dialogue2.outcome is not None and dialogue2.outcome.constraint.key == "above(cup, bowl)"


def test_a_different_value_in_the_answer(kitchen):
    dialogue, asked = _drive(kitchen, "keep the mug upright, at most 15 degrees of tilt", ["no, 10 degrees"])
    assert dialogue.outcome.constraint.value("angle") == pytest.approx(10.0)


class FakeGrounding:
    """A failed plan that violated only the listed constraints."""

    def __init__(self, violated, measured=None, preview=None):
        self._violated, self._measured, self._preview = set(violated), measured or {}, preview

    def violated(self, c):
        return c.key in self._violated

    def measured(self, c):
        return self._measured.get(c.key)

    def preview(self, c):
        return self._preview if c.key in self._violated else None


def test_grounding_promotes_what_the_failed_plan_violated(kitchen):
    # "that was bad" says nothing; the failed plan says which constraints it broke
    grounding = FakeGrounding({"min_distance(arm, alex, distance)", "min_distance(cup, alex, distance)"})
    outcome = run(kitchen, "that was bad", ["min_distance(arm, alex, distance)"], grounding=grounding)
    assert outcome.constraint.key == "min_distance(arm, alex, distance)"
    assert outcome.yes_no_questions <= 2


def test_relative_value_resolved_against_the_failed_plan(kitchen):
    grounding = FakeGrounding({"min_distance(arm, alex, distance)"},
                              measured={"min_distance(arm, alex, distance)": 0.2})
    outcome = run(kitchen, "robot arm, stay a bit farther from me", ["min_distance(arm, alex, distance)"],
                  grounding=grounding)
    assert outcome.constraint.value("distance") == pytest.approx(0.25)
    assert outcome.followups == 0


def test_preview_is_shown_in_the_question(kitchen):
    grounding = FakeGrounding({"min_distance(arm, alex, distance)"},
                              preview="the closest approach becomes 31 cm (it was 12 cm).")
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "robot arm, stay 30 cm away from me", "eig", grounding=grounding)
    assert "closest approach becomes 31 cm" in dialogue.question.text
    assert dialogue.question.text.startswith("If I keep the robot arm at least 30 cm from Alex")
    # what the re-planned motion does is the clause the "if" leads to: "If I keep ...: I
    # re-planned with it: the offset becomes 2 cm" read as two colons in a row
    assert dialogue.question.text == ("If I keep the robot arm at least 30 cm from Alex, the closest approach "
                                      "becomes 31 cm (it was 12 cm). Shall I?")
    # a preview said as a sentence of its own follows a colon
    grounding = FakeGrounding({"min_distance(arm, alex, distance)"}, preview="I have not checked it yet.")
    dialogue = Dialogue(tree, scorer, "robot arm, stay 30 cm away from me", "eig", grounding=grounding)
    assert dialogue.question.text == ("If I keep the robot arm at least 30 cm from Alex: I have not checked it "
                                      "yet. Shall I?")


def test_two_constraints_from_one_explanation(kitchen):
    outcome = run(kitchen, "keep the mug upright and stay away from my head",
                  ["upright(cup, angle)", "min_distance(arm, alex_head, distance)"], method="eig-multi")
    keys = {c.key for c in outcome.constraints}
    assert "upright(cup, angle)" in keys
    assert any(k.startswith("min_distance(") and "alex_head" in k for k in keys)


def test_multi_stops_after_one_no_when_only_one_was_meant(kitchen):
    outcome = run(kitchen, "keep the mug upright and carry it carefully", ["upright(cup, angle)"],
                  method="eig-multi")
    assert [c.key for c in outcome.constraints] == ["upright(cup, angle)"]


@pytest.mark.parametrize("text", [
    "keep at least 40 cm of clearance between the robot arm and Alex",  # "between X and Y" is no second clause
    "keep the robot arm away from Alex; stay further from him",  # the second restates the first
])
def test_multi_offers_no_clause_that_only_restates_what_was_found(kitchen, text):
    multi = run(kitchen, text, ["min_distance(arm, alex, distance)"], method="eig-multi")
    single = run(kitchen, text, ["min_distance(arm, alex, distance)"], method="eig")
    assert [c.key for c in multi.constraints] == ["min_distance(arm, alex, distance)"]
    assert multi.yes_no_questions == single.yes_no_questions


@pytest.mark.parametrize("seed", range(8))
def test_noisy_user_still_found(kitchen, seed):
    outcome = run(kitchen, "put the cup over the bowl before pouring", ["above(cup, bowl)"],
                  noise=0.1, seed=seed)
    assert outcome.constraint is not None


def test_user_that_rejects_everything_ends(kitchen):
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "the cup", "eig")
    n = 0
    while dialogue.question is not None:
        dialogue.answer(Answer.no())
        n += 1
        assert n < 200
    assert dialogue.outcome.constraint is None


def test_learned_words_are_remembered_per_user_and_domain(kitchen, tmp_path):
    from parsec_tui.session.lexicon import UserLexicon

    domain, tree, scorer = kitchen
    text = "tip the mug into the tupperware"
    assert "tupperware" in scorer.score(text).unknown
    before = run(kitchen, text, ["above(cup, bowl)"])
    robin = UserLexicon("robin", tmp_path)
    run(kitchen, text, ["above(cup, bowl)"], lexicon=robin)  # teaches: tupperware -> bowl
    saved = list(tmp_path.glob("robin--*.json"))
    assert saved and "tupperware" in saved[0].read_text()
    after = run(kitchen, text, ["above(cup, bowl)"], lexicon=robin)
    assert after.yes_no_questions < before.yes_no_questions
    other = run(kitchen, text, ["above(cup, bowl)"], lexicon=UserLexicon("someone-else", tmp_path))
    assert other.yes_no_questions == before.yes_no_questions  # not shared across users


def test_a_dialogue_without_a_lexicon_learns_nothing(kitchen, tmp_path, monkeypatch):
    from parsec_tui.session import lexicon

    monkeypatch.setattr(lexicon, "default_lexicon_dir", lambda: tmp_path)
    run(kitchen, "tip the mug into the tupperware", ["above(cup, bowl)"])
    assert not list(tmp_path.iterdir())


def test_robust_variant_survives_a_noisy_user(kitchen):
    found = 0
    for seed in range(20):
        outcome = run(kitchen, "the gripper moves too fast", ["max_speed(gripper, speed)"],
                      method="eig-robust", noise=0.1, seed=seed)
        found += outcome.constraint is not None and outcome.constraint.key == "max_speed(gripper, speed)"
    assert found >= 19


@pytest.mark.parametrize("method", ["eig", "eig-multi"])
@pytest.mark.parametrize("scenario_name, explanation", [
    ("pouring", "you poured it next to the tupperware"),
    ("pouring", "that went everywhere except where it should"),
    ("handoff", "the mug wobbled around"),
    ("cleaning", "that felt a bit much"),
])
def test_a_consistent_user_is_never_asked_the_same_question_twice(method, scenario_name, explanation):
    from parsec_tui.core.dialogue import Dialogue
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.simulated_user import SimulatedUser
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(scenario_name)
    tree = ParsecTree.build(scenario.domain)
    scorer = FeedbackScorer(scenario.domain)
    for seed in range(3):
        dialogue = Dialogue(tree, scorer, explanation, method, seed=seed)
        user = SimulatedUser(scenario.domain, scenario.intended)
        asked = []
        while dialogue.question is not None:
            if dialogue.question.kind == "yes_no":
                asked.append(dialogue.question.text)
            dialogue.answer(user.respond(dialogue.question))
        assert len(asked) == len(set(asked)), asked
        assert dialogue.outcome.constraint.key == scenario.intended[0].key


def test_a_whole_is_meant_before_its_parts_unless_a_part_is_named(kitchen):
    # nobody and no robot part is named: the person and the arm as wholes come first
    whole = FakeGrounding({"min_distance(arm, alex, distance)", "min_distance(arm, alex_head, distance)",
                           "min_distance(gripper, alex, distance)", "min_distance(gripper, alex_head, distance)"})
    domain, tree, scorer = kitchen
    dialogue = Dialogue(tree, scorer, "keep more distance from folks", "eig", grounding=whole)
    p = {n.constraint.key: v for n, v in dialogue.state.leaf_ranking()}
    assert p["min_distance(arm, alex, distance)"] > 1.5 * p["min_distance(arm, alex_head, distance)"]
    assert p["min_distance(arm, alex, distance)"] > 1.5 * p["min_distance(gripper, alex, distance)"]
    # a named part wins over its whole
    outcome = run(kitchen, "your gripper nearly touched my nose", ["min_distance(gripper, alex_head, distance)"],
                  grounding=whole)
    assert outcome.constraint.key == "min_distance(gripper, alex_head, distance)"
    assert outcome.yes_no_questions <= 2


def test_a_phrase_is_evidence_for_what_it_names(kitchen):
    # the scorer matches "drinking glass" (the cup) and "keep clear" (a distance) as phrases;
    # eig reads them at the phrase's position, not as a word it cannot find
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    text = "keep the drinking glass upright and keep clear of me"
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    ev = evidence_from(state, text)
    assert ev.values["cup"] == 1.0 and ev.values["distance"] == 1.0
    assert ev.positions["cup"] == 2  # "keep the [drinking glass]"
    outcome = run(kitchen, "hold the drinking glass upright", ["upright(cup, angle)"])
    assert outcome.constraint.key == "upright(cup, angle)" and outcome.yes_no_questions <= 2


def test_a_tied_word_goes_to_the_value_the_sentence_also_names(kitchen):
    # "arm" names the robot arm and Alex's arm exactly; "robot" names only the robot arm
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    text = "the robot arm came too close"
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    values = evidence_from(state, text).values
    assert values["arm"] == 1.0 and values.get("alex_hands", 0.0) == 0.0


def _evidence(kitchen, text):
    from parsec_tui.core.methods.eig.evidence import evidence_from
    from parsec_tui.core.state import DialogueState

    domain, tree, scorer = kitchen
    state = DialogueState(tree, scorer.score(text), 0, scorer=scorer)
    return domain, evidence_from(state, text)


def _variants(domain, ev, indices):
    return {domain.functions[i].variant for i in indices}


@pytest.mark.parametrize("text", [
    "do not carry the cup over the bowl",
    "the cup should never be above the bowl",
    "carry the cup around the bowl rather than over it",
])
def test_a_negated_relation_is_what_must_not_happen(kitchen, text):
    # the domain has no "not above" leaf: the relation's own leaves are what the person ruled
    # out, and the things it relates stay named
    domain, ev = _evidence(kitchen, text)
    assert "above(objects, objects)" in _variants(domain, ev, ev.negated)
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above"]
    assert all(ev.function_scores[i][0] == 0.0 for i in above)
    assert ev.values["cup"] == 1.0 and ev.values["bowl"] == 1.0
    outcome = run(kitchen, text, ["min_distance(cup, bowl, distance)"])
    assert outcome.constraint.key == "min_distance(cup, bowl, distance)"
    assert outcome.yes_no_questions <= 2


def test_a_negation_does_not_reach_into_the_next_clause_nor_turn_a_quantity_round(kitchen):
    domain, ev = _evidence(kitchen, "don't rush, and keep the cup over the bowl")
    assert not ev.negated
    assert outcome_key(kitchen, "don't rush, and keep the cup over the bowl", "above(cup, bowl)") == "above(cup, bowl)"
    domain, ev = _evidence(kitchen, "do not tilt the cup")
    assert not ev.negated  # a bounded quantity keeps its reading: upright(cup) is the fix
    assert outcome_key(kitchen, "do not tilt the cup", "upright(cup, angle)") == "upright(cup, angle)"


def outcome_key(kitchen, text, key):
    return run(kitchen, text, [key]).constraint.key


def test_a_relation_word_with_no_ground_after_it_is_a_particle(kitchen):
    domain, ev = _evidence(kitchen, "take your time when you bring the bottle over")
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above"]
    assert all(ev.function_scores[i][0] == 0.0 for i in above) and not ev.negated
    domain, ev = _evidence(kitchen, "bring the bottle over the bowl")
    assert all(ev.function_scores[i][0] == 1.0 for i in above)


@pytest.mark.parametrize("text", [
    "the cup was not above the bowl when it poured",
    "it didn't stay over the bowl",
])
def test_a_negation_that_reports_what_the_motion_did_not_do_still_names_the_fix(kitchen, text):
    domain, ev = _evidence(kitchen, text)
    assert not ev.negated
    above = [i for i, fn in enumerate(domain.functions) if fn.name == "above" and fn.params[0] == "objects"]
    assert all(ev.function_scores[i][0] == 1.0 for i in above)


def test_an_adjective_names_its_relation_with_the_ground_unsaid(kitchen):
    domain, ev = _evidence(kitchen, "keep the cup low")
    below = [i for i, fn in enumerate(domain.functions) if fn.name == "below"]
    assert all(ev.function_scores[i][0] > 0.0 for i in below)


def assert_multi_finds_only(kitchen, text: str, key: str) -> None:
    """eig-multi finds ``key`` alone, with no more yes/no questions than eig (no second fault offered)."""
    multi = run(kitchen, text, [key], method="eig-multi")
    single = run(kitchen, text, [key], method="eig")
    assert [c.key for c in multi.constraints] == [key]
    assert multi.yes_no_questions == single.yes_no_questions


def test_multi_reads_a_forbidden_contrast_as_part_of_what_was_found(kitchen):
    assert_multi_finds_only(kitchen, "keep the cup over the bowl when you pour, and not over the plate",
                            "above(cup, bowl)")


def test_a_running_check_hears_what_the_sentence_names_before_the_failed_plan_is_weighed(kitchen):
    """With a check being made, weighing the failed plan's evidence is hundreds of questions
    to the planner process (the TUI's); the check is told what the words name first, then
    the posterior's ranking. The dialogue asks what it asked before."""

    class Watching(FakeGrounding):
        def __init__(self, *args):
            super().__init__(*args)
            self.calls: list[str] = []
            self.focused: list[list[str]] = []

        def violated(self, c):
            self.calls.append("evidence")
            return super().violated(c)

        def focus(self, constraints):
            self.calls.append("focus")
            self.focused.append([c.key for c in constraints])

    violated = {"min_distance(arm, alex_head, distance)", "upright(cup, angle)"}
    watching = Watching(violated)
    text = "you got way too close to Alex's head"
    outcome = run(kitchen, text, ["min_distance(arm, alex_head, distance)"], grounding=watching)
    assert watching.calls[0] == "focus" and "evidence" in watching.calls  # before any evidence is asked
    assert "min_distance(arm, alex_head, distance)" in watching.focused[0]
    assert len(watching.focused) >= 2  # and the posterior's after it
    plain = run(kitchen, text, ["min_distance(arm, alex_head, distance)"], grounding=FakeGrounding(violated))
    assert (outcome.constraint.key, outcome.yes_no_questions) == (plain.constraint.key, plain.yes_no_questions)
