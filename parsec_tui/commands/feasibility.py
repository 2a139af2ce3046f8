"""Fill the feasibility-check cache: re-plan every candidate constraint of a scenario once and keep which ones the robot can satisfy.

The TUI starts this in a separate process when a scenario's check is not cached yet;
``eval`` and ``run --feasibility on`` compute it in process.
"""

from __future__ import annotations

import argparse
import sys
import time

from parsec_tui.commands.common import description, fail


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("feasibility", help="fill the feasibility-check cache of scenarios (20-60 s each)",
                              description=description(__doc__))
    p.add_argument("scenarios", nargs="+", metavar="SCENARIO",
                   help="scenario file, or a name from scenarios/ (handoff, pouring, cleaning)")
    p.add_argument("--jobs", type=int, default=None,
                   help="worker processes sharing the candidates (default: one per core)")
    p.add_argument("--quiet", action="store_true", help="no progress")


def run(args: argparse.Namespace) -> int:
    import os

    from parsec_tui.planning.feasibility import run_check
    from parsec_tui.planning.feasibility_cache import cache_dir, cache_path, load_cached
    from parsec_tui.scenario import load_scenario

    if args.jobs is None:
        args.jobs = max(1, min(os.cpu_count() or 1, 4))
    if args.jobs < 1:
        return fail("--jobs must be at least 1")
    scenarios = [load_scenario(name) for name in args.scenarios]  # every file checked before any planning
    for scenario in scenarios:
        started = time.perf_counter()

        def progress(done: int, total: int) -> None:
            if not args.quiet and (done % 10 == 0 or done == total):
                print(f"\r{scenario.name}: {done}/{total}", end="", file=sys.stderr, flush=True)

        table = load_cached(scenario)
        if table is None:  # likeliest candidates first, the partial table written as it grows
            table = run_check(scenario, args.jobs, progress=progress)
        if not args.quiet:
            feasible = sum(v.feasible for v in table.values())
            where = cache_path(scenario) if load_cached(scenario) is not None else \
                f"not cached: cannot write {cache_dir()} (set PARSEC_CACHE_DIR to a writable folder)"
            print(f"\r{scenario.name}: {len(table)} candidates re-planned, {feasible} feasible, "
                  f"{time.perf_counter() - started:.1f} s -> {where}", file=sys.stderr)
    return 0
