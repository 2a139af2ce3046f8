"""The JSON schema of `eval --json` and the Markdown report, on a synthetic study."""

import json

import numpy as np
import pytest

from parsec_tui.evaluation.corpus import Explanation
from parsec_tui.evaluation.report import RunInfo, write_report
from parsec_tui.evaluation.results import MethodTable, ScenarioResult, write_json

METHOD_MEANS = {"nlp": 30.0, "tree": 15.0, "tree-nlp": 5.0}


def synthetic_result(name="handoff", n_explanations=6, trials=8, seed=0) -> ScenarioResult:
    rng = np.random.default_rng(seed)
    explanations = [
        Explanation(f"explanation {i} | with a bar", "high" if i % 2 else "low", i + 1) for i in range(n_explanations)
    ]
    result = ScenarioResult(name, name.title(), ["upright(cup, angle)"], explanations, trials, 100)
    for method, mean in METHOD_MEANS.items():
        questions = rng.poisson(mean, size=(n_explanations, trials)).astype(float)
        found = np.ones_like(questions, dtype=bool)
        found[0, 0] = method != "nlp"  # one miss, so found_rate < 1 shows up
        result.methods[method] = MethodTable(method, questions, np.ones_like(questions), found)
    return result


def check_number(x, nullable=False):
    assert (nullable and x is None) or isinstance(x, (int, float)), x


def check_anova(a):
    assert set(a) >= {"F", "df", "p"}
    check_number(a["F"], nullable=True)
    check_number(a["p"], nullable=True)
    assert len(a["df"]) == 2 and all(isinstance(d, int) for d in a["df"])


def test_json_schema(tmp_path):
    results = [synthetic_result("handoff"), synthetic_result("pouring", seed=1)]
    path = tmp_path / "sub" / "eval.json"
    write_json(results, path)
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert list(doc) == ["scenarios"] and len(doc["scenarios"]) == 2
    record = doc["scenarios"][0]
    assert record["scenario"] == "handoff" and record["target"] == "upright(cup, angle)"
    assert set(record["methods"]) == set(METHOD_MEANS)
    for name, method in record["methods"].items():
        for key in ("mean_questions", "found_rate", "mean_followups"):
            check_number(method[key])
        assert set(method["by_quality"]) == {"high", "low"}
        for q in method["by_quality"].values():
            check_number(q)
        assert len(method["per_explanation"]) == 6
        for row in method["per_explanation"]:
            assert set(row) >= {"text", "quality", "mean_questions", "found_rate"}
            assert row["quality"] in ("high", "low")
    assert record["methods"]["nlp"]["found_rate"] == pytest.approx(1 - 1 / 48, abs=1e-4)
    assert record["methods"]["nlp"]["per_explanation"][0]["text"] == "explanation 0 | with a bar"
    # The paper's degrees of freedom: 3 methods x 6 explanations, 3 methods x 8 trials.
    check_anova(record["anova"]["by_explanation"])
    check_anova(record["anova"]["by_skill"])
    assert record["anova"]["by_explanation"]["df"] == [2, 15]
    assert record["anova"]["by_skill"]["df"] == [2, 21]
    assert len(record["tukey"]) == 6  # 3 pairs x 2 averagings
    for pair in record["tukey"]:
        assert set(pair) >= {"a", "b", "mean_diff", "p", "ci", "significant", "averaging"}
        assert isinstance(pair["significant"], bool)
    for bin_name in ("low", "high", "combined"):
        for averaging in ("by_explanation", "by_skill"):
            cell = record["analyses"]["paper"][bin_name][averaging]
            check_anova(cell["anova"])
            assert cell["H1"]["status"] == "holds" and cell["H2"]["status"] == "holds"
            assert [(t["a"], t["b"]) for t in cell["paired"]] == [
                ("tree-nlp", "nlp"), ("tree-nlp", "tree"), ("tree", "nlp")]
            assert all(t["mean_diff"] < 0 for t in cell["paired"])


def test_extra_methods_are_compared_but_do_not_enter_the_hypotheses(tmp_path):
    result = synthetic_result()
    table = result.methods["tree-nlp"]
    result.methods["oracle"] = MethodTable("oracle", np.ones_like(table.questions), table.followups, table.found)
    write_json([result], tmp_path / "x.json")
    record = json.loads((tmp_path / "x.json").read_text())["scenarios"][0]
    assert record["compared"] == ["nlp", "tree", "tree-nlp", "oracle"]
    assert record["anova"]["by_explanation"]["df"] == [3, 20]  # every method run
    assert len(record["tukey"]) == 2 * 6
    paper = record["analyses"]["paper"]["combined"]["by_explanation"]
    assert paper["methods"] == ["nlp", "tree", "tree-nlp"] and paper["anova"]["df"] == [2, 15]
    assert "H1" not in record["analyses"]["all"]["combined"]["by_explanation"]
    assert record["hypotheses"]["combined"]["by_skill"] == {"H1": "holds", "H2": "holds"}


def test_json_undefined_statistics_are_null(tmp_path):
    # One explanation: no spread by explanation, so ANOVA by explanation is undefined.
    result = synthetic_result(n_explanations=1)
    write_json([result], tmp_path / "one.json")
    record = json.loads((tmp_path / "one.json").read_text())["scenarios"][0]
    assert record["anova"]["by_explanation"]["F"] is None
    assert record["methods"]["nlp"]["by_quality"]["high"] is None
    assert record["analyses"]["paper"]["combined"]["by_explanation"]["H1"]["status"] == "n/a"
    assert record["hypotheses"]["combined"]["by_explanation"] == {"H1": "n/a", "H2": "n/a"}


