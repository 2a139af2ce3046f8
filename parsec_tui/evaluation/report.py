"""The Markdown report: tables, the Fig. 4/5 style plots, and plain H1/H2 verdicts."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from parsec_tui.evaluation.plots import plot_by_explanation, plot_by_skill
from parsec_tui.evaluation.results import AVERAGINGS, BINS, PAIRED_CLAIMS, PAPER_METHODS, ScenarioResult
from parsec_tui.evaluation.stats import ALPHA, H1_TEXT, H2_TEXT, Verdict, format_p
from parsec_tui.session.repair import ROUNDS

AVERAGING_TITLE = {"by_explanation": "by explanation", "by_skill": "by skill"}


@dataclass
class RunInfo:
    command: str
    trials: int
    seed: int
    jobs: int
    timing: str  # RunTiming.describe()
    corpora: dict[str, str]  # scenario name -> explanations file
    grounding: bool = False  # dialogues got the failed plan's evidence
    noise: float = 0.0  # the simulated user's chance of a wrong answer


def _shown_path(path: str) -> str:
    """A corpus path relative to the working directory when it is inside it (a report is
    read on other machines; /home/someone/... says nothing there)."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except (ValueError, OSError):
        return path


def _cell(x: float | None, digits: int = 1) -> str:
    return "–" if x is None else f"{x:.{digits}f}"


def _escape(text: str) -> str:
    return text.replace("|", "\\|")


def _verdict_cell(v: Verdict) -> str:
    mark = {"holds": "**holds**", "contradicted": "**contradicted**"}.get(v.status, v.status)
    return mark


STATUS_ORDER = ("holds", "not significant", "does not hold", "contradicted", "n/a")
STATUS_PHRASE = {"holds": "holds", "not significant": "right direction but not significant",
                 "does not hold": "does not hold", "contradicted": "is contradicted", "n/a": "cannot be tested"}


def verdict_sentences(results: list[ScenarioResult]) -> list[str]:
    """One plain sentence per hypothesis and averaging: where it holds and where not."""
    lines = []
    for name, text in (("H1", H1_TEXT), ("H2", H2_TEXT)):
        for averaging in AVERAGINGS:
            cells: dict[str, list[str]] = {s: [] for s in STATUS_ORDER}
            for r in results:
                for bin_name in BINS:
                    a = r.analysis(bin_name, averaging)
                    cells[(a.h1 if name == "H1" else a.h2).status].append(f"{r.scenario}/{bin_name}")
            total = sum(len(v) for v in cells.values())
            parts = [f"{STATUS_PHRASE[s]} in {', '.join(where)}" for s, where in cells.items()
                     if where and s != "holds"]
            held = cells["holds"]
            head = (f"holds in {len(held)} of {total} task/bin cells"
                    + (f" ({', '.join(held)})" if held and len(held) < total else ""))
            lines.append(f"- **{name}** ({text}), {AVERAGING_TITLE[averaging]}: {head}"
                         + (f"; {'; '.join(parts)}." if parts else "."))
    return lines


def _tukey_table(w, r: ScenarioResult, averaging: str, family: str, only: set[str] | None = None) -> None:
    w("| bin | ANOVA | pair | mean difference | 95% CI | p | significant |")
    w("|---|---|---|---|---|---|---|")
    for bin_name in BINS:
        a = r.analysis(bin_name, averaging, family)
        pairs = [p for p in a.tukey if only is None or {p.a, p.b} & only]
        if not pairs:
            w(f"| {bin_name} | {a.anova.describe()} | – | – | – | – | – |")
        for k, p in enumerate(pairs):
            anova = a.anova.describe() if k == 0 else ""
            w(f"| {bin_name if k == 0 else ''} | {anova} | {p.a} − {p.b} | {p.diff:+.2f} | "
              f"[{p.ci[0]:+.2f}, {p.ci[1]:+.2f}] | {format_p(p.p)} | {'yes' if p.significant() else 'no'} |")
    w("")


def _first_cell(r: ScenarioResult, method: str) -> str:
    questions, found = r.first_round(method)
    return "–" if questions is None or found is None else f"{questions:.1f}, {found:.0%}"


