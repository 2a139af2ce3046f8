"""Start-up a person waits for: ``python -m bench.startup [--repeats 5] [--json FILE]``.

* ``ask``: from launching ``parsec-tui ask handoff "<explanation>"`` (interactive, stdin a
  pipe) to its first question on stdout, for an explanation without a number and one with.
* the TUI: from launching the app (a fresh process, Textual headless at 160x45, the real
  scorer and planner) to its first screen (the robot's opening line shown, answer box
  ready), and from pressing Enter on the explanation to the first question on screen.

Each is measured ``--repeats`` times and the median (and worst) reported, in three states:

* warm: the start-up caches exist and the files are in the OS page cache (every later start);
* cold: the same caches, but the OS page cache dropped before each launch
  (``sync; echo 3 > /proc/sys/vm/drop_caches``, root only; said when not possible): a start
  after a reboot, every file read from disk;
* first: an empty cache folder (``$PARSEC_CACHE_DIR``), once per install: the WordNet
  index and the unit vocabulary are made then (and the feasibility check is not run:
  ``PARSEC_NO_FEASIBILITY=1`` for every state, it is a one-off background job per scenario).

Wall seconds depend on how busy the machine is: the load average is printed with them, and
the launched process's own CPU seconds beside (on an idle machine wall ~ CPU + disk). Not
a test: targets (ask <= 3 s; TUI first screen <= 1.5 s, first question <= 1 s after Enter)
are printed as met or missed.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import selectors
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ASK_EXPLANATIONS = {
    "no number": "you spilled the tea, keep the cup upright",
    "a number": "keep the cup within 20 degrees of upright",
}
TUI_EXPLANATION = "you spilled the tea, keep the cup upright"
TARGETS = {"ask": 3.0, "tui_screen": 1.5, "tui_question": 1.0}
HANG_S = 300.0


def drop_page_cache() -> bool:
    try:
        subprocess.run(["sync"], check=False)
        Path("/proc/sys/vm/drop_caches").write_text("3\n")
        return True
    except OSError:
        return False


def _env(cache: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PARSEC_CACHE_DIR"] = str(cache)
    env["PARSEC_NO_FEASIBILITY"] = "1"
    env.setdefault("PARSEC_LOG_DIR", tempfile.mkdtemp(prefix="parsec-bench-log-"))
    return env


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def time_ask(explanation: str, cache: Path, data: Path) -> tuple[float, float]:
    """(wall seconds to the first question, the process's CPU seconds by then)."""
    exe = Path(sys.executable).with_name("parsec-tui")
    env = _env(cache)
    env["XDG_DATA_HOME"] = str(data)  # the user lexicon: never the real one
    cpu0 = _children_cpu()
    started = time.perf_counter()
    proc = subprocess.Popen([str(exe), "ask", "handoff", explanation], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    sel = selectors.DefaultSelector()
    sel.register(proc.stdout, selectors.EVENT_READ)
    seen = b""
    try:
        while b"robot:" not in seen or b"?" not in seen.split(b"robot:", 1)[1]:
            if time.perf_counter() - started > HANG_S:
                raise RuntimeError(f"no question within {HANG_S:.0f} s")
            if not sel.select(timeout=1.0):
                if proc.poll() is not None:
                    raise RuntimeError(f"ask ended ({proc.returncode}): {proc.stderr.read().decode()[-300:]}")
                continue
            chunk = os.read(proc.stdout.fileno(), 4096)
            if not chunk:
                raise RuntimeError(f"ask closed stdout: {proc.stderr.read().decode()[-300:]}")
            seen += chunk
        wall = time.perf_counter() - started
    finally:
        proc.kill()
        proc.wait()
    return wall, _children_cpu() - cpu0


TUI_CHILD = r"""
import asyncio, json, sys, time
launched = float(sys.argv[1])
async def main():
    from parsec_tui.tui.app import ParsecApp
    app = ParsecApp("handoff", data_dir=sys.argv[2], lexicon=None)
    out = {}
    async with app.run_test(size=(160, 45)) as pilot:
        screen = app.repair  # the repair screen: the app's default screen, a view on the session
        while not (screen.phase == "explain" and screen.conversation.turns):
            await asyncio.sleep(0.005)
        out["screen"] = time.time() - launched
        out["cpu_screen"] = time.process_time()
        box = screen.answer_bar.input
        box.focus()
        box.value = sys.argv[3]
        await pilot.pause()
        entered = time.time()
        await pilot.press("enter")
        while screen.phase != "asking":
            if screen.phase in ("broken",):
                raise SystemExit("the TUI broke")
            await asyncio.sleep(0.005)
        out["question"] = time.time() - entered
        out["cpu"] = time.process_time()  # this process's own CPU seconds by then (all its threads)
        out["text"] = screen.question.text
    print(json.dumps(out))
asyncio.run(main())
"""


def time_tui(cache: Path, data: Path) -> tuple[float, float, float, float, float]:
    """(seconds to the first screen, seconds from Enter to the first question, CPU seconds of
    the whole run with its planner process, the TUI process's own CPU seconds at its first
    screen and at its first question)."""
    env = _env(cache)
    env["TEXTUAL_ANIMATIONS"] = "none"
    cpu0 = _children_cpu()
    launched = time.time()
    out = subprocess.run([sys.executable, "-c", TUI_CHILD, repr(launched), str(data), TUI_EXPLANATION],
                         capture_output=True, text=True, env=env, timeout=HANG_S)
    if out.returncode != 0:
        raise RuntimeError(f"TUI bench child failed: {out.stderr[-400:]}")
    result = json.loads(out.stdout.strip().splitlines()[-1])
    return (result["screen"], result["question"], _children_cpu() - cpu0, result["cpu_screen"],
            result["cpu"])


def compiled_package() -> str:
    """Make sure the package's bytecode is written, as an installed wheel has it (pip compiles
    at install; ``make setup`` does for a checkout): under PYTHONDONTWRITEBYTECODE=1 an
    editable install's first import writes none, and every start compiles the package
    again. What was found is said with the numbers."""
    import compileall
    import importlib.util

    import parsec_tui

    package = Path(parsec_tui.__file__).parent
    sources = list(package.rglob("*.py"))
    stale = [p for p in sources if not Path(importlib.util.cache_from_source(str(p))).exists()
             or Path(importlib.util.cache_from_source(str(p))).stat().st_mtime < p.stat().st_mtime]
    if not stale:
        return "the package's bytecode was up to date"
    compileall.compile_dir(str(package), quiet=1)
    return f"compiled the package's bytecode first ({len(stale)} of {len(sources)} modules had none or a stale one)"


def _summary(values: list[float]) -> str:
    return f"median {statistics.median(values):5.2f} s (worst {max(values):5.2f})"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--states", default="warm,cold,first")
    parser.add_argument("--what", default="ask,tui", help="ask, tui or both (default)")
    parser.add_argument("--json", metavar="FILE")
    args = parser.parse_args(argv)
    what = {w.strip() for w in args.what.split(",") if w.strip()}
    states = [s.strip() for s in args.states.split(",") if s.strip()]
    report: dict = {"load_before": os.getloadavg()[0], "cores": os.cpu_count(), "rows": []}
    print(f"start-up, median of {args.repeats}; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          f"{compiled_package()}")
    can_drop = "cold" not in states or drop_page_cache()
    if not can_drop:
        print("cold: cannot drop the page cache here (needs root); cold runs are skipped")
        states.remove("cold")
    with tempfile.TemporaryDirectory(prefix="parsec-bench-") as tmp:
        tmp = Path(tmp)
        warm_cache, data = tmp / "cache", tmp / "data"
        time_ask("keep the cup upright", warm_cache, data)  # fills the caches the warm and cold runs use
        if "tui" in what:  # and the TUI's start cache (its planner process writes it once prefetched)
            time_tui(warm_cache, data)
            if not any((warm_cache / "start").glob("*.json")):
                print("warm-up: the TUI's start cache was not written (the warm runs wait for the planner)")
        for state in states:
            for label, explanation in (ASK_EXPLANATIONS.items() if "ask" in what else ()):
                walls, cpus = [], []
                for i in range(args.repeats):
                    cache = tmp / f"first-{label}-{i}" if state == "first" else warm_cache
                    if state == "cold":
                        drop_page_cache()
                    wall, cpu = time_ask(explanation, cache, data)
                    walls.append(wall)
                    cpus.append(cpu)
                met = "met" if statistics.median(walls) <= TARGETS["ask"] else "missed"
                print(f"ask, {label:9} {state:5}: first question {_summary(walls)}, "
                      f"CPU {statistics.median(cpus):4.2f} s  [target {TARGETS['ask']:g} s: {met}]")
                report["rows"].append({"what": "ask", "explanation": label, "state": state,
                                       "wall_s": walls, "cpu_s": cpus})
            if "tui" not in what:
                continue
            screens, questions, cpus, own_screen, own_question = [], [], [], [], []
            for i in range(args.repeats):
                cache = tmp / f"first-tui-{i}" if state == "first" else warm_cache
                if state == "cold":
                    drop_page_cache()
                screen, question, cpu, cpu_screen, cpu_question = time_tui(cache, data)
                screens.append(screen)
                questions.append(question)
                cpus.append(cpu)
                own_screen.append(cpu_screen)
                own_question.append(cpu_question)
            met_s = "met" if statistics.median(screens) <= TARGETS["tui_screen"] else "missed"
            met_q = "met" if statistics.median(questions) <= TARGETS["tui_question"] else "missed"
            print(f"TUI, {state:5}: first screen {_summary(screens)} [target {TARGETS['tui_screen']:g} s: {met_s}]; "
                  f"first question {_summary(questions)} after Enter [target {TARGETS['tui_question']:g} s: {met_q}]")
            print(f"TUI, {state:5}: CPU of the TUI process {statistics.median(own_screen):4.2f} s at its first screen, "
                  f"{statistics.median(own_question):4.2f} s at its first question; the whole run with its planner "
                  f"process {statistics.median(cpus):4.2f} s")
            report["rows"].append({"what": "tui", "state": state, "screen_s": screens, "question_s": questions,
                                   "cpu_s": cpus, "tui_cpu_screen_s": own_screen, "tui_cpu_question_s": own_question})
    report["load_after"] = os.getloadavg()[0]
    print(f"load average after: {report['load_after']:.1f}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
