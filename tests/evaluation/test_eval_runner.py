"""The runner and the eval command on the real scenarios, with a few trials."""

import json

import numpy as np
import pytest

from parsec_tui.cli import main
from parsec_tui.core.state import DialogueState
from parsec_tui.core.methods import METHODS, QueryMethod, register_method
from parsec_tui.commands.eval import build_tasks
from parsec_tui.evaluation.runner import run_study

CORPUS = "high|Keep the cup upright so it does not spill.\nlow|that was bad\n\n# a comment\nlow|be careful\n"


@pytest.fixture
def corpus(tmp_path):
    path = tmp_path / "handoff_small.txt"
    path.write_text(CORPUS, encoding="utf-8")
    return path


def test_study_tables_and_determinism(corpus):
    tasks = build_tasks(["handoff"], str(corpus))
    methods = ["nlp", "tree", "tree-nlp"]
    (serial,), timing = run_study(tasks, methods, trials=4, seed=7, jobs=1)
    assert timing.dialogues == 3 * 3 * 4 and timing.cpu_s > 0
    assert [e.quality for e in serial.explanations] == ["high", "low", "low"]
    for m in methods:
        table = serial.methods[m]
        assert table.questions.shape == (3, 4)
        assert table.found.all()  # a truthful simulated user always reaches the target
        assert (table.questions >= 1).all()
        assert (table.followups == 1).all()  # upright(cup, angle) asks the angle once
    # The tree method ignores the explanation and trial t has the same seed for all.
    tree = serial.methods["tree"].questions
    assert (tree == tree[0]).all()
    assert len(set(tree[0])) > 1  # ...but the shuffles differ between trials
    # A clear explanation beats a vague one for the methods that read it.
    assert serial.by_explanation("tree-nlp")[0] < serial.by_explanation("tree-nlp")[1]
    # Same seeds in two worker processes give the same numbers.
    (parallel,), _ = run_study(tasks, methods, trials=4, seed=7, jobs=2)
    for m in methods:
        assert np.array_equal(serial.methods[m].questions, parallel.methods[m].questions)


def test_eval_command_writes_json_and_report(corpus, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["eval", "handoff", "--explanations", str(corpus), "--trials", "3", "--jobs", "1", "--grounding", "none",
                 "--methods", "tree-nlp,nlp", "--json", str(out / "e.json"), "--report", str(out)])
    assert code == 0
    record = json.loads((out / "e.json").read_text())["scenarios"][0]
    assert record["scenario"] == "handoff" and record["target"] == "upright(cup, angle)"
    assert list(record["methods"]) == ["tree-nlp", "nlp"]
    assert record["anova"]["by_skill"]["df"] == [1, 4]
    assert (out / "report.md").exists() and (out / "fig4_by_explanation.png").exists()
    rows = record["methods"]["nlp"]["per_explanation"]
    assert rows[0]["scores"]["cup"] == 1.0 and rows[1]["scores"] == {}  # "that was bad"
    assert "| 2 | low | that was bad | nothing |" in (out / "report.md").read_text()
    printed = capsys.readouterr().out
    assert "tree-nlp" in printed and "wrote" in printed


def test_report_alone_also_writes_its_json(corpus, tmp_path):
    assert main(["eval", "handoff", "--explanations", str(corpus), "--trials", "2", "--jobs", "1", "--grounding", "none",
                 "--methods", "tree", "--quiet", "--report", str(tmp_path)]) == 0
    assert json.loads((tmp_path / "eval.json").read_text())["scenarios"][0]["trials"] == 2


