"""Repair a scenario's skill end to end (Algorithm 1) without the TUI: plan, explain, ask, re-plan, verify.

    parsec-tui run SCENARIO [--simulate | --script FILE] [--explanation TEXT] [--method M]
                   [--mode bound|cost] [--feasibility auto|on|off] [--json] [--meshcat] [--html FILE]

Plans the trained skill, shows how it fails, takes the explanation, runs the dialogue
(answered by the simulated user or by the script), adds the constraint, re-plans,
verifies, and loops until the skill works or the person gives up (one
``session.RepairSession``, as every driver). Exit code 0 when repaired, 1 when not,
2 for bad input. With neither --simulate nor --script: only the trained skill, planned and
shown (with --html, its replay; --meshcat, in Meshcat), no dialogue; exit code 0.
"""

from __future__ import annotations

import argparse
import json

from parsec_tui.commands.common import description, fail, method_problem, note, output_problem
from parsec_tui.core.methods import DEFAULT_METHOD


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("run", help="plan, explain, ask, re-plan and verify a scenario (no TUI)",
                              description=description(__doc__))
    p.add_argument("scenario", help="scenario file, or a name from scenarios/ (handoff, pouring, cleaning)")
    who = p.add_mutually_exclusive_group()  # neither: only the trained skill, no dialogue
    who.add_argument("--simulate", action="store_true",
                     help="answer with a simulated user who wants the scenario's intended fix")
    who.add_argument("--script", metavar="FILE",
                     help="replay explain:/answer: lines from FILE (the format: parsec_tui/session/script.py)")
    p.add_argument("--explanation", metavar="TEXT",
                   help="what went wrong (default: the script's first explain: line, or the scenario's example)")
    p.add_argument("--method", default=None,
                   help=f"query method (default: the script's method: line, else {DEFAULT_METHOD})")
    p.add_argument("--mode", choices=("bound", "cost"), default="bound",
                   help="how --simulate adds constraints (default bound; scripts say mode: per iteration)")
    p.add_argument("--feasibility", "--screen", dest="feasibility", choices=("auto", "on", "off"), default="auto",
                   help="the feasibility check for the first dialogue (every candidate re-planned once): "
                        "auto = use it when cached, on = compute it if needed (20-60 s, then cached), off")
    p.add_argument("--max-iterations", type=int, default=3, metavar="N",
                   help="explanations to try before giving up (3)")
    p.add_argument("--seed", type=int, default=0, help="seed for the dialogue's tie-breaking shuffle")
    p.add_argument("--json", action="store_true", help="print the repair record as JSON")
    p.add_argument("--meshcat", action="store_true", help="show the plans in Meshcat on localhost")
    p.add_argument("--html", metavar="FILE", help="write a self-contained replay of the faulty and repaired plan")
    p.add_argument("--force", action="store_true", help="replace the --html file if it exists")


def _say(args, text: str) -> None:
    if not args.json:
        print(text, flush=True)


