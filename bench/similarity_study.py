"""Which feedback scoring (III-C)? A sweep over the corpus and the held-out explanations.

    python -m bench.similarity_study [--trials 20] [--domain FILE]

For each scoring (measure, threshold, senses, and the rule that turns a word's
similarities into element scores) runs nlp and tree-nlp with the simulated user on every
explanation of each set and prints the mean yes/no questions per task, the sets side by
side. The defaults of ``FeedbackScorer`` were chosen from this table (README, "Feedback
scoring"). ``--domain`` scores with another domain file (e.g. the kitchen domain before
its words were rebuilt) for the same scenarios.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.domain import load_domain
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from parsec_tui.evaluation.corpus import load_corpus
from parsec_tui.scenario import SCENARIO_DIR, load_scenario

TASKS = ("handoff", "pouring", "cleaning")
REPO = Path(__file__).resolve().parents[1]
SETS = {"corpus": SCENARIO_DIR / "explanations", "held-out": REPO / "data" / "heldout"}

BEFORE = dict(assign="all", sense_order="wordnet", things_as_nouns=False)  # the first scoring
NEW = dict(assign="kind", sense_order="frequency", things_as_nouns=True)  # FeedbackScorer's default
CONFIGS = [
    ("exact words only", dict(measure="exact")),
    ("Wu-Palmer >= 0.8, 3 senses, every element (the first default)", dict(BEFORE)),
    ("  + a word supports only the element it names best (over all of D)", dict(BEFORE, assign="best")),
    ("  + ... types and values choosing apart", dict(BEFORE, assign="kind")),
    ("  + a word's most frequent readings (SemCor), not nouns first", dict(BEFORE, assign="kind", sense_order="frequency")),
    ("  + a thing is named by a noun (new default)", dict(NEW)),
    ("new default, every element scores (no explaining away)", dict(NEW, assign="all")),
    ("new default, one choice over all of D (types compete with values)", dict(NEW, assign="best")),
    ("new default, without phrases", dict(NEW, phrases=False)),
    ("new default, no threshold", dict(NEW, threshold=0.0)),
    ("new default, Wu-Palmer >= 0.7", dict(NEW, threshold=0.7)),
    ("new default, Wu-Palmer >= 0.9", dict(NEW, threshold=0.9)),
    ("new default, 1 sense", dict(NEW, max_senses=1)),
    ("new default, path >= 0.25", dict(NEW, measure="path", threshold=0.25)),
]


def mean_questions(scorer, tree, scenario, texts, method, trials) -> float:
    counts = []
    for text in texts:
        scores = scorer.score(text)
        for seed in range(trials):
            dialogue = Dialogue(tree, None, text, method, seed=seed, scores=scores)
            user = SimulatedUser(scenario.domain, scenario.intended)
            while dialogue.question is not None:
                dialogue.answer(user.respond(dialogue.question))
            counts.append(dialogue.outcome.yes_no_questions)
    return statistics.mean(counts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--domain", help="score with this domain file instead of the scenarios' own")
    parser.add_argument("--only", type=int, nargs="*", help="run only these rows (0-based)")
    args = parser.parse_args(argv)
    scenarios = {t: load_scenario(SCENARIO_DIR / f"{t}.yaml") for t in TASKS}
    domain = load_domain(args.domain) if args.domain else scenarios["handoff"].domain
    tree = ParsecTree.build(domain)
    sets = {name: {t: [e.text for e in load_corpus(folder / f"{t}.txt")] for t in TASKS}
            for name, folder in SETS.items()}
    wordnet = FeedbackScorer(domain).wn
    print("| scoring | " + " | ".join(f"{name} tree-nlp (h / p / c, mean)" for name in sets)
          + " | corpus nlp (h / p / c) |")
    print("|---|" + "---|" * (len(sets) + 1))
    for k, (label, options) in enumerate(CONFIGS):
        if args.only and k not in args.only:
            continue
        scorer = FeedbackScorer(domain, wordnet=wordnet, **options)
        cells = []
        for name, texts in sets.items():
            row = [mean_questions(scorer, tree, scenarios[t], texts[t], "tree-nlp", args.trials) for t in TASKS]
            cells.append(" / ".join(f"{x:.1f}" for x in row) + f" ({statistics.mean(row):.2f})")
        nlp = [mean_questions(scorer, tree, scenarios[t], sets["corpus"][t], "nlp", args.trials) for t in TASKS]
        cells.append(" / ".join(f"{x:.0f}" for x in nlp))
        print(f"| {label} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