def test_report_writes_markdown_and_plots(tmp_path):
    results = [synthetic_result(t, seed=k) for k, t in enumerate(["handoff", "pouring", "cleaning"])]
    info = RunInfo("parsec-tui eval ...", 8, 100, 2, "1.5 s", {"handoff": "scenarios/explanations/handoff.txt"})
    path = write_report(results, tmp_path / "report", info)
    text = path.read_text(encoding="utf-8")
    assert (tmp_path / "report" / "fig4_by_explanation.png").stat().st_size > 1000
    assert (tmp_path / "report" / "fig5_by_skill.png").stat().st_size > 1000
    assert "Supplementary: paired tests" in text
    assert "## Verdicts" in text and "**H1**" in text and "**H2**" in text
    assert "holds in 9 of 9 task/bin cells" in text
    assert "F(2, 15) = " in text and "F(2, 21) = " in text
    assert "explanation 0 \\| with a bar" in text  # table cells escape the bar


def test_report_shows_why_a_count_is_high(tmp_path):
    # per explanation: the best-scored tree nodes and how many nodes outrank the intended leaf
    from parsec_tui.core.domain import load_domain
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.evaluation.runner import node_ranking
    from pathlib import Path

    domain = load_domain(Path(__file__).resolve().parents[2] / "scenarios/domains/kitchen.yaml")
    tree = ParsecTree.build(domain)
    values = {"cup": 1.0, "angle": 1.0, "plate": 0.95}
    ranking = node_ranking(tree, values, ["upright(cup, angle)"])
    assert ranking["top"][0] == ["cup + angle", 2.5]
    assert ranking["score"] == 2.5 and ranking["above"] == 0 and ranking["level"] >= 1
    assert node_ranking(tree, {}, ["upright(cup, angle)"])["above"] > 0  # ε nodes first

    result = synthetic_result("handoff", n_explanations=2)
    result.rankings = [ranking, {}]
    path = write_report([result], tmp_path / "r", RunInfo("eval", 8, 100, 2, "1 s", {}))
    text = path.read_text(encoding="utf-8")
    assert "| best nodes |" in text
    assert "cup + angle 2.50" in text and "intended 2.50: 0 above" in text
    doc = tmp_path / "e.json"
    write_json([result], doc)
    row = json.loads(doc.read_text())["scenarios"][0]["methods"]["tree-nlp"]["per_explanation"][0]
    assert row["ranking"]["target"] == "upright(cup, angle)"


def test_the_paper_as_written_is_tested_as_its_own_family(tmp_path):
    result = synthetic_result("pouring")
    write_json([result], tmp_path / "three.json")
    assert "as-written" not in json.loads((tmp_path / "three.json").read_text())["scenarios"][0]["analyses"]
    rng = np.random.default_rng(7)
    for method, mean in (("nlp-paper", 60.0), ("tree-nlp-paper", 12.0)):
        questions = rng.poisson(mean, size=result.methods["tree"].questions.shape).astype(float)
        result.methods[method] = MethodTable(method, questions, np.ones_like(questions),
                                             np.ones_like(questions, dtype=bool))
    write_json([result], tmp_path / "five.json")
    record = json.loads((tmp_path / "five.json").read_text())["scenarios"][0]
    written = record["analyses"]["as-written"]["combined"]["by_skill"]
    assert written["methods"] == ["nlp-paper", "tree", "tree-nlp-paper"] and written["anova"]["df"] == [2, 21]
    assert record["analyses"]["paper"]["combined"]["by_skill"]["methods"] == ["nlp", "tree", "tree-nlp"]
    text = write_report([result], tmp_path / "r", RunInfo("eval", 8, 100, 2, "1 s", {})).read_text()
    assert "the paper's methods as written (nlp-paper, tree, tree-nlp-paper" in text
    row = next(line for line in text.splitlines() if line.startswith("| pouring | 1"))
    assert row.count("(separated)") >= 2  # tree 15 vs tree-nlp 5 and vs tree-nlp-paper 12, 48 values each


def test_a_run_without_the_papers_three_methods_says_so_once(tmp_path):
    """H1/H2 compare nlp, tree and tree-nlp: without them the report says so in one line
    instead of a table of 'cannot be tested' in every cell, and the means follow."""
    result = synthetic_result("pouring")
    del result.methods["nlp"], result.methods["tree"]
    text = write_report([result], tmp_path / "r", RunInfo("eval", 8, 100, 2, "1 s", {})).read_text()
    assert "so neither is tested (add `--methods nlp,tree,tree-nlp`)" in text
    assert "cannot be tested" not in text and "| task | bin | ANOVA by explanation" not in text
    row = next(line for line in text.splitlines() if line.startswith("| pouring | tree-nlp |"))
    assert row.split(" | ")[2].count(".") == 1 and len(row.split(" | ")[2].split(".")[1]) == 2  # 2 decimals
    full = write_report([synthetic_result("pouring")], tmp_path / "f", RunInfo("eval", 8, 100, 2, "1 s", {}))
    assert "| task | bin | ANOVA by explanation" in full.read_text()
