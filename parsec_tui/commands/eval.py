"""The paper's Sec. IV study with simulated users: questions per method over an explanations corpus.

By default every dialogue gets the evidence of the scenario's failed plan (planned once
per worker with Drake), as the TUI does; ``--grounding none`` is the paper's setting.

    parsec-tui eval scenarios/handoff.yaml scenarios/pouring.yaml scenarios/cleaning.yaml \\
        --trials 100 --report out/eval
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from parsec_tui.commands.common import fail, method_problem, output_problem
from parsec_tui.errors import FileError, NotAScenarioError

DEFAULT_TRIALS = 100
DEFAULT_SEED = 0


def add_parser(subparsers) -> None:
    p = subparsers.add_parser(
        "eval", help="questions per method over an explanations corpus (ANOVA, Tukey, report)",
        description="Run every scenario x method x explanation x trial with the simulated user, "
                    "then compare the methods (one-way ANOVA, Tukey HSD) by explanation and by skill, "
                    "per quality bin.",
    )
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO",
                   help="scenario file, or a name from scenarios/ (handoff, pouring, cleaning)")
    p.add_argument("--explanations", metavar="FILE",
                   help="explanations corpus for the (single) scenario; default "
                        "explanations/<scenario name>.txt beside the scenario file")
    p.add_argument("--sets", nargs="+", metavar="DIR",
                   help="explanation folders, each with <scenario name>.txt: every scenario runs on "
                        "every folder in one study, as tasks named 'handoff (heldout)' "
                        "(e.g. --sets scenarios/explanations data/heldout)")
    p.add_argument("--methods", metavar="M1,M2,...",
                   help="comma-separated query methods (default: every registered method)")
    p.add_argument("--trials", type=int, default=DEFAULT_TRIALS,
                   help=f"shuffled trials per explanation and method (default {DEFAULT_TRIALS})")
    p.add_argument("--seed", type=int, default=DEFAULT_SEED,
                   help=f"trial t uses seed SEED+t (default {DEFAULT_SEED})")
    p.add_argument("--grounding", choices=("plan", "none"), default="plan",
                   help="plan: give every dialogue the failed plan's evidence, as the TUI does "
                        "(default; nlp and tree-nlp order equal scores by it, tree, nlp-paper and "
                        "tree-nlp-paper ignore it); none: explanation and answers only")
    p.add_argument("--noise", type=float, default=0.0, metavar="P",
                   help="the simulated user answers wrongly with probability P (default 0)")
    p.add_argument("--until", choices=("repaired", "found"), default="repaired",
                   help="when the simulated person stops explaining: repaired (default: every intended "
                        "constraint in force and the skill passes its intent; while it fails they go on, "
                        "'Still too close.'), or found (the yardstick before session 14: once every intended "
                        "constraint is in force, whatever its value)")
    p.add_argument("--jobs", type=int, default=None,
                   help="worker processes (default: the number of CPUs)")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--force", action="store_true", help="replace the --json file if it exists")
    p.add_argument("--report", metavar="DIR", help="write report.md and the PNG plots into DIR")
    p.add_argument("--quiet", action="store_true", help="no progress bar or tables")



def _methods(spec: str | None) -> list[str]:
    from parsec_tui.core.methods import available_methods

    known = available_methods()
    if not spec:
        return known
    methods = list(dict.fromkeys(m.strip() for m in spec.split(",") if m.strip()))
    for m in methods:
        problem = method_problem(m, "in --methods")
        if problem:
            raise ValueError(problem)
    if not methods:
        raise ValueError(f"--methods is empty (choose from: {', '.join(known)})")
    return methods


def build_tasks(scenario_args: list[str], explanations: str | None, sets: list[str] | None = None):
    from parsec_tui.evaluation.corpus import load_corpus
    from parsec_tui.evaluation.runner import Task, default_corpus
    from parsec_tui.scenario import load_scenario

    tasks = []
    for arg in scenario_args:
        try:
            scenario = load_scenario(arg)
        except NotAScenarioError as exc:
            if len(scenario_args) == 1:
                raise
            print(f"skipped {exc}", file=sys.stderr)  # a domain beside its scenarios, from a glob
            continue
        if not scenario.intended:
            raise FileError(scenario.path, "names no intended constraint, so there is nothing for the "
                                           "simulated user to want (add an 'intended' list)")
        if sets:
            corpora = [(Path(d) / f"{scenario.name}.txt", f"{scenario.name} ({Path(d).name})") for d in sets]
            for corpus, _ in corpora:
                if not corpus.is_file():
                    raise FileError(corpus, f"no explanations for scenario '{scenario.name}' in this set")
        else:
            corpus = Path(explanations) if explanations else default_corpus(scenario.path, scenario.name)
            if not explanations and not corpus.exists():
                raise FileError(corpus, f"no explanations corpus for scenario '{scenario.name}' "
                                        "(write one, or pass --explanations FILE)")
            corpora = [(corpus, scenario.name)]
        for corpus, name in corpora:
            tasks.append(Task(str(scenario.path), name, scenario.title, tuple(c.key for c in scenario.intended),
                              tuple(load_corpus(corpus)), str(corpus)))
    if not tasks:
        raise ValueError("none of the files given is a scenario")
    names = [t.name for t in tasks]
    if len(set(names)) < len(names):
        raise ValueError(f"a scenario is given twice ({', '.join(names)})")
    return tasks


def run(args: argparse.Namespace) -> int:
    from rich.console import Console

    from parsec_tui.core.wordnet_data import ensure_wordnet
    from parsec_tui.evaluation.runner import TrialError, default_jobs, run_study

    if args.trials < 1:
        return fail("--trials must be at least 1")
    if args.jobs is not None and args.jobs < 1:
        return fail("--jobs must be at least 1")
    if not 0.0 <= args.noise < 0.5:
        return fail("--noise must be a probability below 0.5 (a user who is wrong more often "
                      "than right is better read backwards)")
    if args.explanations and len(args.scenarios) != 1:
        return fail("--explanations runs one corpus against one scenario; give exactly one SCENARIO")
    if args.explanations and args.sets:
        return fail("give either --explanations FILE or --sets DIR..., not both")
    try:
        methods = _methods(args.methods)
    except ValueError as exc:
        return fail(str(exc))
    try:
        tasks = build_tasks(args.scenarios, args.explanations, args.sets)
    except ValueError as exc:
        if isinstance(exc, FileError):
            raise  # the CLI prints file errors with file and line
        return fail(str(exc))
    for path, directory in ((args.json, False), (args.report, True)):
        problem = path and output_problem(path, directory, force=args.force)
        if problem:  # said now, not after the whole study has run
            return fail(f"cannot write {path}: {problem}")
    from parsec_tui.core.methods import uses_grounding

    # The failed plans and the feasibility check cost minutes per scenario: only when a
    # chosen method reads them (tree, nlp-paper and tree-nlp-paper never do).
    grounded = args.grounding == "plan" and uses_grounding(methods)
    ensure_wordnet()  # fail here with the install hint, not inside a worker
    jobs = args.jobs or default_jobs()
    jobs = min(jobs, sum(len(t.explanations) for t in tasks))

    console = Console(stderr=False)
    if not console.is_terminal:
        console = Console(stderr=False, width=120)  # a file or pipe: no need to squeeze tables
    err_console = Console(stderr=True)
    total = sum(len(t.explanations) for t in tasks) * len(methods) * args.trials
    if args.grounding == "plan" and not grounded and not args.quiet:
        err_console.print(f"None of {', '.join(methods)} reads the failed plan, so nothing is planned "
                          "(the same numbers as --grounding none).")
    if grounded and not args.quiet:
        from parsec_tui.evaluation.runner import has_planning, without_feasibility
        from parsec_tui.scenario import load_scenario

        for task in tasks:
            if not has_planning(load_scenario(task.scenario_path)):
                err_console.print(f"{task.name}: no scene/skill to plan, so its dialogues get no failed-plan "
                                  "evidence (as with --grounding none).")

        missing = without_feasibility([t.scenario_path for t in tasks])
        if missing:
            err_console.print(f"Re-planning every candidate constraint of {len(missing)} scenario(s) once, "
                              "to know which ones the robot can satisfy (20-60 s each, then cached).")
    try:
        from parsec_tui.evaluation.terminal import progress_bar

        with progress_bar(total, err_console, enabled=not args.quiet) as advance:
            results, timing = run_study(tasks, methods, args.trials, args.seed, jobs, advance,
                                        grounding=grounded, noise=args.noise,
                                        found_is_enough=args.until == "found")
    except TrialError as exc:
        return fail(f"a dialogue misbehaved (a bug in the query method): {exc}")

    if not args.quiet:
        from parsec_tui.evaluation.terminal import hypotheses_table, results_table

        console.print(results_table(results))
        console.print(hypotheses_table(results))
        console.print(timing.describe(jobs))
    written = []
    try:
        from parsec_tui.evaluation.results import write_json

        if args.json:
            write_json(results, args.json)
            written.append(args.json)
        if args.report:
            from parsec_tui.evaluation.report import RunInfo, write_report

            command = "parsec-tui " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:2] == ["eval"] \
                else _reconstruct(args, methods)
            info = RunInfo(command, args.trials, args.seed, jobs, timing.describe(jobs),
                           {t.name: t.corpus_path for t in tasks}, grounded, args.noise)
            written.append(str(write_report(results, args.report, info)))
            if not args.json:  # the report's raw numbers live beside it
                write_json(results, Path(args.report) / "eval.json")
                written.append(str(Path(args.report) / "eval.json"))
    except OSError as exc:
        return fail(f"cannot write {exc.filename or 'the output'}: {exc.strerror}")
    for path in written:
        console.print(f"wrote {path}")
    return 0


def _reconstruct(args: argparse.Namespace, methods: list[str]) -> str:
    parts = ["parsec-tui", "eval", *args.scenarios, "--methods", ",".join(methods),
             "--trials", str(args.trials), "--seed", str(args.seed), "--grounding", args.grounding]
    if args.noise:
        parts += ["--noise", str(args.noise)]
    if args.until != "repaired":
        parts += ["--until", args.until]
    if args.explanations:
        parts += ["--explanations", args.explanations]
    if args.sets:
        parts += ["--sets", *args.sets]
    return " ".join(shlex.quote(p) for p in parts)
