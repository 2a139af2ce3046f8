"""Feasibility-check benchmark:
``python -m bench.feasibility_bench [SCENARIO ...] [--jobs N] [--ways check,tui-alone,tui,typed0,typed]
[--explanations N] [--tables DIR] [--json FILE]``.

For each scenario, the check is run from nothing (an empty cache dir of its own), in up
to three ways, one after the other in the same run:

- ``check``: ``feasibility.run_check`` in this process (what ``parsec-tui feasibility``
  and eval do: worker processes, likeliest candidates first, the partial table written
  as it grows);
- ``tui-alone``: as the TUI opens a scenario: its planner process starts
  (``ProcessPlanner``, prefetching) and, once it is up, starts ``parsec-tui
  feasibility`` in a separate niced process; the planner process only waits (the TUI
  before its planner process helped);
- ``tui``: the same, and the TUI's planner process, loaded already, checks the likeliest
  candidates between its requests (``feasibility.CheckHelper``; its verdicts are read
  with the check's, and the check takes them instead of planning them);
- ``typed0`` and ``typed``: what a person gets. As ``tui``, and the person explains what
  went wrong in one of the scenario's corpus sentences (``scenarios/explanations``), each
  in turn (``--explanations N``: N of them, spread evenly over the file, low and high
  alike; default all), in a fresh run each: ``typed0`` sends it at once (t = 0 s: the
  TUI queues it and starts the dialogue once its session is open and the trained plan
  made, as a sentence typed ahead), ``typed`` when a person typing 40 words a minute
  (``TYPING_CPS`` characters a second) has typed it. The dialogue (``RepairSession``
  with the default method, in this process, on the planner process's evidence, as the
  TUI's session step runs it) reads the sentence and tells the check what its posterior
  ranks highest (its focus: ``RemoteGrounding.focus`` -> the planner process -> the
  focus file the check's workers and the planner's helper read before each candidate).
  The scorer (WordNet) is loaded before the clock starts (the TUI loads it once per
  domain, beside the planner). A run stops at its first useful verdicts (its whole
  check is not measured: the ``tui`` way's is the same work). ``--check-nice N`` starts
  the TUI's check process at niceness N instead of the TUI's own (to measure what it costs
  under load).

and this measures, from the start (the scenario opening, for the tui ways):

- first verdict: the first verdict readable from the cache (what a dialogue can use);
- first useful: every intended constraint's verdict readable (the one the person means,
  ranked high by what the failed plan shows);
- whole: every candidate checked;
- for the typed ways, also when the sentence was sent (typed at), when the dialogue's focus
  reached the check (focused: its file appeared), when its first question was there (asked), and how long after sending the person waited for first useful (0 when
  the verdicts were there before);
- idle estimate: the parent's CPU time plus the workers' CPU time spread over the cores
  (what "whole" would be on this machine idle; CPU seconds stretch less under load than
  wall seconds, but do stretch: caches are shared); for the tui ways, every process's CPU
  time over the cores;
- useful idle estimate: the same for "first useful" (Linux: read from /proc at that
  moment): every process's CPU seconds until then spread over the cores, and never less
  than the busiest single process's own (one process cannot go faster than one core).

The watcher reads the cache only when its file changed (a stat per poll: parsing the
growing table 20 times a second cost the parent ~4 ms each time, counted in its CPU).

Targets (issue 14.4): first useful <= 5 s, whole <= 30 s, on this machine idle. The load
average is printed with every number: on a shared, loaded machine the times stretch.
Not a test: numbers depend on the machine.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import tempfile
import threading
import time

from parsec_tui.scenario import load_scenario

SCENARIOS = ("handoff", "pouring", "cleaning", "bottle_to_sam", "soup_low", "under_shelf", "tea_and_face",
             "over_laptop", "child_nearby", "bowl_past_sam")
TYPING_CPS = 40 * 5 / 60  # 40 words a minute of 5 characters: a typing speed, in characters a second
TARGET_FIRST_USEFUL_S, TARGET_WHOLE_S = 5.0, 30.0


def _proc_cpu(pid: int) -> tuple[float, float, int] | None:
    """(own CPU s, CPU s of its children that ended and were waited for, parent pid) from /proc."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    tick = os.sysconf("SC_CLK_TCK")
    return (int(fields[11]) + int(fields[12])) / tick, (int(fields[13]) + int(fields[14])) / tick, int(fields[1])


