"""The study's tables and what is computed from them.

For each scenario and method the runner fills an explanations x trials table of yes/no
questions until every intended constraint was found, over every round the simulated
person explained (the paper's metric; follow-up value questions are kept apart),
follow-ups, whether every intended constraint was found, the rounds, and the first
round alone (the yardstick before rounds: its questions and whether its first
constraint was intended). ``ScenarioResult`` averages it the paper's
two ways and runs the statistics per quality bin; ``scenario_record`` is its JSON form.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from parsec_tui.evaluation.corpus import Explanation
from parsec_tui.evaluation.stats import (Anova, PairedTest, TukeyPair, Verdict, one_way_anova, paired_test,
                                         tukey_hsd, verdict)

BINS = ("low", "high", "combined")  # the paper's Fig. 4 order
AVERAGINGS = ("by_explanation", "by_skill")
PAPER_METHODS = ("nlp", "tree", "tree-nlp")
# The paper's methods as it writes them, equal scores shuffled (nlp and tree-nlp order
# them by the failed run): the same family, for comparison.
AS_WRITTEN_METHODS = ("nlp-paper", "tree", "tree-nlp-paper")
PAIRED_CLAIMS = (("tree-nlp", "nlp"), ("tree-nlp", "tree"), ("tree", "nlp"))  # lower, higher
# H1/H2 are about the paper's three methods, so they are tested in a family of exactly
# those three (adding methods to a Tukey family changes its p-values); "all" compares
# every method that was run; "as-written" is the paper's family with its methods as the
# paper writes them (only when all three were run).
FAMILIES = ("paper", "as-written", "all")


@dataclass
class MethodTable:
    """One method on one scenario: rows are explanations, columns are trials."""

    method: str
    questions: np.ndarray  # yes/no questions until every intended constraint was found (all rounds)
    followups: np.ndarray  # value questions (e.g. "how far?") on the way
    found: np.ndarray  # bool: every intended constraint was found (within the rounds allowed)
    choices: np.ndarray | None = None  # "what I noticed" questions (each one question; None: none asked)
    rounds: np.ndarray | None = None  # explanations the simulated person gave (None: one each)
    first_questions: np.ndarray | None = None  # the first round's yes/no questions (the yardstick before)
    first_found: np.ndarray | None = None  # bool: the first round's first constraint was intended (the same)
    repaired: np.ndarray | None = None  # bool: the plan in force at the end passes the intent (None: not measured)

    @property
    def all_questions(self) -> np.ndarray:
        """Every question the person answered: yes/no, value and choice questions."""
        extra = self.choices if self.choices is not None else 0
        return self.questions + self.followups + extra


@dataclass(frozen=True)
class Analysis:
    """ANOVA, Tukey HSD and the two hypotheses for one bin and one way of averaging."""

    methods: list[str]
    groups: dict[str, np.ndarray]
    anova: Anova
    tukey: list[TukeyPair]
    h1: Verdict
    h2: Verdict


@dataclass
class ScenarioResult:
    scenario: str
    title: str
    target: list[str]  # keys of the intended constraints
    explanations: list[Explanation]
    trials: int
    seed: int
    methods: dict[str, MethodTable] = field(default_factory=dict)
    scores: list[dict[str, float]] = field(default_factory=list)  # per explanation: element -> v
    rankings: list[dict] = field(default_factory=list)  # per explanation: runner.node_ranking

    def recognised(self, index: int) -> dict[str, float]:
        """The explanation's non-zero element scores, best first (empty: nothing recognised)."""
        if index >= len(self.scores):
            return {}
        return dict(sorted(self.scores[index].items(), key=lambda kv: (-kv[1], kv[0])))

    def rows(self, bin_name: str) -> np.ndarray:
        """Indices of the explanations in a quality bin ("combined" = all of them)."""
        if bin_name == "combined":
            return np.arange(len(self.explanations))
        return np.array([i for i, e in enumerate(self.explanations) if e.quality == bin_name], dtype=int)

    def by_explanation(self, method: str, bin_name: str = "combined") -> np.ndarray:
        """One value per explanation in the bin: its mean over trials."""
        table = self.methods[method].questions[self.rows(bin_name)]
        return table.mean(axis=1) if table.size else np.zeros(0)

    def by_skill(self, method: str, bin_name: str = "combined") -> np.ndarray:
        """One value per trial: the mean over the bin's explanations."""
        table = self.methods[method].questions[self.rows(bin_name)]
        return table.mean(axis=0) if table.size else np.zeros(0)

    def mean_questions(self, method: str, bin_name: str = "combined") -> float | None:
        table = self.methods[method].questions[self.rows(bin_name)]
        return float(table.mean()) if table.size else None

    def mean_all_questions(self, method: str, bin_name: str = "combined") -> float | None:
        table = self.methods[method].all_questions[self.rows(bin_name)]
        return float(table.mean()) if table.size else None

    def mean_choices(self, method: str) -> float:
        choices = self.methods[method].choices
        return float(choices.mean()) if choices is not None and choices.size else 0.0

    def found_rate(self, method: str) -> float:
        return float(self.methods[method].found.mean())

    def repaired_rate(self, method: str) -> float | None:
        repaired = self.methods[method].repaired
        return float(repaired.mean()) if repaired is not None and repaired.size else None

    def mean_followups(self, method: str) -> float:
        return float(self.methods[method].followups.mean())

    def mean_rounds(self, method: str) -> float:
        rounds = self.methods[method].rounds
        return float(rounds.mean()) if rounds is not None and rounds.size else 1.0

    def rounds_share(self, method: str) -> dict[str, float]:
        """The share of dialogues that took 1, 2, ... explanations."""
        rounds = self.methods[method].rounds
        if rounds is None or not rounds.size:
            return {"1": 1.0}
        return {str(int(n)): float((rounds == n).mean()) for n in np.unique(rounds)}

    def first_round(self, method: str, bin_name: str = "combined") -> tuple[float | None, float | None]:
        """(mean yes/no questions, found rate) of the first round alone, found meaning its
        first constraint is an intended one: the eval's yardstick before rounds."""
        table = self.methods[method]
        if table.first_questions is None or table.first_found is None:
            return None, None
        rows = self.rows(bin_name)
        questions, found = table.first_questions[rows], table.first_found[rows]
        return (float(questions.mean()) if questions.size else None, float(found.mean()) if found.size else None)

    def family(self, name: str) -> list[str]:
        if name == "paper":
            return [m for m in PAPER_METHODS if m in self.methods]
        if name == "as-written":
            return list(AS_WRITTEN_METHODS) if all(m in self.methods for m in AS_WRITTEN_METHODS) else []
        return list(self.methods)

    @property
    def has_extra_methods(self) -> bool:
        return len(self.family("all")) > len(self.family("paper"))

    def analysis(self, bin_name: str, averaging: str, family: str = "paper") -> Analysis:
        return self._analysis(bin_name, averaging, tuple(self.family(family)))

    @cached_property
    def _cache(self) -> dict:
        return {}

    def paired(self, bin_name: str, averaging: str) -> list[PairedTest]:
        """Supplementary paired tests of the H1/H2 claims (see ``stats.paired_test``)."""
        average = self.by_explanation if averaging == "by_explanation" else self.by_skill
        test = "wilcoxon" if averaging == "by_explanation" else "paired t"
        return [paired_test(a, average(a, bin_name), b, average(b, bin_name), test)
                for a, b in PAIRED_CLAIMS if a in self.methods and b in self.methods]

    def _analysis(self, bin_name: str, averaging: str, methods: tuple[str, ...]) -> Analysis:
        key = (bin_name, averaging, methods)
        if key not in self._cache:
            average = self.by_explanation if averaging == "by_explanation" else self.by_skill
            groups = {m: average(m, bin_name) for m in methods}
            pairs = tukey_hsd(groups)
            self._cache[key] = Analysis(list(methods), groups, one_way_anova(groups), pairs,
                                        verdict("H1", pairs), verdict("H2", pairs))
        return self._cache[key]