@pytest.mark.parametrize(
    "argv, message",
    [
        (["eval", "handoff", "--methods", "nlp,psychic"], "unknown method 'psychic' (choose from: "),
        (["eval", "handoff", "pouring", "--explanations", "x.txt"], "exactly one SCENARIO"),
        (["eval", "handoff", "--trials", "0"], "--trials must be at least 1"),
        (["eval", "handoff", "--jobs", "0"], "--jobs must be at least 1"),
        (["eval", "no_such_scenario"], "no such scenario file"),
        (["eval", "handoff", "--explanations", "missing.txt"], "missing.txt: file not found"),
    ],
)
def test_bad_input_gives_one_clear_line(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_bad_corpus_line_is_reported_with_its_line(tmp_path, capsys):
    bad = tmp_path / "bad.txt"
    bad.write_text("high|fine\nmedium|not a label\n", encoding="utf-8")
    assert main(["eval", "handoff", "--explanations", str(bad)]) == 2
    assert f"{bad}, line 2: unknown quality label 'medium'" in capsys.readouterr().err


@pytest.fixture
def leaf_order_method():
    @register_method("test-leaf-order", "ask the leaves in tree order (a test plug-in)")
    class LeafOrder(QueryMethod):
        def run(self, state: DialogueState, explanation: str):
            for leaf in state.tree.leaves:
                if (yield from state.ask(leaf)) == "yes":
                    return (yield from state.resolve(leaf.constraint))
            return None

    yield "test-leaf-order"
    del METHODS["test-leaf-order"]


def test_a_registered_method_plugs_in_by_name(leaf_order_method, corpus):
    tasks = build_tasks(["handoff"], str(corpus))
    (result,), _ = run_study(tasks, [leaf_order_method, "tree"], trials=2, seed=0, jobs=1)
    table = result.methods[leaf_order_method]
    assert table.found.all()
    assert len(set(table.questions.ravel())) == 1  # deterministic order: same count everywhere


def test_unwritable_outputs_are_said_before_the_study_runs(tmp_path, capsys):
    a_file = tmp_path / "taken"
    a_file.write_text("x")
    for extra, message in ((["--json", str(tmp_path)], "it is a directory"),
                           (["--report", str(a_file)], "it is a file, not a folder")):
        assert main(["eval", "handoff", "--methods", "nlp", "--trials", "1", *extra]) == 2
        captured = capsys.readouterr()
        assert "cannot write" in captured.err and message in captured.err
        assert "dialogues in" not in captured.out  # no dialogue ran


def test_grounded_noisy_eval_gives_the_failed_plan_to_every_dialogue(corpus, tmp_path, monkeypatch):
    """--grounding plan (the default) plans the failed skill once; the feasibility check
    is stubbed out here (it re-plans ~160 candidates) by a cached empty one."""
    from parsec_tui.planning import feasibility, feasibility_cache

    for module in (feasibility, feasibility_cache):
        monkeypatch.setattr(module, "load_cached", lambda scenario: {})
    out = tmp_path / "out"
    common = ["eval", "handoff", "--explanations", str(corpus), "--trials", "3", "--jobs", "1",
              "--methods", "tree-nlp,eig", "--quiet"]
    assert main([*common, "--grounding", "none", "--json", str(tmp_path / "plain.json")]) == 0
    assert main([*common, "--json", str(tmp_path / "grounded.json")]) == 0
    plain = json.loads((tmp_path / "plain.json").read_text())["scenarios"][0]["methods"]
    grounded = json.loads((tmp_path / "grounded.json").read_text())["scenarios"][0]["methods"]
    # The failed plan tips the cup 62°: evidence that "that was bad" is about the cup.
    vague = lambda m: m["eig"]["per_explanation"][1]["mean_questions"]  # noqa: E731
    assert vague(grounded) < vague(plain)
    assert main([*common, "--noise", "0.3", "--report", str(out)]) == 0
    noisy = json.loads((out / "eval.json").read_text())["scenarios"][0]["methods"]
    counts = lambda m: [e["mean_questions"] for e in m["tree-nlp"]["per_explanation"]]  # noqa: E731
    assert counts(noisy) != counts(grounded)  # the wrong answers reached the simulated user
    report = (out / "report.md").read_text()
    assert "wrong with probability 0.3" in report and "with the failed plan's evidence" in report


def test_noise_must_be_a_probability_below_a_half(capsys):
    assert main(["eval", "handoff", "--noise", "0.7"]) == 2
    assert "--noise must be a probability below 0.5" in capsys.readouterr().err


def test_a_scenario_with_nothing_to_plan_is_evaluated_without_grounding(tmp_path, capsys):
    from pathlib import Path

    domain = Path(__file__).resolve().parents[2] / "scenarios/domains/kitchen.yaml"
    scenario = tmp_path / "words_only.yaml"
    scenario.write_text(f"name: words_only\ntitle: t\ndomain: {domain}\n"
                        "intended:\n  - {constraint: \"upright(cup, angle)\", values: {angle: 20 deg}}\n")
    corpus = tmp_path / "c.txt"
    corpus.write_text("high|keep the mug level\n")
    assert main(["eval", str(scenario), "--explanations", str(corpus), "--trials", "2", "--jobs", "1",
                 "--methods", "eig", "--json", str(tmp_path / "e.json")]) == 0
    assert "no scene/skill to plan" in capsys.readouterr().err
    assert json.loads((tmp_path / "e.json").read_text())["scenarios"][0]["methods"]["eig"]["found_rate"] == 1.0


def test_eval_plans_nothing_when_no_chosen_method_reads_the_failed_plan(corpus, tmp_path, monkeypatch, capsys):
    """The paper's methods as written never read the failed plan: with the default --grounding plan,
    eval neither plans the skill nor runs the feasibility check, and the numbers are those
    of --grounding none."""
    from parsec_tui.planning import feasibility
    from parsec_tui.planning.scenario_planner import ScenarioPlanner

    def no_planning(*args, **kwargs):
        raise AssertionError("planned for methods that do not read the plan")

    monkeypatch.setattr(ScenarioPlanner, "from_scenario", no_planning)  # the rounds' planner too
    monkeypatch.setattr(feasibility, "feasibility_for", no_planning)
    common = ["eval", "handoff", "--explanations", str(corpus), "--trials", "2", "--jobs", "1",
              "--methods", "nlp-paper,tree,tree-nlp-paper"]
    assert main([*common, "--json", str(tmp_path / "default.json")]) == 0
    assert "reads the failed plan, so nothing is planned" in " ".join(capsys.readouterr().err.split())
    assert main([*common, "--grounding", "none", "--quiet", "--json", str(tmp_path / "none.json")]) == 0
    default = json.loads((tmp_path / "default.json").read_text())["scenarios"][0]["methods"]
    plain = json.loads((tmp_path / "none.json").read_text())["scenarios"][0]["methods"]
    assert default == plain


def test_sets_run_every_scenario_on_every_folder(tmp_path):
    # one study over the corpus and a held-out folder: a task per (scenario, folder)
    first, second = tmp_path / "corpus", tmp_path / "heldout"
    for folder, text in ((first, CORPUS), (second, "high|hold the mug level\n")):
        folder.mkdir()
        (folder / "handoff.txt").write_text(text, encoding="utf-8")
    tasks = build_tasks(["handoff"], None, [str(first), str(second)])
    assert [t.name for t in tasks] == ["handoff (corpus)", "handoff (heldout)"]
    assert [len(t.explanations) for t in tasks] == [3, 1]
    results, _ = run_study(tasks, ["tree-nlp"], trials=2, seed=0, jobs=1)
    assert [r.scenario for r in results] == ["handoff (corpus)", "handoff (heldout)"]
    (second / "handoff.txt").unlink()
    from parsec_tui.yamlio import FileError

    with pytest.raises(FileError):
        build_tasks(["handoff"], None, [str(first), str(second)])
    assert main(["eval", "handoff", "--sets", str(first), "--explanations", str(first / "handoff.txt")]) == 2


def test_a_skill_that_cannot_be_planned_is_evaluated_without_plan_evidence(monkeypatch):
    """A scenario whose trained skill the solver cannot do stops a repair session before any
    dialogue; eval measures its dialogues without plan evidence instead of 0 questions, 0 found."""
    from parsec_tui.evaluation.rounds import Unplanned
    from parsec_tui.evaluation.runner import eval_planner
    from parsec_tui.planning import scenario_planner
    from parsec_tui.scenario import load_scenario

    class NoMotion:
        trajectory, solver_success, success, fault = "a trajectory", False, False, "no motion does the task"

    class Planner:
        def plan(self, active, **_):
            return NoMotion()

    from parsec_tui.evaluation import runner

    said = []
    monkeypatch.setattr(scenario_planner.ScenarioPlanner, "from_scenario", classmethod(lambda cls, sc: Planner()))
    monkeypatch.setattr(runner.log, "warning", lambda message, *args: said.append(message % args))
    assert isinstance(eval_planner(load_scenario("handoff"), grounding=True), Unplanned)
    assert len(said) == 1 and "cannot be planned" in said[0] and "no motion does the task" in said[0]


def test_a_domain_file_among_the_scenarios_is_passed_over_saying_so(tmp_path, capsys):
    # `eval mine/*.yaml` took a docs-only author's own domain, kept beside the scenarios, for
    # a scenario and stopped at its 'extends' field
    from parsec_tui.errors import NotAScenarioError
    from parsec_tui.resources import scenarios_dir

    domain = tmp_path / "dining.yaml"
    domain.write_text("extends: kitchen.yaml\nadd_values: {objects: {candle: {label: the candle, "
                      "exact: [candle], similar: [candle.n.01]}}}\n")
    tasks = build_tasks([str(domain), "handoff"], None, [str(scenarios_dir() / "explanations")])
    assert [t.name for t in tasks] == ["handoff (explanations)"]
    err = capsys.readouterr().err
    assert f"skipped {domain}" in err and "this is a domain file (it has 'add_values')" in err
    with pytest.raises(NotAScenarioError, match="domain file .*'domain:' field"):
        build_tasks([str(domain)], None)  # alone, it is the error it is
    with pytest.raises(ValueError, match="none of the files given is a scenario"):
        build_tasks([str(domain), str(domain)], None)


def test_repaired_is_measured_beside_found(tmp_path):
    # found asks only for the intended constraint, whatever its value: "more slowly" read as
    # a top speed a little under the failed run's (about 1 m/s) is found, and leaves the
    # skill failing its intent (at most 30 cm/s); a sentence that says 25 cm/s repairs it
    corpus = tmp_path / "bottle_to_sam.txt"
    corpus.write_text("high|move the bottle more slowly\nhigh|move the bottle more slowly, 25 cm/s at most\n")
    tasks = build_tasks(["bottle_to_sam"], str(corpus))
    # the yardstick before session 14: the person stops once found (eval --until found)
    (result,), _ = run_study(tasks, ["eig-multi"], trials=1, seed=0, jobs=1, grounding=True, found_is_enough=True)
    table = result.methods["eig-multi"]
    assert table.found.all()
    assert table.repaired.tolist() == [[False], [True]]
    assert result.repaired_rate("eig-multi") == 0.5
    # the default: a person whose skill still fails goes on ("Still too fast.") until it works
    (result,), _ = run_study(tasks, ["eig-multi"], trials=1, seed=0, jobs=1, grounding=True)
    table = result.methods["eig-multi"]
    assert table.found.all() and table.repaired.all()
    assert table.rounds.tolist()[0][0] > 1 and table.rounds.tolist()[1] == [1]