def tree_cpu(self_before: float, children_before: float) -> tuple[float, float] | None:
    """(CPU s of this process and all its descendants since the measure began, the busiest
    single process's own CPU s), or None without /proc."""
    if not os.path.isdir("/proc/self"):
        return None
    procs = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            found = _proc_cpu(int(entry))
            if found is not None:
                procs[int(entry)] = found
    me = os.getpid()
    kids: dict[int, list[int]] = {}
    for pid, (_, _, parent) in procs.items():
        kids.setdefault(parent, []).append(pid)
    own = resource.getrusage(resource.RUSAGE_SELF)
    ended = resource.getrusage(resource.RUSAGE_CHILDREN)
    total = (own.ru_utime + own.ru_stime - self_before) + (ended.ru_utime + ended.ru_stime - children_before)
    busiest = own.ru_utime + own.ru_stime - self_before
    todo = list(kids.get(me, []))
    while todo:
        pid = todo.pop()
        mine, waited, _ = procs[pid]
        total += mine + waited
        busiest = max(busiest, mine)
        todo += kids.get(pid, [])
    return total, busiest


def _cpu_now() -> tuple[float, float]:
    own = resource.getrusage(resource.RUSAGE_SELF)
    ended = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, ended.ru_utime + ended.ru_stime


def useful_estimate(cpu_before: tuple[float, float]) -> float | None:
    found = tree_cpu(*cpu_before)
    if found is None:
        return None
    total, busiest = found
    return round(max(total / (os.cpu_count() or 1), busiest), 1)


class Changed:
    """Is a file different from when last asked (its size and modification time)?"""

    def __init__(self) -> None:
        self.seen: dict[str, tuple[int, int] | None] = {}

    def __call__(self, path) -> bool:
        try:
            st = os.stat(path)
            now = (st.st_mtime_ns, st.st_size)
        except OSError:
            now = None
        changed = self.seen.get(str(path), ()) != now
        self.seen[str(path)] = now
        return changed


class Readable:
    """What a dialogue can read of a running check, as it reads it: the check's table and
    the TUI's helper's verdicts, each file parsed again only when it changed. A call gives
    (every verdict readable, the check's ``load_check`` or None)."""

    def __init__(self, scenario, key: str) -> None:
        from parsec_tui.planning import feasibility_cache

        self.scenario, self.key, self.cache = scenario, key, feasibility_cache
        self.paths = feasibility_cache.cache_path(scenario, key), feasibility_cache.helped_path(scenario, key)
        self.changed = Changed()
        self.found, self.helped = None, {}

    def __call__(self) -> tuple[dict, tuple | None]:
        if self.changed(self.paths[0]):
            self.found = self.cache.load_check(self.scenario, self.key)
        if self.changed(self.paths[1]):
            self.helped = self.cache.load_helped(self.scenario, self.key)
        return {**self.helped, **(self.found[0] if self.found else {})}, self.found


def measure(name: str, jobs: int) -> dict:
    from parsec_tui.planning import feasibility, feasibility_cache

    scenario = load_scenario(name)
    intended = {c.key for c in scenario.intended}
    folder = tempfile.mkdtemp(prefix="parsec-feasibility-bench-")
    os.environ["PARSEC_CACHE_DIR"] = folder
    seen: dict[str, float] = {}
    started = time.perf_counter()
    done = threading.Event()

    key = feasibility_cache.cache_key(scenario)  # once: computing it reads the domain files (~0.04 CPU s)
    path = feasibility_cache.cache_path(scenario, key)
    changed = Changed()
    cpu_before = _cpu_now()

    def watch() -> None:  # what a dialogue would read, as it would read it: the cache file
        while not done.is_set():
            found = feasibility_cache.load_check(scenario, key) if changed(path) else None
            if found is not None:
                now = time.perf_counter() - started
                seen.setdefault("first verdict", now)
                if intended and all(k in found[0] for k in intended) and "first useful" not in seen:
                    seen["first useful"] = now
                    seen["useful idle estimate"] = useful_estimate(cpu_before)
            time.sleep(0.05)

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    load_before = os.getloadavg()[0]
    children_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    self_before = time.process_time()
    table = feasibility.run_check(scenario, jobs)
    whole = time.perf_counter() - started
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    worker_cpu = (children.ru_utime - children_before.ru_utime) + (children.ru_stime - children_before.ru_stime)
    parent_cpu = time.process_time() - self_before
    done.set()
    watcher.join()
    intended_checked = [k for k in intended if k in table]
    return {"scenario": name, "jobs": jobs, "candidates": len(table),
            "first_verdict_s": seen.get("first verdict"),
            "first_useful_s": seen.get("first useful") if intended_checked else None,
            "intended_checked": intended_checked, "whole_s": whole,
            "useful_idle_estimate_s": seen.get("useful idle estimate") if intended_checked else None,
            "worker_cpu_s": round(worker_cpu, 2), "parent_cpu_s": round(parent_cpu, 2),
            # what the whole check would take with the workers' CPU time spread over idle cores
            "whole_idle_estimate_s": round(parent_cpu + worker_cpu / min(jobs, os.cpu_count() or 1), 1),
            "load_before": round(load_before, 2), "load_after": round(os.getloadavg()[0], 2)}