# --- JSON ---------------------------------------------------------------------------


def _num(x: float | None, digits: int = 4) -> float | None:
    """JSON has no nan/inf: undefined statistics become null."""
    if x is None or not math.isfinite(x):
        return None
    return round(float(x), digits)


def _anova_json(a: Anova) -> dict[str, Any]:
    out: dict[str, Any] = {"F": _num(a.F), "df": list(a.df), "p": _num(a.p, 8)}
    if a.note:
        out["note"] = a.note
    return out


def _tukey_json(pairs: list[TukeyPair], averaging: str, bin_name: str) -> list[dict[str, Any]]:
    return [
        {
            "a": p.a, "b": p.b, "averaging": averaging, "bin": bin_name,
            "mean_a": _num(p.mean_a), "mean_b": _num(p.mean_b), "mean_diff": _num(p.diff),
            "p": _num(p.p, 8), "ci": [_num(p.ci[0]), _num(p.ci[1])], "significant": p.significant(),
        }
        for p in pairs
    ]


def _verdict_json(v: Verdict) -> dict[str, Any]:
    return {
        "status": v.status,
        "comparisons": [
            {"lower": c.lower, "higher": c.higher, "mean_diff": _num(c.diff), "p": _num(c.p, 8), "status": c.status()}
            for c in v.comparisons
        ],
    }