def run(args: argparse.Namespace) -> int:
    from parsec_tui.scenario import load_scenario
    from parsec_tui.session.script import load_script

    if args.explanation is not None and not args.explanation.strip():
        return fail("the explanation is empty; say in a few words what went wrong")
    if args.explanation is not None and not (args.simulate or args.script):
        return fail("--explanation needs --simulate or --script (who answers the questions)")
    if args.max_iterations < 1:
        return fail("--max-iterations must be at least 1")
    scenario = load_scenario(args.scenario)
    script = load_script(args.script) if args.script else None  # bad lines fail before any planning
    # a script replays best under the method its answers were given to
    args.method = args.method or (script.method if script else None) or DEFAULT_METHOD
    where = f"(from {args.script})" if script is not None and script.method == args.method else ""
    problem_text = method_problem(args.method, where)
    if problem_text:
        return fail(problem_text)
    if args.html:
        problem_text = output_problem(args.html, force=args.force)
        if problem_text:  # said now, not after a minute of planning
            return fail(f"cannot write the replay to {args.html}: {problem_text}")

    _say(args, f"{scenario.title}: loading the robot and the scene…")
    from parsec_tui.planning.planner import describe_metrics
    from parsec_tui.planning.scenario_planner import ScenarioPlanner
    from parsec_tui.session.repair import RepairSession, SimulatedResponder, drive
    from parsec_tui.session.script import ScriptResponder

    planner = ScenarioPlanner.from_scenario(scenario)
    problem = planner.problem
    viewer = None
    if args.meshcat or args.html:
        from parsec_tui.planning.viz import PlanViewer

        viewer = PlanViewer(problem, live=args.meshcat)
        if args.meshcat:
            _say(args, f"Meshcat: {viewer.url}")
    if not args.simulate and script is None:  # only the trained skill: what a scenario's author watches
        return _trained_only(args, planner, scenario, viewer)
    from parsec_tui.core.tree import ParsecTree

    tree = ParsecTree.build(scenario.domain)  # one tree, for the session and the simulated person
    if script is not None:
        responder = ScriptResponder(script, args.explanation, scenario)
    else:
        from parsec_tui.evaluation.rounds import same_fix_leaves

        # the person eval simulates: yes also to a leaf the scene makes one fix with the
        # intended one (the held tin's top speed for the arm's)
        same_fix = same_fix_leaves(scenario, tree, planner)
        responder = SimulatedResponder(scenario, args.explanation, mode=args.mode, seed=args.seed, same_fix=same_fix)

    def on_event(kind: str, data: dict) -> None:
        if args.json:
            return
        if kind == "baseline":
            _say_trained(data["plan"])
        elif kind == "feasibility":
            print("re-planning every candidate constraint once, to learn which ones the robot can do "
                  "(20-60 s the first time for this scenario, then cached)…")
        elif kind == "explanation":
            print(f"\nuser:  {data['text']}")
        elif kind == "question":
            print(f"robot: {data['question'].text}\nuser:  {data['answer']}")
        elif kind == "no_constraint":
            print("robot: I could not find a constraint from that.")
        elif kind == "constraint":
            print(f"robot: I will {data['constraint'].render(scenario.domain)} ({data['mode']}); re-planning…")
        elif kind == "undo":
            print(f"robot: dropped {data['constraint']}")
        elif kind == "plan":
            plan = data["plan"]
            state = "works" if plan.success else "still fails"
            print(f"plan {state} ({plan.solve_seconds:.2f} s solve + {plan.verify_seconds:.2f} s check): "
                  f"{describe_metrics(plan.metrics, plan.metric_views)}")
            if plan.fault:
                print(f"  {plan.fault}")
            if viewer is not None and args.meshcat:
                viewer.record([("plan", plan)])
        elif kind in ("dropped", "said") and data.get("message"):
            print(f"robot: {data['message']}")

    feasibility = {"auto": None, "on": True, "off": False}[args.feasibility]
    if args.feasibility == "auto" and script is not None and script.feasibility is not None:
        feasibility = script.feasibility  # replay as the session was: with the check (computed if needed) or not
    session = RepairSession(planner, scenario, method=args.method, seed=args.seed, feasibility=feasibility, tree=tree,
                            on_feasibility=lambda: on_event("feasibility", {}))  # the first time: 20-60 s
    until = None
    if isinstance(responder, SimulatedResponder):
        # the simulated person answers later rounds about what is still missing, as in eval
        # (satisfied() tells them what is in force, and what they still see: "Still too
        # close."), and stops once the skill is repaired
        def until(session: RepairSession) -> bool:
            return responder.satisfied(session) or session.repaired
    outcome = drive(session, responder, max_iterations=args.max_iterations, on_event=on_event, until=until)
    record = outcome.record
    from parsec_tui.core.wordnet_store import take_notices as wordnet_notices
    from parsec_tui.planning.feasibility_cache import take_notices

    for message in [*take_notices(), *wordnet_notices()]:  # a damaged cache file, an unwritable cache dir: said once
        note(message)
    if session.goal_unreachable:  # the scenario's own skill cannot be done: bad input, no dialogue ran
        from parsec_tui.errors import FileError
        from parsec_tui.session.repair import GOAL_UNREACHABLE

        raise FileError(scenario.path, f"{GOAL_UNREACHABLE} ({outcome.baseline.fault})",
                        scenario.doc.line("skill.goal"), "skill.goal")
    if script is not None:
        unused = responder.unused_lines()
        undo_unused = script.trailing_undo and not record.get("undone_at_end")
        if unused or undo_unused:
            what = f"lines {', '.join(map(str, unused))}" if unused else ""
            if undo_unused:
                what += (" and " if what else "") + f"the final {script.trailing_undo} 'undo'"
            # stderr, so that --json output stays one record
            note(f"{script.path}: {what} not used (the session ended before them)")
    if viewer is not None:
        plans = [("faulty", outcome.baseline)]
        if outcome.final is not outcome.baseline:
            plans.append(("repaired", outcome.final))
        _show(args, viewer, plans, record)
    if args.json:
        print(json.dumps(record, indent=2, ensure_ascii=False))
    else:
        if record["repaired"]:
            print(f"\nrepaired: {describe_metrics(outcome.final.metrics, outcome.final.metric_views)}")
        else:
            print("\nnot repaired" + (f": {record.get('note')}" if record.get("note") else ""))
    _hold_meshcat(args)
    return 0 if record["repaired"] else 1


def _trained_only(args, planner, scenario, viewer) -> int:
    """Plan the trained skill and say how it does, as a dialogue's first step does."""
    plan = planner.plan([])
    record = {"scenario": scenario.name, "trained": plan.to_json()}
    if not args.json:
        _say_trained(plan)
    if viewer is not None and plan.trajectory is not None:
        _show(args, viewer, [("faulty" if not plan.success else "trained", plan)], record)
    if args.json:
        print(json.dumps(record, indent=2, ensure_ascii=False))
    _hold_meshcat(args)
    return 0


def _say_trained(plan) -> None:
    from parsec_tui.planning.planner import describe_metrics
    from parsec_tui.session.repair import not_planned

    print(f"trained skill {'works' if plan.success else 'fails'}: {describe_metrics(plan.metrics, plan.metric_views)}")
    for words in plan.violations:
        print(f"  - {words}")
    if not_planned(plan):
        print(f"  {plan.fault}")


def _show(args, viewer, plans, record: dict) -> None:
    """The plans in Meshcat, and their replay in --html's file."""
    viewer.record(plans)
    if args.html:
        try:
            path = viewer.write_html(args.html)
        except OSError as exc:
            fail(f"cannot write the replay to {args.html}: {exc.strerror}")
        else:
            record["html"] = str(path)
            _say(args, f"replay written to {path}")


def _hold_meshcat(args) -> None:
    if args.meshcat and not args.json:
        try:
            input("Meshcat is showing the plans; press Enter to quit. ")
        except EOFError:
            pass