def _recognised_cell(r: ScenarioResult, index: int, top: int = 4) -> str:
    rec = r.recognised(index)
    if not rec:
        return "nothing"
    cells = [f"{name} {v:.2f}" for name, v in list(rec.items())[:top]]
    return ", ".join(cells) + (f" (+{len(rec) - top})" if len(rec) > top else "")


def _ranking_cell(r: ScenarioResult, index: int) -> str:
    """The best-scored nodes and how many outrank the intended leaf: why tree-nlp and nlp
    ask what they ask."""
    rank = r.rankings[index] if index < len(r.rankings) else {}
    if not rank:
        return "–"
    top = ", ".join(f"{label} {score:.2f}" for label, score in rank.get("top", []))
    if "target" not in rank:
        return top
    return f"{top}; intended {rank['score']:.2f}: {rank['above']} above, {rank['level']} level"


def _misleading(r: ScenarioResult) -> str:
    """Plain facts about the corpus against the methods that read it."""
    lines = []
    blank = [i for i in range(len(r.explanations)) if not r.recognised(i)]
    lines.append(f"- {len(blank)} of {len(r.explanations)} explanations had no word the domain recognises"
                 + (f" ({', '.join(f'#{i + 1}' for i in blank)})" if blank else "") + ".")
    if "tree" in r.methods and "tree-nlp" in r.methods:
        worse = [i for i in range(len(r.explanations))
                 if r.methods["tree-nlp"].questions[i].mean() > r.methods["tree"].questions[i].mean()]
        lines.append(f"- tree-nlp needed more questions than tree on {len(worse)} of {len(r.explanations)} "
                     "explanations" + (f" ({', '.join(f'#{i + 1}' for i in worse)})" if worse else "") + ".")
    if "nlp" in r.methods and "tree-nlp" in r.methods:
        worse = [i for i in range(len(r.explanations))
                 if r.methods["tree-nlp"].questions[i].mean() > r.methods["nlp"].questions[i].mean()]
        lines.append(f"- tree-nlp needed more questions than nlp on {len(worse)} of {len(r.explanations)} "
                     "explanations" + (f" ({', '.join(f'#{i + 1}' for i in worse)})" if worse else "") + ".")
    return "\n".join(lines) + "\n"


def _verdicts(w, results: list[ScenarioResult]) -> None:
    """H1/H2 per task and bin, tree against tree-nlp as the paper writes it, and the paired tests."""
    w(f"H1: {H1_TEXT}. H2: {H2_TEXT}. *holds* = every claimed difference is in the claimed "
      "direction and significant in Tukey's HSD; *not significant* = right direction, not "
      "significant; *does not hold* = some difference goes the other way; *contradicted* = some "
      "difference goes significantly the other way.\n")
    w("\n".join(verdict_sentences(results)) + "\n")
    if any(r.has_extra_methods for r in results):
        w("The verdicts and this table test the paper's three methods as their own family (more "
          "methods in a Tukey family would change its p-values); every method run is compared in "
          "each task's *All methods* section.\n")
    w("| task | bin | ANOVA by explanation | H1 | H2 | ANOVA by skill | H1 | H2 |")
    w("|---|---|---|---|---|---|---|---|")
    for r in results:
        for bin_name in BINS:
            e, s = r.analysis(bin_name, "by_explanation"), r.analysis(bin_name, "by_skill")
            w(f"| {r.scenario} | {bin_name} | {e.anova.describe()} | {_verdict_cell(e.h1)} | "
              f"{_verdict_cell(e.h2)} | {s.anova.describe()} | {_verdict_cell(s.h1)} | {_verdict_cell(s.h2)} |")
    w("")

    if any(r.family("as-written") for r in results):
        w("### tree against tree-nlp, with ties ordered by the failed run and as the paper writes it\n")
        w("Tukey HSD p for tree − tree-nlp in each family of three: the paper's (nlp, tree, tree-nlp; "
          "nlp and tree-nlp order equal scores by the failed run's evidence) and the paper's methods "
          "as written (nlp-paper, tree, tree-nlp-paper; equal scores shuffled). Combined bin.\n")
        w("| task | tree | tree-nlp | by explanation | by skill | tree-nlp-paper | by explanation | by skill |")
        w("|---|---|---|---|---|---|---|---|")
        for r in results:
            if not r.family("as-written"):
                continue
            cells = [_cell(r.mean_questions("tree"), 2)]
            for family, method in (("paper", "tree-nlp"), ("as-written", "tree-nlp-paper")):
                cells.append(_cell(r.mean_questions(method), 2))
                for averaging in AVERAGINGS:
                    pair = next((p for p in r.analysis("combined", averaging, family).tukey
                                 if {p.a, p.b} == {"tree", method}), None)
                    cells.append("–" if pair is None else
                                 f"{format_p(pair.p)}{' (separated)' if pair.significant() else ''}")
            w(f"| {r.scenario} | " + " | ".join(cells) + " |")
        w("")

    w("### Supplementary: paired tests of the same claims\n")
    w("Every method saw the same explanations and trial seeds, so the data are paired. Tukey's HSD "
      "ignores the pairing and pools one variance over all methods, so nlp's long tail can hide a "
      "real difference between the two tree methods. Wilcoxon signed-rank over explanations (by "
      "explanation) and paired t over trials (by skill); mean difference in questions, negative = "
      "the first method asks fewer. Not corrected for multiple comparisons; the verdicts above stay "
      "with ANOVA + Tukey, as in the paper.\n")
    pairs = [f"{a} − {b}" for a, b in PAIRED_CLAIMS]
    w("| task | bin | averaging | " + " | ".join(pairs) + " |")
    w("|---|---|---|" + "---|" * len(pairs))
    for r in results:
        for bin_name in BINS:
            for averaging in AVERAGINGS:
                tests = {(t.a, t.b): t for t in r.paired(bin_name, averaging)}
                cells = []
                for a, b in PAIRED_CLAIMS:
                    t = tests.get((a, b))
                    cells.append("–" if t is None or t.p is None else f"{t.mean_diff:+.1f}, {format_p(t.p)}")
                w(f"| {r.scenario} | {bin_name} | {AVERAGING_TITLE[averaging]} | " + " | ".join(cells) + " |")
    w("")



