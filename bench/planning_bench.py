"""Planner benchmark: ``python -m bench.planning_bench [--repeats N] [--json FILE]``.

For each scenario: median (and worst) solve time of the trained skill (baseline) and of
the repaired plan (the scenario's intended constraint as a bound, and as a cost), the
cost of dense verification, re-plan + verification against the target (median <= 0.3 s,
worst < 1 s), and how the re-plan time grows with the number of sampled points of a
bound (5-50) and with the number of added constraints (1-3). Not a test: numbers
depend on the machine.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

from parsec_tui.planning import ActiveConstraint, PlanningProblem
from parsec_tui.scenario import load_scenario

SCENARIOS = ("handoff", "pouring", "cleaning")
SAMPLE_COUNTS = (5, 10, 20, 35, 50)
# Extra constraints stacked on the intended one (compatible with it) for the growth study.
EXTRA = {
    "handoff": [("min_distance(arm, alex_head, distance)", {"distance": 0.2}), ("max_speed(cup, speed)", {"speed": 1.0})],
    "pouring": [("min_distance(arm, alex, distance)", {"distance": 0.15}), ("max_speed(cup, speed)", {"speed": 1.0})],
    "cleaning": [("upright(cup, angle)", {"angle": 25.0}), ("max_speed(cup, speed)", {"speed": 1.0})],
}
TARGET_MEDIAN, TARGET_WORST = 0.3, 1.0


def _constraint(scenario, spec, values):
    c = scenario.domain.constraint(spec)
    for t, v in values.items():
        c = c.with_value(t, v)
    return c


def _runs(problem, active, repeats, **kw):
    out = []
    for _ in range(repeats):
        problem.forget_last_good()  # as in the repair loop after a failed baseline: start from the demonstration
        cpu = time.process_time()
        result = problem.plan(active, seed_from_last=False, **kw)
        result.cpu_seconds = time.process_time() - cpu  # whole plan() call; wall times suffer on a loaded machine
        out.append(result)
    return out


def _median(values):
    return statistics.median(values) if values else float("nan")


def bench_scenario(name: str, repeats: int) -> dict:
    scenario = load_scenario(name)
    t0 = time.perf_counter()
    problem = PlanningProblem.from_scenario(scenario)
    build = time.perf_counter() - t0
    intended = [ActiveConstraint(c, "bound") for c in scenario.intended]
    row: dict = {"scenario": name, "build_s": build}
    baseline = _runs(problem, [], repeats)
    repaired = _runs(problem, intended, repeats)
    as_cost = _runs(problem, [ActiveConstraint(c, "cost") for c in scenario.intended], repeats)
    totals = [r.solve_seconds + r.verify_seconds for r in repaired]
    row.update(
        baseline_solve_median_s=_median([r.solve_seconds for r in baseline]),
        baseline_fails_intent=all(not r.intent_ok for r in baseline),
        repaired_solve_median_s=_median([r.solve_seconds for r in repaired]),
        repaired_solve_worst_s=max(r.solve_seconds for r in repaired),
        verify_median_s=_median([r.verify_seconds for r in repaired]),
        verify_samples=len(repaired[0].samples.get("t", [])),
        replan_plus_verify_median_s=_median(totals),
        replan_plus_verify_worst_s=max(totals),
        repaired_ok=all(r.success for r in repaired),
        replan_cpu_median_s=_median([r.cpu_seconds for r in repaired]),
        replan_cpu_worst_s=max(r.cpu_seconds for r in repaired),
        cost_solve_median_s=_median([r.solve_seconds for r in as_cost]),
        cost_ok=sum(r.success for r in as_cost),
    )
    row["by_samples"] = []
    for n in SAMPLE_COUNTS:
        runs = _runs(problem, intended, max(1, repeats // 2), samples=n)
        row["by_samples"].append({"samples": n, "solve_median_s": _median([r.solve_seconds for r in runs]),
                                  "dense_ok": all(r.success for r in runs)})
    row["by_constraints"] = []
    stack = list(intended)
    stacks = []
    for k in range(3):
        if k:
            spec, values = EXTRA[name][k - 1]
            stack = stack + [ActiveConstraint(_constraint(scenario, spec, values), "bound")]
        stacks.append(stack)
    for k, stack in enumerate(stacks):
        cold = _runs(problem, stack, max(1, repeats // 2))
        # As in the repair loop: each added constraint re-plans from the plan that met the previous ones.
        warm = []
        for _ in range(max(1, repeats // 2)):
            problem.forget_last_good()
            for previous in stacks[:k]:
                problem.plan(previous)
            warm.append(problem.plan(stack))
        row["by_constraints"].append({"constraints": len(stack), "keys": [a.key for a in stack],
                                      "solve_median_s": _median([r.solve_seconds for r in cold]),
                                      "verify_median_s": _median([r.verify_seconds for r in cold]),
                                      "ok": all(r.success for r in cold),
                                      "warm_solve_median_s": _median([r.solve_seconds for r in warm]),
                                      "warm_ok": all(r.success for r in warm)})
    return row


def render(rows: list[dict]) -> str:
    ms = lambda s: f"{s * 1000:.0f}"
    lines = ["| scenario | baseline solve ms | repaired solve ms (median / worst) | dense verify ms (samples) | "
             "re-plan + verify ms (median / worst) | whole plan() CPU ms (median / worst) | as cost: solve ms, ok | "
             "target met |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        met = r["replan_plus_verify_median_s"] <= TARGET_MEDIAN and r["replan_plus_verify_worst_s"] < TARGET_WORST
        lines.append(
            f"| {r['scenario']} | {ms(r['baseline_solve_median_s'])} (fails intent: {r['baseline_fails_intent']}) | "
            f"{ms(r['repaired_solve_median_s'])} / {ms(r['repaired_solve_worst_s'])} (ok: {r['repaired_ok']}) | "
            f"{ms(r['verify_median_s'])} ({r['verify_samples']}) | "
            f"{ms(r['replan_plus_verify_median_s'])} / {ms(r['replan_plus_verify_worst_s'])} | "
            f"{ms(r['replan_cpu_median_s'])} / {ms(r['replan_cpu_worst_s'])} | "
            f"{ms(r['cost_solve_median_s'])}, {r['cost_ok']} ok | {'yes' if met else 'NO'} |")
    lines += ["", "Re-plan solve ms by sampled points of the bound (dense check passes?):", "",
              "| scenario | " + " | ".join(f"{n} pts" for n in SAMPLE_COUNTS) + " |",
              "|---|" + "---|" * len(SAMPLE_COUNTS)]
    for r in rows:
        lines.append(f"| {r['scenario']} | " + " | ".join(
            f"{ms(b['solve_median_s'])} ({'ok' if b['dense_ok'] else 'FAIL'})" for b in r["by_samples"]) + " |")
    lines += ["", "Re-plan ms by number of added constraints: solve from the demonstration + verify "
              "(all hold?) / solve warm-started from the plan that met the previous constraints, as the "
              "repair loop does:", "",
              "| scenario | 1 | 2 | 3 | constraints |", "|---|---|---|---|---|"]
    for r in rows:
        cells = [f"{ms(b['solve_median_s'])} + {ms(b['verify_median_s'])} ({'ok' if b['ok'] else 'FAIL'}) / "
                 f"{ms(b['warm_solve_median_s'])} ({'ok' if b['warm_ok'] else 'FAIL'})"
                 for b in r["by_constraints"]]
        lines.append(f"| {r['scenario']} | " + " | ".join(cells) + f" | {', '.join(r['by_constraints'][-1]['keys'])} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bench.planning_bench", description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="runs per measurement (default 7)")
    parser.add_argument("--scenario", action="append", choices=SCENARIOS, help="only these scenarios")
    parser.add_argument("--json", metavar="FILE", help="also write the raw numbers as JSON")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        print("bench: --repeats must be at least 1", file=sys.stderr)
        return 2
    rows = []
    for name in args.scenario or SCENARIOS:
        print(f"benchmarking {name}…", file=sys.stderr, flush=True)
        rows.append(bench_scenario(name, args.repeats))
    print(render(rows))
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\n(load average at the end: {load:.1f} on {os.cpu_count()} cores; wall times include waiting for a core)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(rows, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