def scenario_record(result: ScenarioResult) -> dict[str, Any]:
    methods = {}
    for name, table in result.methods.items():
        per_explanation = [
            {
                "text": e.text,
                "quality": e.quality,
                "mean_questions": _num(float(table.questions[i].mean())),
                "found_rate": _num(float(table.found[i].mean())),
                "repaired_rate": _num(float(table.repaired[i].mean())) if table.repaired is not None else None,
                "mean_followups": _num(float(table.followups[i].mean())),
                "mean_all_questions": _num(float(table.all_questions[i].mean())),
                "mean_rounds": _num(float(table.rounds[i].mean()) if table.rounds is not None else 1.0),
                "first_round": {
                    "mean_questions": _num(float(table.first_questions[i].mean()))
                    if table.first_questions is not None else None,
                    "found_rate": _num(float(table.first_found[i].mean())) if table.first_found is not None else None,
                },
                "scores": result.recognised(i),
                "ranking": result.rankings[i] if i < len(result.rankings) else {},
            }
            for i, e in enumerate(result.explanations)
        ]
        methods[name] = {
            "mean_questions": _num(result.mean_questions(name)),
            "found_rate": _num(result.found_rate(name)),  # every intended constraint found
            "repaired_rate": _num(result.repaired_rate(name)),  # the skill passes its intent at the end
            "mean_rounds": _num(result.mean_rounds(name)),
            "rounds": {n: _num(v) for n, v in result.rounds_share(name).items()},
            "first_round": {"mean_questions": _num(result.first_round(name)[0]),
                            "found_rate": _num(result.first_round(name)[1]),
                            "by_quality": {q: _num(result.first_round(name, q)[0]) for q in ("high", "low")}},
            "mean_followups": _num(result.mean_followups(name)),
            "mean_choice_questions": _num(result.mean_choices(name)),
            "mean_all_questions": _num(result.mean_all_questions(name)),
            "by_quality": {q: _num(result.mean_questions(name, q)) for q in ("high", "low")},
            "all_by_quality": {q: _num(result.mean_all_questions(name, q)) for q in ("high", "low")},
            "per_explanation": per_explanation,
        }
    def cell(bin_name: str, averaging: str, family: str) -> dict[str, Any]:
        a = result.analysis(bin_name, averaging, family)
        out = {"methods": a.methods, "anova": _anova_json(a.anova),
               "tukey": _tukey_json(a.tukey, averaging, bin_name)}
        if family == "paper":
            out["H1"], out["H2"] = _verdict_json(a.h1), _verdict_json(a.h2)
            out["paired"] = [{"a": t.a, "b": t.b, "test": t.test, "n": t.n, "mean_diff": _num(t.mean_diff),
                              "p": _num(t.p, 8)} for t in result.paired(bin_name, averaging)]
        return out

    analyses = {
        family: {bin_name: {averaging: cell(bin_name, averaging, family) for averaging in AVERAGINGS}
                 for bin_name in BINS}
        for family in FAMILIES if family != "as-written" or result.family(family)
    }
    return {
        "scenario": result.scenario,
        "title": result.title,
        "target": " and ".join(result.target),
        "targets": list(result.target),
        "trials": result.trials,
        "seed": result.seed,
        "explanations": len(result.explanations),
        "methods": methods,
        # Every method run, combined bin (the schema); each bin and the paper's
        # three-method family with the H1/H2 verdicts are under "analyses".
        "compared": result.family("all"),
        "anova": {a: analyses["all"]["combined"][a]["anova"] for a in AVERAGINGS},
        "tukey": [t for a in AVERAGINGS for t in analyses["all"]["combined"][a]["tukey"]],
        "hypotheses": {
            bin_name: {a: {h: analyses["paper"][bin_name][a][h]["status"] for h in ("H1", "H2")}
                       for a in AVERAGINGS}
            for bin_name in BINS
        },
        "analyses": analyses,
    }


def write_json(results: list[ScenarioResult], path: str | Path) -> None:
    path = Path(path)
    if path.parent != Path(""):
        path.parent.mkdir(parents=True, exist_ok=True)
    doc = {"scenarios": [scenario_record(r) for r in results]}
    path.write_text(json.dumps(doc, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