def measure_tui(name: str, help_check: bool) -> dict:
    """The check as the TUI starts it (see the module docstring), with or without its
    planner process helping."""
    from parsec_tui.planning import feasibility_cache
    from parsec_tui.tui.planner_process import ProcessPlanner
    from parsec_tui.tui.planners import FeasibilityChecks

    scenario = load_scenario(name)
    intended = {c.key for c in scenario.intended}
    folder = tempfile.mkdtemp(prefix="parsec-feasibility-bench-")
    os.environ["PARSEC_CACHE_DIR"] = folder
    os.environ.pop("PARSEC_NO_FEASIBILITY", None)
    load_before = os.getloadavg()[0]
    children_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    self_before = time.process_time()
    seen: dict[str, float] = {}
    checks = FeasibilityChecks()
    cpu_before = _cpu_now()
    started = time.perf_counter()
    planner = ProcessPlanner(scenario, checks=checks, prefetch=True, help_check=help_check)
    try:
        planner.plan([], seed_from_last=False)  # the session's first plan: the check starts once the child is up
        candidates = 0
        key = feasibility_cache.cache_key(scenario)  # once: the watch loop must not take the CPU it measures
        reader = Readable(scenario, key)
        while time.perf_counter() - started < 3600:
            table, found = reader()
            now = time.perf_counter() - started
            if table:
                seen.setdefault("first verdict", now)
                if intended and all(k in table for k in intended) and "first useful" not in seen:
                    seen["first useful"] = now
                    seen["useful idle estimate"] = useful_estimate(cpu_before)
            if found is not None and found[1]:
                candidates = len(found[0])
                seen["whole"] = now
                break
            if not checks.running() and found is None:
                raise RuntimeError("the feasibility check process ended without a check")
            time.sleep(0.05)
    finally:
        planner.close()
        checks.stop()
        for process in checks._processes:
            process.wait()
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (children.ru_utime - children_before.ru_utime) + (children.ru_stime - children_before.ru_stime)
    cpu += time.process_time() - self_before
    return {"scenario": name, "way": "tui" if help_check else "tui-alone", "candidates": candidates,
            "first_verdict_s": seen.get("first verdict"), "first_useful_s": seen.get("first useful"),
            "whole_s": seen.get("whole"), "cpu_s": round(cpu, 2),
            "useful_idle_estimate_s": seen.get("useful idle estimate"),
            "whole_idle_estimate_s": round(cpu / (os.cpu_count() or 1), 1),
            "load_before": round(load_before, 2), "load_after": round(os.getloadavg()[0], 2)}


