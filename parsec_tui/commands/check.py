"""Check a scenario the way its author needs: is the file right, does the trained skill fail its intent, does the intended fix repair it, and which candidate fixes can the planner satisfy?

    parsec-tui check SCENARIO [--fixes N] [--no-fixes] [--jobs N] [--explanations FILE] [--json]

Exit code 0 when the scenario is ready (valid, the baseline fails its intent, the
intended constraints repair it), 1 when it is valid but not ready (said why), 2 for a
file it cannot use (file, line, field). The candidate fixes come from the feasibility
check (cached; 20-60 s per scenario the first time, ``--jobs`` shares it).
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from parsec_tui.commands.common import description, fail, note


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("check", help="validate a scenario, plan its baseline and intended fix",
                              description=description(__doc__))
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file, or a name from scenarios/")
    p.add_argument("--fixes", type=int, default=12, metavar="N",
                   help="how many feasible candidate fixes to list (default 12)")
    p.add_argument("--no-fixes", action="store_true", help="skip the feasibility check of candidate fixes")
    p.add_argument("--jobs", type=int, default=1, help="processes for the feasibility check (default 1)")
    p.add_argument("--explanations", metavar="FILE",
                   help="the explanations file eval reads for it, to validate (default: "
                        "explanations/<scenario name>.txt beside the scenario file, when there is one)")
    p.add_argument("--json", action="store_true", help="print one JSON record instead of text")


def run(args: argparse.Namespace) -> int:
    from parsec_tui.core.domain import ActiveConstraint
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.planning.feasibility_cache import take_notices
    from parsec_tui.planning.planner import PlanningProblem, describe_metrics
    from parsec_tui.scenario import load_scenario

    if args.jobs < 1:
        return fail("--jobs must be at least 1")
    if args.fixes < 0:
        return fail("--fixes must be 0 or more")
    say = (lambda *a: None) if args.json else print
    scenario = load_scenario(args.scenario)  # FileError -> one line, exit 2 (the CLI)
    FeedbackScorer(scenario.domain).check_words()  # a sense WordNet lacks: a FileError too
    tree = ParsecTree.build(scenario.domain)
    # scene/skill/intent errors are FileErrors too: "valid" is said only once they are read (it
    # was said first, and a missing model file's error came right after "valid")
    problem = PlanningProblem.from_scenario(scenario)
    say(f"{scenario.path}: valid ({scenario.domain.name} domain, {len(tree.leaves)} candidate constraints)")
    intent = problem.intent
    say(f"intent: {intent.summary}")
    for check in intent.checks:
        say(f"  - {_check_words(check, scenario.domain)}")
    record: dict = {"scenario": scenario.name, "path": str(scenario.path), "ready": False, "problems": [],
                    "warnings": []}

    for human, thing, depth in _people_inside_things(problem):
        record["warnings"].append(f"{problem.label(human)} and {problem.label(thing)} overlap by {depth * 100:.0f} cm "
                                  f"(line {scenario.doc.line(f'scene.objects.{thing}.position')}): park a thing "
                                  "on the floor away from people (a person stands beside it, not in it); every "
                                  "distance to either reads through the other")
    for human, thing, depth in _bodies_inside_things(problem):
        record["warnings"].append(f"{problem.label(human)}'s body and {problem.label(thing)} overlap by "
                                  f"{depth * 100:.0f} cm (line {scenario.doc.line(f'scene.humans.{human}.position')}):"
                                  " a person stands or sits beside a thing, not in it (a seated person's knees "
                                  "go under a table top, the torso does not; docs/SCENARIOS.md section 2)")
    poured = _pour_judged_far_from_the_top(problem, scenario)
    if poured:
        record["warnings"].append(poured)
    baseline = problem.plan([])
    record["baseline"] = baseline.to_json()
    if baseline.trajectory is None:
        record["problems"].append(f"the trained skill cannot be planned: {baseline.fault}")
        return _finish(args, record, say)
    # a solver that found no motion still leaves its last try, measured here for what it shows
    # (where it ran into something); "trained skill:" then read as a run that was done
    shown_as = "trained skill" if baseline.solver_success else \
        "trained skill, the solver's last try (no motion it can do, see NOT READY)"
    say(f"{shown_as}: {describe_metrics(baseline.metrics, baseline.metric_views)}")
    # what an intent check measures is said in its own line above, not again as an aside
    judged = {(c.constraint.function.name, c.constraint.args) for c in intent.checks if c.predicate}
    aside = {k: (c, v) for k, (c, v) in _aside_measures(problem, scenario, baseline).items()
             if (c.function.name, c.args) not in judged}
    record["also_measured"] = {key: value for key, (_, value) in aside.items()}
    if aside:
        say("  also measured (no check judges these): "
            + ", ".join(_aside_words(problem, c, value) for c, value in aside.values()))
    # the plan's own duration: duration.min slows a motion only once it exceeds the duration the
    # optimiser chose (a docs-only author scaled by 1/min from a min the plan was already above)
    duration = baseline.metrics.get("duration_s")
    record["duration_s"] = duration
    if duration is not None:
        say(f"  the motion takes {duration:.1f} s (skill.duration min {problem.skill.duration_min:g}, "
            f"max {problem.skill.duration_max:g})")
    # a thing the intent names is what the scenario is about (over_laptop's arm dips into the
    # laptop the cup must keep away from); any other thing the arm passes through is knocked over
    about = {a for c in intent.checks if c.predicate for a in c.constraint.args}
    for constraint, value in aside.values():
        if (value < 0 and constraint.function.name == "min_distance" and constraint.args[0] == "arm"
                and constraint.args[1] not in about):
            record["warnings"].append(f"{_aside_words(problem, constraint, value)}: the trained motion runs "
                                      "into it (a thing in the arm's way would be knocked over, a fault no "
                                      "check judges); move it out of the way, or make avoiding it part of the intent")
    if not baseline.solver_success:
        # what `run` and the TUI refuse before any dialogue (session.repair goal_unreachable): no
        # constraint a person adds can repair a skill the solver cannot do alone, so the
        # intended fix and the candidates are not planned (each would fail the same way)
        from parsec_tui.session.repair import GOAL_UNREACHABLE

        broken = baseline.constraint_violations
        for words in baseline.violations[:broken]:
            say(f"  - {words}")
        # the goal is the usual cause, but a start that only just clears the table can leave no
        # way out too: both lines, so an author does not move the goal three times in vain
        near = problem.nearest_clear_of(baseline.trajectory)
        if near is not None:  # the likelier cause first: said where it is
            record["problems"].append(_pulled_into(problem, scenario, *near))
        record["problems"].append(f"line {scenario.doc.line('skill.goal')}, field 'skill.goal' (or skill.start, "
                                  f"line {scenario.doc.line('skill.start')}): {GOAL_UNREACHABLE} ({baseline.fault})")
        if any(t == 0.0 for t in baseline.moments[:broken]):
            # every motion begins at skill.start: a bound it already breaks there, no motion meets
            record["problems"].append(f"line {scenario.doc.line('skill.start')}, field 'skill.start': the motion "
                                      "breaks the skill's own constraint at its first moment (0.0 s, above), "
                                      "so the start itself may be the cause: move it clear")
        return _finish(args, record, say)
    if baseline.intent_ok:
        record["problems"].append("the trained skill already does what the intent asks: there is nothing to "
                                  "repair (make the demonstration break the intent, or tighten the intent)")
    else:
        failed = baseline.violations[baseline.constraint_violations:]
        say("  fails its intent, as it should: " + "; ".join(failed))
    if baseline.constraint_violations:
        # the planner keeps keep_clear at skill.constraint_samples points; between them the trained
        # motion may still run into a thing it lists (over_laptop's arm touches the laptop): said,
        # as the intended fix and every re-plan must keep clear there
        say("  between the points the planner checked, it breaks the skill's own keep_clear: "
            + "; ".join(baseline.violations[:baseline.constraint_violations]))

    if scenario.intended:
        fix = problem.plan([ActiveConstraint(c) for c in scenario.intended], seed_from_last=False, remember=False)
        names = "; ".join(problem.render(c) for c in scenario.intended)
        record["intended"] = {"constraints": [c.key for c in scenario.intended], "plan": fix.to_json()}
        if fix.success:
            say(f"intended fix ({names}): repairs it: "
                f"{describe_metrics(fix.metrics, fix.metric_views, before=baseline.metrics)}")
            after = _aside_measures(problem, scenario, fix, keys=list(aside))
            changed = [_aside_words(problem, c, after[k][1], was=was) for k, (c, was) in aside.items()
                       if k in after and problem.model(c).format(after[k][1]) != problem.model(c).format(was)]
            after_s = fix.metrics.get("duration_s")
            if duration is not None and after_s is not None and f"{after_s:.1f}" != f"{duration:.1f}":
                changed.append(f"the motion takes {duration:.1f} s -> {after_s:.1f} s")
            if changed:
                say("  also changed: " + ", ".join(changed))
            if len(scenario.intended) > 1:
                _each_needed(problem, scenario, record, say)
        else:
            why = fix.fault or "; ".join(fix.violations)
            if not fix.solver_success and not fix.timed_out and fix.trajectory is not None:
                # the solver found nothing: more points give it another problem to solve, and
                # did so for two docs-only authors (a bowl 15 cm from a candle, from a bottle)
                why += (f" Try more points checked along the motion first (skill.constraint_samples, now "
                        f"{problem.skill.constraint_samples}: {_more_points(problem.skill.constraint_samples)}), "
                        "then more room.")
            # below(a, b) holds over the whole motion; with b kept clear, the arm and hand above a
            # must pass under b too: a thing hung low over the path leaves no motion however many
            # points are checked (a docs-only author's lamp, 24 points in vain)
            for c in scenario.intended:
                if c.function.name == "below" and c.args[1] in problem.skill.keep_clear:
                    why += (f" {problem.label(c.args[1]).capitalize()} is in skill.keep_clear, so the arm and "
                            f"the hand above {problem.label(c.args[0])} must pass under it too: hang it higher, "
                            "or take the path out from under it (docs/SCENARIOS.md section 4).")
            record["problems"].append(f"the intended fix ({names}) does not repair it: {why}")
    else:
        record["problems"].append("no intended constraint: the simulated user and eval need one")

    if not args.no_fixes:
        from parsec_tui.planning.feasibility import feasibility_for

        say("candidate fixes: re-planning each candidate the failed run breaks (cached after the first time) ...")
        table = feasibility_for(scenario, problem, baseline, jobs=args.jobs)
        feasible = [v for v in table.values() if v.feasible]
        record["candidates"] = {"checked": len(table), "feasible": [v.key for v in feasible]}
        say(f"  {len(table)} candidates checked, {len(feasible)} feasible")
        intended_keys = {c.key for c in scenario.intended}
        shown = sorted(feasible, key=lambda v: (v.key not in intended_keys, v.key))[:args.fixes]
        for v in shown:
            mark = "*" if v.key in intended_keys else " "
            model = problem.model(scenario.domain.constraint(v.key))
            change = ""
            if v.measured_before is not None and v.measured_after is not None:
                change = f": {model.quantity} {model.format(v.measured_before)} -> {model.format(v.measured_after)}"
            say(f"  {mark} {v.key}{change}")
        if len(feasible) > len(shown):
            say(f"    ... and {len(feasible) - len(shown)} more (--fixes N)")
        for key in sorted(intended_keys):
            if key in table and not table[key].feasible:
                record["problems"].append(f"the feasibility check finds the intended {key} infeasible at its "
                                          "mildest limit: the dialogue would steer away from it")
            elif key not in table:
                say(f"  (the intended {key} is no candidate: the failed run does not break it)")
    _new_words(scenario, record, say)
    _explanations(args, scenario, record, say)
    for message in take_notices():
        note(message)
    record["ready"] = not record["problems"]
    return _finish(args, record, say)


def _pour_judged_far_from_the_top(problem, scenario) -> str | None:
    """A pour judged at the held thing's origin while its top, where the pour leaves it, is
    farther from that point than the target's radius once tipped to the goal's tilt: a bottle's
    origin is its base, 25 cm from its mouth, so above(bottle, pot) and the pour's metric held
    6 cm from the pot's centre while the water left a bottle's length away (a docs-only author's
    watering). Said for each target of above(held, target) in the intent or the intended fix,
    and skill.target for the pour metric, when the goal gives a tilt."""
    skill, scene = problem.skill, problem.spec.scene
    if scene.held is None or not skill.goal_tilt_deg:
        return None
    targets = {c.args[1] for c in [*(k.constraint for k in problem.intent.checks if k.predicate),
                                   *scenario.intended]
               if c.function.name == "above" and c.args[0] == scene.held}
    if skill.target is not None and any(k.metric == "pour_offset_m" for k in problem.intent.checks):
        targets.add(skill.target)
    top = problem.world.held_top()
    if top is None:
        return None
    aside = top * abs(math.sin(math.radians(skill.goal_tilt_deg)))
    far = sorted(t for t in targets if t in problem.world.footprints and aside > problem.world.footprints[t].radius)
    if not far:
        return None
    radius = problem.world.footprints[far[0]].radius
    return (f"above() and the pour's metric judge {problem.label(scene.held)} at its model's origin (its base "
            f"for most models, a cup's centre); tipped {skill.goal_tilt_deg:g}° at the goal, its top, where a pour "
            f"leaves it, is {top * 100:.0f} cm along its axis from there, {aside * 100:.0f} cm to the side, more than "
            f"{problem.label(far[0])}'s radius ({radius * 100:g} cm): the check can pass while the pour lands outside "
            "it. A held thing whose origin is near its top (the cup) pours where it is judged "
            "(docs/SCENARIOS.md section 3)")


def _more_points(now: int) -> str:
    """The next values of skill.constraint_samples to try: 16, then 24, past the one the file
    has (a docs-only author at 16 was told "now 16: 16, then 24"), then half as many again."""
    steps = [n for n in MORE_POINTS if n > now] or [math.ceil(now * 1.5 / 4) * 4]
    return ", then ".join(str(n) for n in steps)


MORE_POINTS = (16, 24)  # what the guide's measured cases needed (docs/SCENARIOS.md section 2)


def _aside_measures(problem, scenario, plan, keys: list[str] | None = None) -> dict[str, tuple]:
    """What an author needs to see a second fault they did not mean, beyond the intent's checks:
    the held thing's top speed (a duration cost with no speed limit makes the arm rush) and how
    close the arm passes to the scene's things, nearest first (where the arm's links sweep is
    hard to guess; a thing placed in their way is hit). Constraint key -> (constraint,
    value in SI); ``keys``: measure these (another plan's choice) instead of choosing."""
    from parsec_tui.planning.grounding import PlanGrounding

    if plan.trajectory is None:
        return {}
    domain, scene = scenario.domain, problem.spec.scene
    if keys is None:
        speeds = [f"max_speed({scene.held}, speed)"] if scene.held is not None else []
        things = sorted(t for t in set(scene.objects) | set(scene.humans) if t != scene.held and t in domain.values)
        distances = [f"min_distance(arm, {t}, distance)" for t in things]
    else:
        speeds, distances = [], keys
    grounding = PlanGrounding(problem, plan, tabulate=False)

    def measure(keys: list[str]) -> dict[str, tuple]:
        out = {}
        for key in keys:
            try:
                constraint = domain.constraint(key)
                value = grounding.measured(constraint)
            except (KeyError, ValueError):  # a domain without the predicate or the thing
                continue
            if value is not None:
                out[key] = (constraint, value)
        return out

    measured = measure(speeds + distances)
    if keys is None:
        nearest = sorted((k for k in measured if k not in speeds), key=lambda k: measured[k][1])[:ASIDE_NEAREST]
        chosen = {k: measured[k] for k in speeds if k in measured}
        for key in nearest:
            chosen[key] = measured[key]
            whole = measured[key][0].args[1]
            # then that person's parts: "closest to Alex 11 cm" does not say whether it was
            # his hands (where a handover is) or his head (a second fault)
            chosen.update(measure([f"min_distance(arm, {name}, distance)" for name, value in domain.values.items()
                                   if value.part_of == whole]))
        # every other person too, however far: "closest to ..." is scene.person's alone, and an
        # author could not see how near the arm came to a second person in the story
        for human in sorted(scene.humans, key=lambda h: measured.get(f"min_distance(arm, {h}, distance)",
                                                                     (None, math.inf))[1]):
            key = f"min_distance(arm, {human}, distance)"
            if human != scene.person and key in measured and key not in chosen:
                chosen[key] = measured[key]
        # and the held thing's distance to each person: which of the arm and the thing it holds
        # comes nearer cannot be read from the file, and an author saw only the arm's
        # ("read both" meant writing a min_distance intent on the held thing to see it)
        if scene.held is not None and scene.held in domain.values:
            held = {}
            for human in scene.humans:
                try:
                    key = domain.constraint(f"min_distance({scene.held}, {human}, distance)").key
                except (KeyError, ValueError):  # a domain without the predicate or the person
                    continue
                held.update(measure([key]))
            chosen.update(sorted(held.items(), key=lambda item: item[1][1]))
        measured = chosen
    return measured


def _pulled_into(problem, scenario, distance: float, mover: str, obj: str, at: float, share: float) -> str:
    """The solver's last try came nearer a keep_clear object than the solver must keep: what
    pulls it there is the demonstration (a waypoint) or the start or goal beside it."""
    from parsec_tui.planning.constraints import MARGINS

    skill, doc = problem.skill, scenario.doc
    keep = skill.clearance + MARGINS["distance"] / 2
    gap = f"within {distance * 100:.1f} cm of" if distance > 0 else f"{-distance * 100:.1f} cm into"
    near = [("skill.start", 0.0), *((f"skill.demonstration.waypoints[{i}]", w.s)
                                     for i, w in enumerate(skill.demonstration))]
    field, s = min(near, key=lambda f: abs(f[1] - share))
    what = "the start" if field == "skill.start" else f"the waypoint at s {s:g}"
    return (f"line {doc.line(field)}, field '{field}': the solver's last try takes {problem.label(mover)} "
            f"{gap} {problem.label(obj)} at {at:.1f} s (s {share:.2f}), and the skill must keep "
            f"{keep * 100:.0f} cm clear of it (skill.keep_clear's {skill.clearance * 100:g} cm plus the "
            f"planner's margin): {what}, the nearest pose the motion is pulled to, may pull it there; "
            f"move it away from {problem.label(obj)}")


def _people_inside_things(problem) -> list[tuple[str, str, float]]:
    """(person, thing, depth) for each thing parked on the floor inside a person: the planner
    refuses two things inside each other, but people are not compared with things there, so
    a book parked on the floor under Sam's feet passed unseen. Things parked on the floor only
    (FLOOR_M, PARKED_TOP_M): a seated person's hands over a table's edge reach into what stands
    near it in most shipped scenes (Alex and the table 6 cm in under_shelf), which is meant."""
    import numpy as np

    from parsec_tui.planning.planner import OVERLAP_M

    scene, world = problem.spec.scene, problem.world
    q = np.zeros(world.nq)
    found = []
    for human in scene.humans:
        for thing, placement in scene.objects.items():
            if placement.position[2] > FLOOR_M or placement.position[2] + placement.height > PARKED_TOP_M:
                continue  # on a table, or a table itself (a seated person's knees go under it)
            try:
                distance = world.signed_distance(human, thing, q)
            except (RuntimeError, KeyError, ValueError):  # a pair Drake cannot measure: nothing to say
                continue
            if distance < -OVERLAP_M:
                found.append((human, thing, -distance))
    return found


def _bodies_inside_things(problem) -> list[tuple[str, str, float]]:
    """(person, thing, depth) for each thing, the table too, that a person's torso or head is
    inside: the person models name those shapes so (``torso``, ``head``), and their hands, arms
    and a seated person's knees may reach over or under a table, which is meant. A person put
    inside the table passed check unseen (only things parked on the floor were compared)."""
    from parsec_tui.planning.planner import OVERLAP_M

    scene, world = problem.spec.scene, problem.world
    inspector = world.scene_graph.model_inspector()
    query = world.scene_graph.get_query_output_port().Eval(
        world.scene_graph.GetMyContextFromRoot(world.diagram_context))
    found = []
    for human in scene.humans:
        try:
            body = [g for g in world.geometries(human)
                    if inspector.GetName(g).split("::")[-1].startswith(BODY_SHAPES)]
        except (RuntimeError, KeyError, ValueError):
            continue
        for thing in scene.objects:
            try:
                distance = min((query.ComputeSignedDistancePairClosestPoints(a, b).distance
                                for a in body for b in world.geometries(thing)), default=None)
            except (RuntimeError, KeyError, ValueError):  # a pair Drake cannot measure: nothing to say
                continue
            if distance is not None and distance < -OVERLAP_M:
                found.append((human, thing, -distance))
    return found


BODY_SHAPES = ("torso", "head")  # the person models' shapes that nothing stands in (docs/SCENARIOS.md)


def _aside_words(problem, constraint, value: float, was: float | None = None) -> str:
    """'top speed of the cup 97 cm/s', 'the robot arm passes 14 cm from the bowl', 'the robot
    arm goes 5 cm into the vase'; with ``was``, the change from it: 'the robot arm passes 14 cm
    from the bowl -> 1 cm', 'the robot arm goes 1 cm into the laptop -> passes 12 cm from it'."""
    first, second = (problem.label(a) for a in constraint.args[:2])
    if constraint.function.name != "max_speed" and problem.domain is not None:
        # the held thing first, wherever the domain's value order puts it ("the bottle passes
        # 9 cm from Sam", not "Sam passes 9 cm from the bottle")
        first, second = constraint.in_words_order(problem.domain, [first, second])
    shown = problem.model(constraint).format
    if constraint.function.name == "max_speed":
        return f"top speed of {first} {shown(value) if was is None else f'{shown(was)} -> {shown(value)}'}"

    def gap(v: float) -> tuple[str, str, str]:
        """(verb, size, preposition): a gap that rounds to nothing either way is touching
        (it read "goes 0 cm into it")."""
        if shown(abs(v)) == shown(0.0):
            return "touches", "", ""
        return ("goes", shown(-v), "into") if v < 0 else ("passes", shown(v), "from")

    verb, size, prep = gap(value)
    if was is not None:
        if gap(was)[0] == verb and size:
            return f"{_aside_words(problem, constraint, was)} -> {size}"
        return f"{_aside_words(problem, constraint, was)} -> {verb} {f'{size} {prep} ' if size else ''}it"
    return f"{first} {verb} {f'{size} {prep} ' if size else ''}{second}"


FLOOR_M = 0.05  # a thing whose base is this low and whose top is under PARKED_TOP_M is parked
PARKED_TOP_M = 0.5  # on the floor, out of the story's way (a table or a shelf stand is no such thing)
ASIDE_NEAREST = 4  # the things the arm passes nearest: enough to see what is in its way, few enough to read


def _each_needed(problem, scenario, record: dict, say) -> None:
    """Two or more intended fixes mean as many faults: each must be needed, or the repair
    session stops once the others repaired the skill and eval's "found" (every intended
    constraint) can never be met. One plan per entry, with the others alone."""
    from parsec_tui.core.domain import ActiveConstraint

    needed = record["intended"]["each_needed"] = {}
    for i, c in enumerate(scenario.intended):
        others = [ActiveConstraint(o) for j, o in enumerate(scenario.intended) if j != i]
        without = problem.plan(others, seed_from_last=False, remember=False)
        needed[c.key] = not without.success
        if without.success:
            record["problems"].append(f"the intended fix to {problem.render(c)} is not needed: the others alone "
                                      "repair the skill (drop it, or make the intent need it)")
        else:
            why = "; ".join(without.violations[without.constraint_violations:]) or without.fault or "it fails"
            say(f"  each fault needs its fix: without {problem.render(c)}, {why}")


def _authors_values(scenario) -> list[str]:
    """The values the scenario's own domain files define: what each file not shipped adds
    (``add_values``), or every value of a domain of its own that extends none."""
    from parsec_tui.core.domain import domain_files
    from parsec_tui.resources import scenarios_dir
    from parsec_tui.yamlio import load_yaml

    if scenario.domain_path is None:
        return []
    shipped = (scenarios_dir() / "domains").resolve()
    names: list[str] = []
    for path in domain_files(scenario.domain_path):
        if path.resolve().parent == shipped:
            continue
        data = load_yaml(path).data
        if isinstance(data, dict) and "extends" in data:
            names += [v for values in (data.get("add_values") or {}).values() for v in (values or {})]
        else:
            names += list(scenario.domain.values)
    return [n for n in dict.fromkeys(names) if n in scenario.domain.values
            and not scenario.domain.types[scenario.domain.values[n].type].lifted]


def _new_words(scenario, record: dict, say) -> None:
    """The words and WordNet senses of the values the author's domain adds, so that an author
    who may run only ``check`` can read what each sense means (``words senses`` says the same),
    and a word another value already has (a new person's "face" is Alex's head's too: the two
    tie in every sentence with it) or one that is mostly no noun ("can", "stand": read in every
    sentence they are in, whatever their role there)."""
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.text import STOP_WORDS

    names = _authors_values(scenario)
    if not names:
        return
    from parsec_tui.core.domain_words import DomainWordProposer

    domain = scenario.domain
    scorer, proposer = FeedbackScorer(domain), DomainWordProposer(domain)
    say("words of the values your domain adds (is each sense your thing? see docs/SCENARIOS.md section 2):")
    record["words"] = {}
    for name in names:
        value = domain.values[name]
        words = sorted(w.replace("_", " ") for w in value.exact)  # the value's name is one of them
        senses = proposer.senses(value)
        record["words"][name] = {"exact": words, "similar": [f"{n}: {d}" for n, d in senses]}
        say(f"  {name} ({value.label}): {', '.join(words) or 'no exact words'}")
        for sense, gloss in senses:
            say(f"    {sense}: {gloss}")
        shared: dict[str, list[str]] = {}
        for other in domain.values.values():
            if other.name != name and not domain.types[other.type].lifted:
                for word in sorted(set(words) & {w.replace("_", " ") for w in other.exact}):
                    shared.setdefault(other.label, []).append(word)
        for label, common in shared.items():
            alone = (f" (to name {value.label} alone, add a phrase with {domain.values[value.part_of].label}'s "
                     f"word, such as '{domain.values[value.part_of].label.lower()}'s {common[0]}')"
                     if value.part_of and not any(" " in w for w in value.exact) else
                     "" if value.part_of else " (keep a word only if people say it of both)")
            record["warnings"].append(f"{', '.join(repr(w) for w in common)} of {value.label} "
                                      f"{'is' if len(common) == 1 else 'are'} {label}'s word{'s' * (len(common) > 1)} "
                                      f"too: a sentence with {'it' if len(common) == 1 else 'one'} names both "
                                      f"alike, and the questioner has to ask which{alone}")
        noted = False
        for word in words:
            if " " in word:
                continue
            top = scorer.top_senses(word)
            why = ("a stop word" if word in STOP_WORDS else
                   f"more often a {POS_WORDS.get(top[0].pos(), 'word of another kind')} than a noun "
                   "(WordNet's counts)" if top and top[0].pos() != "n" else None)
            if why:
                noted = True
                say(f"    note: '{word}' is {why}: it names {value.label} in any sentence it is in, whatever "
                    "its role there; a phrase with it names it only where the phrase is")
        if not noted and words:  # said, so that silence is not read as "not looked at"
            say("    its words: none is a stop word or more often no noun")
        others = _others_parts_words(domain, value)
        if others:
            # a new person's "his hands", "her face" name the kitchen's Alex's parts, however far
            # away Alex is parked: the words are Alex's parts' own, and an extending domain cannot
            # take them (a docs-only author's Grandpa; only "head" and "face" were said)
            say(f"    note: {' and '.join(others)}, in a sentence about {value.label} too (\"his hands\", \"her "
                f"face\"): an extending domain cannot take a word from the domain it extends; give {value.label} a part "
                "only if the story is about one, with phrases that have their word (docs/SCENARIOS.md section 2)")


def _others_parts_words(domain, value) -> list[str]:
    """For a new whole (a person the author's domain adds), the single words of the parts of
    the other wholes of its type: "'face', 'head', ... name Alex's head". None for a part."""
    if value.part_of:
        return []
    out = []
    for part in domain.values.values():
        whole = domain.values.get(part.part_of) if part.part_of else None
        if whole is None or whole.name == value.name or whole.type != value.type:
            continue
        words = sorted(w for w in part.exact if "_" not in w and " " not in w)
        if words:
            out.append(f"{', '.join(repr(w) for w in words)} name {part.label}")
    return [out[0], *(o.replace(" name ", " ", 1) for o in out[1:])] if out else out


POS_WORDS = {"v": "verb", "a": "adjective", "s": "adjective", "r": "adverb"}


def _explanations(args, scenario, record: dict, say) -> None:
    """The explanations file eval would read: its format and labels only (never what a method
    asks of them: an author who writes them should not see that first)."""
    from pathlib import Path

    from parsec_tui.evaluation.corpus import QUALITIES, load_corpus
    from parsec_tui.evaluation.runner import default_corpus
    from parsec_tui.yamlio import FileError

    path = Path(args.explanations) if args.explanations else default_corpus(scenario.path, scenario.name)
    if not args.explanations and not path.exists():
        say(f"explanations: none at {path} (eval needs one; docs/SCENARIOS.md section 6)")
        return
    try:
        corpus = load_corpus(path)
    except FileError as exc:
        record["problems"].append(f"the explanations file cannot be used by eval: {exc}")
        return
    counts = {q: sum(e.quality == q for e in corpus) for q in (*QUALITIES, None)}
    record["explanations"] = {"path": str(path), "count": len(corpus), "high": counts["high"],
                              "low": counts["low"], "unlabelled": counts[None]}
    say(f"explanations: {path}: {len(corpus)} ({counts['high']} high, {counts['low']} low"
        + (f", {counts[None]} unlabelled" if counts[None] else "") + ")")
    if counts[None]:
        record["warnings"].append(f"{counts[None]} explanation(s) in {path} have no 'high|' or 'low|' mark: eval "
                                  "counts them only in its combined mean")


def _finish(args, record: dict, say) -> int:
    if args.json:
        print(json.dumps(record, indent=1))
    else:
        for warning in record["warnings"]:
            say(f"WARNING: {warning}")
        for problem in record["problems"]:
            say(f"NOT READY: {problem}")
        if record["ready"]:
            say("ready: the baseline fails its intent and the intended fix repairs it")
    return 0 if record["ready"] else 1


def _check_words(check, domain) -> str:
    if not check.predicate:
        return f"{check.metric} {check.bound_words()}"
    text = check.metric
    if check.at_most is not None or check.at_least is not None:
        unit = domain.types[[p for p in check.constraint.function.params if domain.types[p].lifted][0]].unit \
            if any(domain.types[p].lifted for p in check.constraint.function.params) else "m"
        from parsec_tui.core.units import format_quantity

        word, value = ("at most", check.at_most) if check.at_most is not None else ("at least", check.at_least)
        text += f" {word} {format_quantity(unit, value)}"
    elif not check.never:
        text += " holds throughout"
    return text
