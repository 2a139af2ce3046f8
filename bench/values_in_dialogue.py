"""Values read from explanations that land in the dialogue (what ``parsec-tui eval`` does not
measure: value-reading accuracy, and, for quick looks, failures per explanation).

    .venv/bin/python -m bench.values_in_dialogue --grounding           # project corpus
    .venv/bin/python -m bench.values_in_dialogue --corpus data/heldout --grounding --noise 0.1

For every task, explanation, method and trial it drives the core ``Dialogue`` with the
core ``SimulatedUser`` (as eval does). ``--grounding`` gives every dialogue what eval and
the TUI give it: the failed plan's ``PlanGrounding`` with the feasibility screen
(``evaluation.runner.failed_plan_grounding``; the paper's methods ignore it). A value is "read correctly" when the explanation states a quantity of the
intended constraint's type (found by a plain regex on digits/number words + unit words,
independent of our parser), the found constraint carries the intended value (within 5%,
so "a foot" counts for 30 cm), and no follow-up was asked.
"""

from __future__ import annotations

import argparse
import re
import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.tree import ParsecTree
from parsec_tui.evaluation.corpus import load_corpus
from parsec_tui.scenario import load_scenario

NUMBER = r"(\d+(\.\d+)?|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|fifteen|twenty|thirty|forty|fifty|half|a|an)"
UNIT = {"distance": r"(cm|centimet\w*|mm|millimet\w*|m|met(er|re)s?|inch\w*|in|foot|feet|ft|yards?)",
        "angle": r"(°|deg\w*)", "speed": r"(cm/s|m/s|\w+ per second|\w+ a second)"}


def states_value(text: str, lifted_type: str) -> bool:
    return re.search(rf"\b{NUMBER}[\s-]*{UNIT[lifted_type]}", text.lower()) is not None or \
        (lifted_type == "angle" and "°" in text)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", default="handoff,pouring,cleaning")
    p.add_argument("--corpus", default="scenarios/explanations", help="folder with <task>.txt")
    p.add_argument("--methods", default="tree-nlp,eig,eig-multi")
    p.add_argument("--trials", type=int, default=10)
    p.add_argument("--noise", type=float, default=0.0)
    p.add_argument("--grounding", action="store_true", help="plan the failed skill and pass its grounding")
    p.add_argument("--show-failures", action="store_true")
    args = p.parse_args(argv)
    methods = args.methods.split(",")
    print(f"corpus {args.corpus}  trials {args.trials}  noise {args.noise}  grounding {args.grounding}")
    print(f"{'task':9} {'method':10} {'all':>6} {'high':>6} {'low':>6} {'found':>7} {'fup':>5} {'values':>10}")
    for task in args.tasks.split(","):
        scenario = load_scenario(ROOT / "scenarios" / f"{task}.yaml")
        tree = ParsecTree.build(scenario.domain)
        scorer = FeedbackScorer(scenario.domain)
        grounding = None
        if args.grounding:
            from parsec_tui.evaluation.runner import failed_plan_grounding

            grounding = failed_plan_grounding(scenario)
        intended = scenario.intended[0]
        lifted = next(iter(intended.lifted_types(scenario.domain)), None)
        explanations = load_corpus(ROOT / args.corpus / f"{task}.txt")
        for method in methods:
            rows, found, fups, value_ok, value_n = [], [], [], 0, 0
            t0 = time.perf_counter()
            for ex in explanations:
                for trial in range(args.trials):
                    user = SimulatedUser(scenario.domain, scenario.intended, noise=args.noise,
                                         seed=10_000 + trial)
                    d = Dialogue(tree, scorer, ex.text, method, seed=trial, grounding=grounding)
                    q = d.question
                    while q is not None:
                        q = d.answer(user.respond(q))
                    o = d.outcome
                    ok = o.constraint is not None and o.constraint.key == intended.key
                    rows.append((ex.quality, o.yes_no_questions))
                    found.append(ok)
                    fups.append(o.followups)
                    if lifted and states_value(ex.text, lifted):
                        value_n += 1
                        want = intended.value(lifted)
                        got = o.constraint.value(lifted) if ok else None
                        value_ok += got is not None and abs(got - want) <= 0.05 * want and o.followups == 0
                    if args.show_failures and not ok and trial == 0:
                        print(f"    FAIL {method}: {o.constraint and o.constraint.key} after "
                              f"{o.yes_no_questions} | {ex.text}")
            mean = lambda xs: statistics.mean(xs) if xs else float("nan")  # noqa: E731
            allq = [n for _, n in rows]
            high = [n for k, n in rows if k == "high"]
            low = [n for k, n in rows if k == "low"]
            values = f"{value_ok}/{value_n}" if value_n else "-"
            print(f"{task:9} {method:10} {mean(allq):6.2f} {mean(high):6.2f} {mean(low):6.2f} "
                  f"{100 * mean(found):6.1f}% {mean(fups):5.2f} {values:>10}  ({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