def corpus_sample(name: str, count: int | None) -> list:
    """The scenario's corpus explanations, or ``count`` of them spread evenly over the file."""
    from parsec_tui.evaluation.corpus import load_corpus
    from parsec_tui.evaluation.runner import default_corpus

    scenario = load_scenario(name)
    explanations = load_corpus(default_corpus(scenario.path, scenario.name))
    if count is None or count >= len(explanations):
        return explanations
    return [explanations[i * len(explanations) // count] for i in range(count)]


def measure_typed(name: str, explanation, at: float | None, scorer) -> dict:
    """A person explains (see the module docstring): ``at`` seconds after opening, or once
    typed at ``TYPING_CPS`` (None)."""
    from parsec_tui.planning import feasibility_cache
    from parsec_tui.session.repair import RepairSession
    from parsec_tui.tui.planner_process import ProcessPlanner
    from parsec_tui.tui.planners import FeasibilityChecks

    scenario = load_scenario(name)
    intended = {c.key for c in scenario.intended}
    folder = tempfile.mkdtemp(prefix="parsec-feasibility-bench-")
    os.environ["PARSEC_CACHE_DIR"] = folder
    os.environ.pop("PARSEC_NO_FEASIBILITY", None)
    typed_at = len(explanation.text) / TYPING_CPS if at is None else at
    load_before = os.getloadavg()[0]
    seen: dict[str, float] = {}
    failed: list[BaseException] = []
    checks = FeasibilityChecks()
    key = feasibility_cache.cache_key(scenario)  # before the clock: the TUI's start cache knows it already
    focus = feasibility_cache.focus_path(scenario, key)
    cpu_before = _cpu_now()
    started = time.perf_counter()
    planner = ProcessPlanner(scenario, checks=checks, prefetch=True, help_check=True)
    session = RepairSession(planner, scenario, seed=0, scorer=scorer)

    stop = threading.Event()  # first useful came before the sentence: nothing is left to measure

    def person() -> None:  # the TUI's session step: open, plan the trained skill, then the sentence
        try:
            session.start()
            seen["planned"] = time.perf_counter() - started
            if stop.wait(max(0.0, typed_at - (time.perf_counter() - started))):
                return
            seen["typed at"] = time.perf_counter() - started
            session.explain(explanation.text)
            seen["asked"] = time.perf_counter() - started
        except BaseException as exc:  # noqa: BLE001 - said by the row
            failed.append(exc)

    thread = threading.Thread(target=person, daemon=True)
    thread.start()
    try:
        reader = Readable(scenario, key)
        while time.perf_counter() - started < 600 and not failed:
            table, found = reader()
            now = time.perf_counter() - started
            if table:
                seen.setdefault("first verdict", now)
            if "focused" not in seen and os.path.exists(focus):
                seen["focused"] = now  # the dialogue's focus reached the check
            if intended and all(k in table for k in intended):
                seen["first useful"] = now
                seen["useful idle estimate"] = useful_estimate(cpu_before)
                break
            if found is not None and found[1]:
                break  # complete without every intended one (not a candidate)
            time.sleep(0.05)
        stop.set()
        thread.join(timeout=120)  # its first question, for the row
    finally:
        planner.close()
        checks.stop()
    if failed:
        raise failed[0]
    useful = seen.get("first useful")
    return {"scenario": name, "way": "typed0" if at == 0 else "typed", "line": explanation.line,
            "quality": explanation.quality, "text": explanation.text, "candidates": 0,
            "first_verdict_s": seen.get("first verdict"), "first_useful_s": useful,
            "typed_at_s": round(seen.get("typed at", typed_at), 2), "asked_s": seen.get("asked"), "focused_s": seen.get("focused"),
            "waited_s": None if useful is None else round(max(0.0, useful - seen.get("typed at", typed_at)), 2),
            "whole_s": None, "useful_idle_estimate_s": seen.get("useful idle estimate"),
            "whole_idle_estimate_s": float("nan"),
            "load_before": round(load_before, 2), "load_after": round(os.getloadavg()[0], 2)}


def save_table(folder: str, name: str) -> None:
    """The check's table the last ``measure`` made (its cache file), copied to ``folder``."""
    import shutil

    from parsec_tui.planning import feasibility_cache

    os.makedirs(folder, exist_ok=True)
    shutil.copy(feasibility_cache.cache_path(load_scenario(name)), os.path.join(folder, f"{name}.json"))


def _present(rows: list, key: str) -> list:
    """``key``'s values over ``rows``, those measured (a run that did not get there has None)."""
    return [r[key] for r in rows if r.get(key) is not None]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenarios", nargs="*", default=list(SCENARIOS))
    p.add_argument("--jobs", type=int, default=max(1, min(os.cpu_count() or 1, 4)))
    p.add_argument("--ways", default="check",
                   help="check, tui-alone, tui, typed0, typed (comma-separated, run in this order; see above)")
    p.add_argument("--explanations", type=int, metavar="N",
                   help="the typed ways: N corpus explanations per scenario, spread evenly (default: all)")
    p.add_argument("--tables", metavar="DIR", help="copy each check way's table (its cache file) to DIR/<scenario>.json")
    p.add_argument("--check-nice", type=int, metavar="N",
                   help="the tui and typed ways: start the TUI's check process at niceness N (default: the TUI's, "
                        "tui.planners.CHECK_NICE)")
    p.add_argument("--json", metavar="FILE")
    args = p.parse_args(argv)
    if args.check_nice is not None:
        from parsec_tui.tui import planners

        planners.CHECK_NICE = args.check_nice
    ways = [w.strip() for w in args.ways.split(",") if w.strip()]
    if not set(ways) <= {"check", "tui-alone", "tui", "typed0", "typed"}:
        p.error("--ways takes check, tui-alone, tui, typed0 and typed")
    rows = []
    print(f"{'scenario':14} {'way':9} {'cands':>5} {'first':>7} {'useful':>7} {'(idle)':>7} {'whole':>7} {'(idle)':>8}  load   "
          f"({args.jobs} workers for check; the TUI's default for the tui ways; {os.cpu_count()} cores)")
    fmt = lambda v: "   n/a" if v is None else f"{v:6.1f}s"  # noqa: E731
    scorers: dict = {}
    for name in args.scenarios:
        for way in ways:
            if way in ("typed0", "typed"):
                scenario = load_scenario(name)
                if scenario.domain.name not in scorers:
                    from parsec_tui.tui.app import real_scorer

                    scorers[scenario.domain.name] = real_scorer(scenario)
                for explanation in corpus_sample(name, args.explanations):
                    row = measure_typed(name, explanation, 0.0 if way == "typed0" else None,
                                        scorers[scenario.domain.name])
                    rows.append(row)
                    print(f"{name:14} {way:9} {'l' + str(row['line']):>5} {fmt(row['first_verdict_s'])} "
                          f"{fmt(row['first_useful_s'])} {fmt(row.get('useful_idle_estimate_s'))}  typed at "
                          f"{row['typed_at_s']:.1f}s, focused {fmt(row['focused_s'])}, asked {fmt(row['asked_s'])}, "
                          f"waited {fmt(row['waited_s'])}  "
                          f"{row['load_before']:.1f}->{row['load_after']:.1f}  {row['quality']}|{row['text'][:50]}",
                          flush=True)
                continue
            row = measure(name, args.jobs) if way == "check" else measure_tui(name, help_check=way == "tui")
            if way == "check" and args.tables:
                save_table(args.tables, name)
            row.setdefault("way", way)
            rows.append(row)
            print(f"{name:14} {way:9} {row['candidates']:5d} {fmt(row['first_verdict_s'])} "
                  f"{fmt(row['first_useful_s'])} {fmt(row.get('useful_idle_estimate_s'))} {fmt(row['whole_s'])} "
                  f"{row['whole_idle_estimate_s']:7.1f}s  "
                  f"{row['load_before']:.1f}->{row['load_after']:.1f}", flush=True)
    for way in ways:
        mine = [r for r in rows if r["way"] == way]
        useful, useful_idle = _present(mine, "first_useful_s"), _present(mine, "useful_idle_estimate_s")
        wholes = _present(mine, "whole_s")
        wholes_idle = [r["whole_idle_estimate_s"] for r in mine if r["whole_s"] is not None]
        if useful:
            print(f"{way}: first useful median {statistics.median(useful):.1f} s, worst {max(useful):.1f} s "
                  f"(idle estimate median {statistics.median(useful_idle or [float('nan')]):.1f} s, worst "
                  f"{max(useful_idle or [float('nan')]):.1f} s; target <= {TARGET_FIRST_USEFUL_S:g} s idle)")
        if way in ("typed0", "typed"):
            for name in args.scenarios:
                per = [r for r in mine if r["scenario"] == name]
                got, idle = _present(per, "first_useful_s"), _present(per, "useful_idle_estimate_s")
                waited = _present(per, "waited_s")
                if got:
                    print(f"  {name:14} first useful median {statistics.median(got):.1f} s, worst {max(got):.1f} s "
                          f"(idle median {statistics.median(idle or [float('nan')]):.1f}, worst "
                          f"{max(idle or [float('nan')]):.1f}); waited after sending: median "
                          f"{statistics.median(waited):.1f} s, worst {max(waited):.1f} s; "
                          f"{len(per) - len(got)} of {len(per)} without")
        if wholes:
            print(f"{way}: whole check median {statistics.median(wholes):.1f} s, worst {max(wholes):.1f} s "
                  f"(idle estimate median {statistics.median(wholes_idle):.1f} s, worst {max(wholes_idle):.1f} s; "
                  f"target <= {TARGET_WHOLE_S:g} s idle)")
    print("Wall seconds stretch with the load shown; the targets are for this machine idle.")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
