"""Which WordNet similarity should feedback scoring use? A sweep over the corpus.

    python -m bench.similarity_study [--trials 10]

For each measure (exact words only, Wu-Palmer, path), threshold and number of senses,
runs nlp and tree-nlp with the simulated user on every corpus explanation and prints
the mean yes/no questions per task. The default of ``FeedbackScorer`` was chosen from
this table (README, "Feedback scoring").
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from parsec_tui.evaluation.corpus import load_corpus
from parsec_tui.scenario import SCENARIO_DIR, load_scenario

TASKS = ("handoff", "pouring", "cleaning")
CONFIGS = [("exact", 0.0, 3)] + [("wup", t, k) for t in (0.0, 0.7, 0.8, 0.85, 0.9) for k in (1, 3, 99)] \
    + [("path", t, 3) for t in (0.0, 0.2, 0.25, 0.34)]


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
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--corpus-dir", default=str(SCENARIO_DIR / "explanations"),
                        help="folder with handoff.txt, pouring.txt, cleaning.txt (e.g. data/heldout)")
    args = parser.parse_args(argv)
    scenarios = {t: load_scenario(SCENARIO_DIR / f"{t}.yaml") for t in TASKS}
    domain = scenarios["handoff"].domain
    tree = ParsecTree.build(domain)
    corpus = {t: [e.text for e in load_corpus(Path(args.corpus_dir) / f"{t}.txt")] for t in TASKS}
    wordnet = FeedbackScorer(domain).wn
    print(f"{'measure':8}{'thr':>5}{'senses':>7}  " + "  ".join(f"{t:>15}" for t in TASKS) + "  tree-nlp mean")
    print(f"{'':20}  " + "  ".join(f"{'nlp / tree-nlp':>15}" for _ in TASKS))
    for measure, threshold, senses in CONFIGS:
        scorer = FeedbackScorer(domain, measure=measure, threshold=threshold, max_senses=senses, wordnet=wordnet)
        row = {(t, m): mean_questions(scorer, tree, scenarios[t], corpus[t], m, args.trials)
               for t in TASKS for m in ("nlp", "tree-nlp")}
        cells = "  ".join(f"{row[(t, 'nlp')]:7.1f} /{row[(t, 'tree-nlp')]:6.1f}" for t in TASKS)
        overall = statistics.mean(row[(t, "tree-nlp")] for t in TASKS)
        print(f"{measure:8}{threshold:5.2f}{senses:7d}  {cells}  {overall:8.2f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