def write_report(results: list[ScenarioResult], directory: str | Path, info: RunInfo) -> Path:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    fig4 = plot_by_explanation(results, directory / "fig4_by_explanation.png")
    fig5 = plot_by_skill(results, directory / "fig5_by_skill.png")
    methods = list(dict.fromkeys(m for r in results for m in r.methods))
    out: list[str] = []
    w = out.append
    w("# PARSEC evaluation: questions until every intended constraint is found\n")
    w(f"Command: `{info.command}`\n")
    w(
        f"{info.trials} trials per explanation (trial t uses seed {info.seed}+t, so the child order "
        f"is shuffled differently in each trial), methods {', '.join(methods)}, simulated user "
        f"answering for the scenario's intended constraint"
        f"{f' (wrong with probability {info.noise:g})' if info.noise else ' (always truthfully)'}, "
        f"{'with' if info.grounding else 'without'} the failed plan's evidence (grounding; nlp and tree-nlp "
        f"order equal scores by it, tree, nlp-paper and tree-nlp-paper ignore it). Metric: yes/no questions asked until "
        f"every intended constraint is found (follow-up value questions counted separately): while one is missing "
        f"the simulated person gives the same explanation again and another dialogue runs, excluding what is in "
        f"force{', on the evidence of the plan re-planned with it' if info.grounding else ''}, at most "
        f"{ROUNDS} rounds; *found* = all of them found, *rounds* = explanations given; *round 1* = the first "
        f"dialogue alone (its questions, and found = its first constraint is intended: the yardstick before rounds). Statistics: one-way ANOVA and "
        f"Tukey HSD, α = {ALPHA}. The same seed is used for every method and explanation within a "
        f"trial, so the tree method, which ignores the explanation, gives every explanation the "
        f"same numbers. Speed: {info.timing}.\n"
    )
    w("Explanations: " + ", ".join(f"{r.scenario}: `{_shown_path(info.corpora.get(r.scenario, '?'))}` "
                                    f"({len(r.explanations)}: {len(r.rows('high'))} high, "
                                    f"{len(r.rows('low'))} low)" for r in results) + "\n")

    w("## Verdicts\n")
    if not any(set(PAPER_METHODS) <= set(r.methods) for r in results):
        # H1 and H2 compare the paper's three: a run without them has nothing to test, and a
        # table of "cannot be tested" in every cell hid the numbers below
        w(f"H1 ({H1_TEXT}) and H2 ({H2_TEXT}) compare {', '.join(PAPER_METHODS)}; this run has "
          f"{', '.join(methods)}, so neither is tested (add `--methods {','.join(PAPER_METHODS)}`).\n")
    else:
        _verdicts(w, results)
    w("## Mean yes/no questions\n")
    w("| task | method | combined | high | low | sd by explanation | sd by skill | found (all) | rounds "
      "| round 1: questions, found | follow-ups | all questions | all, low |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        for m in r.methods:
            by_e, by_s = r.by_explanation(m), r.by_skill(m)
            w(f"| {r.scenario} | {m} | {_cell(r.mean_questions(m), 2)} | {_cell(r.mean_questions(m, 'high'), 2)} | "
              f"{_cell(r.mean_questions(m, 'low'), 2)} | {_cell(float(by_e.std(ddof=1)) if by_e.size > 1 else None)} | "
              f"{_cell(float(by_s.std(ddof=1)) if by_s.size > 1 else None, 2)} | "
              f"{r.found_rate(m):.0%} | {_cell(r.mean_rounds(m), 2)} | {_first_cell(r, m)} | "
              f"{_cell(r.mean_followups(m), 2)} | "
              f"{_cell(r.mean_all_questions(m), 2)} | {_cell(r.mean_all_questions(m, 'low'), 2)} |")
    w("")
    w(f"![Fig. 4 style: by explanation, per quality bin]({fig4.name})\n")
    w("*By explanation* (cf. the paper's Fig. 4): each explanation's mean over trials, averaged per "
      "quality bin; error bars are one standard deviation over the bin's explanations. Log scale.\n")
    w(f"![Fig. 5 style: by skill]({fig5.name})\n")
    w("*By skill* (cf. the paper's Fig. 5): each trial's mean over all explanations, averaged over "
      "trials; error bars are one standard deviation over trials. Log scale.\n")

    for r in results:
        w(f"## {r.title or r.scenario} (`{r.scenario}`)\n")
        w(f"Intended constraint{'s' if len(r.target) > 1 else ''}: `{' and '.join(r.target)}`.\n")
        for averaging in AVERAGINGS:
            w(f"### Tukey HSD, {AVERAGING_TITLE[averaging]} (nlp, tree, tree-nlp)\n")
            _tukey_table(w, r, averaging, "paper")
        if r.family("as-written"):
            for averaging in AVERAGINGS:
                w(f"### Tukey HSD, {AVERAGING_TITLE[averaging]}, the paper's methods as written "
                  "(nlp-paper, tree, tree-nlp-paper: equal scores shuffled)\n")
                _tukey_table(w, r, averaging, "as-written")
        if r.has_extra_methods:
            extra = [m for m in r.family("all") if m not in r.family("paper")]
            for averaging in AVERAGINGS:
                w(f"### All methods, {AVERAGING_TITLE[averaging]}: ANOVA over {', '.join(r.family('all'))}; "
                  f"Tukey pairs with {', '.join(extra)}\n")
                _tukey_table(w, r, averaging, "all", only=set(extra))
        w(_misleading(r))
        w("### Per explanation (mean yes/no questions over trials; rounds if more than one, found rate if below 100%)\n")
        w("*recognised*: the dictionary elements the explanation scored (v, III-C), best first. "
          "*best nodes*: the tree nodes with the highest III-D score, and how many nodes score "
          "above and level with the intended leaf (tree-nlp and nlp ask those first; level "
          "nodes come in shuffled order).\n")
        w("| # | quality | explanation | recognised | best nodes | " + " | ".join(r.methods) + " |")
        w("|---|---|---|---|---|" + "---|" * len(r.methods))
        for i, e in enumerate(r.explanations):
            cells = []
            for m, table in r.methods.items():
                cell = f"{table.questions[i].mean():.1f}"
                found = table.found[i].mean()
                rounds = table.rounds[i].mean() if table.rounds is not None else 1.0
                cell += "" if rounds == 1.0 else f" ({rounds:.1f} rounds)"
                cells.append(cell if found == 1.0 else f"{cell} ({found:.0%} found)")
            w(f"| {i + 1} | {e.quality or '–'} | {_escape(e.text)} | {_recognised_cell(r, i)} | "
              f"{_escape(_ranking_cell(r, i))} | " + " | ".join(cells) + " |")
        w("")
    path = directory / "report.md"
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path
