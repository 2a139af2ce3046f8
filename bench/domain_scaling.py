"""How the dialogue's cost grows with the size of the domain:
``python -m bench.domain_scaling [--sizes 10,50,100,200,500] [--method eig-multi] [--json FILE]``.

The kitchen domain grown to N objects (its 10, plus N-10 synthetic ones, each a real
WordNet noun under ``artifact.n.01`` with its own synset, so scoring does real work), the
handoff scenario's intent and explanation ("keep the cup upright"). Each size runs in a
fresh process (peak memory is the process's own): tree build, the tree's size, time to
the first question (scoring + the method's start, no planning, as ``parsec-tui ask``),
and the whole simulated dialogue. Not a test: the numbers depend on the machine; the
load average is printed beside them.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DEFAULT_SIZES = (10, 50, 100, 200, 500)
EXPLANATION = "you spilled the tea, keep the cup upright"


def synthetic_nouns(count: int, taken: set[str]) -> list[tuple[str, str]]:
    """``count`` (name, synset) pairs: one-word hyponyms of artifact.n.01, in a fixed order."""
    from parsec_tui.core.wordnet_data import load_wordnet

    if count <= 0:
        return []
    wn = load_wordnet()
    out = []
    for synset in sorted(wn.synset("artifact.n.01").closure(lambda s: s.hyponyms()), key=lambda s: s.name()):
        word = synset.lemmas()[0].name().lower()
        if not word.isalpha() or word in taken or len(word) < 4:
            continue
        taken.add(word)
        out.append((word, synset.name()))
        if len(out) == count:
            break
    return out


def write_domain(size: int, folder: Path) -> Path:
    """A scenario file for the kitchen domain grown to ``size`` objects."""
    import yaml

    from parsec_tui.resources import scenarios_dir

    kitchen = yaml.safe_load((scenarios_dir() / "domains" / "kitchen.yaml").read_text())
    objects = kitchen["types"]["objects"]["values"]
    names = {v for t in kitchen["types"].values() for v in (t.get("values") or {})} | set(kitchen["types"])
    for word, synset in synthetic_nouns(size - len(objects), names):
        objects[word] = {"label": f"the {word}", "exact": [word], "similar": [synset]}
    (folder / "domains").mkdir(parents=True, exist_ok=True)
    (folder / "domains" / f"kitchen{size}.yaml").write_text(yaml.safe_dump(kitchen, sort_keys=False))
    scenario = folder / f"kitchen{size}.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": f"kitchen{size}", "title": f"kitchen with {size} objects",
        "domain": f"domains/kitchen{size}.yaml",
        "intended": [{"constraint": "upright(cup, angle)", "values": {"angle": "20 deg"}}],
    }, sort_keys=False))
    return scenario


def measure(scenario_path: str, method: str) -> dict:
    """In this process: tree build, first question, whole dialogue, peak memory."""
    from parsec_tui.core.dialogue import Dialogue
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.simulated_user import SimulatedUser
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    scenario = load_scenario(scenario_path)
    scorer = FeedbackScorer(scenario.domain)
    scorer.wn  # noqa: B018 - WordNet's start is the start-up bench's, not this one's
    t0, c0 = time.perf_counter(), time.process_time()
    tree = ParsecTree.build(scenario.domain)
    build_s, build_cpu = time.perf_counter() - t0, time.process_time() - c0
    t0, c0 = time.perf_counter(), time.process_time()
    dialogue = Dialogue(tree, scorer, EXPLANATION, method, seed=0)
    first_s, first_cpu = time.perf_counter() - t0, time.process_time() - c0
    user = SimulatedUser(scenario.domain, scenario.intended)
    question, asked = dialogue.question, 0
    while question is not None:
        question = dialogue.answer(user.respond(question))
        asked += 1
    total_s = time.perf_counter() - t0
    found = dialogue.outcome.constraint
    return {
        "objects": len(scenario.domain.types["objects"].values),
        "nodes": len(tree.nodes), "leaves": len(tree.leaves),
        "build_s": round(build_s, 3), "first_question_s": round(first_s, 3),
        "build_cpu_s": round(build_cpu, 3), "first_question_cpu_s": round(first_cpu, 3),
        "dialogue_s": round(total_s, 3), "questions": asked,
        "found": found.key if found else None,
        "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default=",".join(map(str, DEFAULT_SIZES)))
    parser.add_argument("--method", default="eig-multi")
    parser.add_argument("--timeout", type=float, default=1200, help="seconds per size before giving up")
    parser.add_argument("--json", metavar="FILE")
    parser.add_argument("--one", metavar="SCENARIO", help=argparse.SUPPRESS)  # the child's entry
    args = parser.parse_args(argv)
    if args.one:
        print(json.dumps(measure(args.one, args.method)))
        return 0
    sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    rows = []
    print(f"domain scaling, method {args.method}, load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("(wall seconds, and in brackets the process's CPU seconds: on an idle machine wall ~ CPU)")
    print(f"{'objects':>8} {'nodes':>9} {'leaves':>8} {'build s':>15} {'1st question s':>15} {'dialogue s':>10} {'peak MB':>8}  found")
    with tempfile.TemporaryDirectory(prefix="parsec-scaling-") as tmp:
        for size in sizes:
            scenario = write_domain(size, Path(tmp))
            try:
                out = subprocess.run([sys.executable, "-m", "bench.domain_scaling", "--one", str(scenario),
                                      "--method", args.method], capture_output=True, text=True,
                                     timeout=args.timeout)
            except subprocess.TimeoutExpired:
                print(f"{size:>8}  no result within {args.timeout:.0f} s")
                rows.append({"objects": size, "error": f"timeout {args.timeout} s"})
                continue
            if out.returncode != 0:
                last = (out.stderr.strip().splitlines() or ["?"])[-1]
                print(f"{size:>8}  failed: {last}")
                rows.append({"objects": size, "error": last})
                continue
            row = json.loads(out.stdout.strip().splitlines()[-1])
            rows.append(row)
            print(f"{row['objects']:>8} {row['nodes']:>9} {row['leaves']:>8} "
                  f"{row['build_s']:>7.2f} [{row['build_cpu_s']:>5.2f}] "
                  f"{row['first_question_s']:>7.2f} [{row['first_question_cpu_s']:>5.2f}] "
                  f"{row['dialogue_s']:>10.2f} {row['peak_rss_mb']:>8.0f}  {row['found']}")
    if args.json:
        Path(args.json).write_text(json.dumps({"method": args.method, "load": os.getloadavg()[0], "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
