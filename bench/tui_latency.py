"""Keys during a re-plan, and quitting: ``python -m bench.tui_latency [--keys 30] [--quits 5]``.

* key latency: the TUI (a fresh process, Textual headless at 120x40, the real scorer and
  the real Drake planner, handoff) is explained to and answered as the simulated user until
  the dialogue adds its constraint; then, while the re-plan runs (F5 starts another when
  one ends), letters are pressed one at a time and each is timed from being sent to being
  handled: from the key event given to Textual's driver (as a terminal's key arrives) to the
  answer box's value taking it (on the UI thread). ``Pilot.press`` is not the clock: it
  returns once the whole app is idle, after a short re-plan has ended. Keys are sent 20 ms
  apart, and only keys sent and handled while a plan was running count. Reported: the median
  and worst of ``--keys`` keys, with the planner in its own process (what the TUI uses)
  and, for comparison, in the TUI's process (``local_planner``: pydrake holds the GIL).
* quit: from ctrl+q to the TUI's process having ended (a fresh process each time), when
  idle and while a re-plan runs; median of ``--quits``.

Not a test: targets (a key handled within 100 ms during a re-plan; quit within 1 s) are
printed as met or missed, with the load average beside (the machine is shared).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

EXPLANATION = "you spilled the tea, keep the cup upright"
TARGETS = {"key_ms": 100.0, "quit_s": 1.0}
HANG_S = 600.0
ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------------- the TUI's process
async def _repaired_once(app, pilot):
    """Explain and answer as the simulated user until the dialogue's constraint is in force."""
    from parsec_tui.core.simulated_user import SimulatedUser

    screen = app.repair
    await _until(pilot, lambda: screen.phase in ("explain", "done") and screen.session is not None
                 and screen.scorer is not None and not screen.planning)
    user = SimulatedUser(screen.scenario.domain, screen.scenario.intended)
    await _type(pilot, screen, EXPLANATION)
    await _until(pilot, lambda: screen.phase in ("asking", "planning", "explain", "done") and screen.phase != "thinking")
    while screen.phase == "asking":
        question = screen.question
        answer = user.respond(question)
        if question.kind == "value":
            unit = getattr(question, "unit", None)
            said = f"{answer.value * 100:g} cm" if unit == "m" else f"{answer.value:g} degrees" if unit == "deg" \
                else f"{answer.value:g}"
            await _type(pilot, screen, said)
        else:
            await pilot.press({"yes": "y", "no": "n"}.get(answer.kind, "u"))
        await _until(pilot, lambda: screen.question is not question and screen.phase != "thinking")
    if not screen.active:
        raise SystemExit(f"the dialogue added no constraint (phase {screen.phase})")


async def _until(pilot, condition):
    end = time.monotonic() + HANG_S
    while not condition():
        if time.monotonic() > end:
            raise SystemExit("the TUI hung")
        await pilot.pause(0.01)


async def _type(pilot, screen, text):
    box = screen.answer_bar.input
    box.focus()
    box.value = text
    await pilot.pause()
    await pilot.press("enter")


def _send(app, key: str, character: str | None = None) -> None:
    """One key as the terminal sends it (Textual's driver), without waiting: ``Pilot.press``
    returns only once the whole app is idle, i.e. after a short re-plan has ended."""
    from textual import events

    event = events.Key(key, character)
    event.set_sender(app)
    app._driver.send_message(event)


async def _soon(condition) -> None:
    end = time.monotonic() + HANG_S
    while not condition():
        if time.monotonic() > end:
            raise SystemExit("the TUI hung")
        await asyncio.sleep(0.001)


async def _key_handled(pilot, screen, box, letter: str, handled: dict) -> None:
    """Send one key and wait until the answer box holds it."""
    handled.clear()
    _send(pilot.app, letter, letter)
    end = time.monotonic() + HANG_S
    while "at" not in handled:
        if time.monotonic() > end:
            raise SystemExit(f"the key {letter!r} was never handled: {box.value!r}")
        await asyncio.sleep(0.001)


async def measure_keys(planner: str, keys: int) -> dict:
    from parsec_tui.tui.app import ParsecApp
    from parsec_tui.tui.planners import local_planner

    kwargs = {"planner_factory": local_planner} if planner == "local" else {}
    app = ParsecApp("handoff", data_dir=Path(tempfile.mkdtemp(prefix="parsec-bench-data-")), lexicon=None,
                    **kwargs)
    latencies: list[float] = []
    replans = 0
    async with app.run_test(size=(120, 40)) as pilot:
        await _repaired_once(app, pilot)
        screen = app.repair
        box = screen.answer_bar.input
        handled: dict[str, object] = {}

        def changed(value: str) -> None:  # runs as the box takes the key (on the UI thread)
            handled.setdefault("at", time.perf_counter())
            handled.setdefault("planning", screen.planning)

        screen.watch(box, "value", changed, init=False)
        letters = "abcdefghijklmnopqrstuvwxyz"
        end = time.monotonic() + HANG_S
        while len(latencies) < keys and time.monotonic() < end:
            if not screen.planning:
                await _until(pilot, lambda: screen.phase in ("explain", "done") and not screen.planning)
                box.value = ""
                before = screen.session.last
                _send(app, "f5")
                await _soon(lambda: screen.planning or screen.session.last is not before)
                replans += 1
                continue
            letter = letters[len(latencies) % len(letters)]
            before_text = box.value
            was_planning = screen.planning
            sent = time.perf_counter()
            await _key_handled(pilot, screen, box, letter, handled)
            if box.value != before_text + letter:
                raise SystemExit(f"the key {letter!r} was not handled as typing: {box.value!r}")
            if was_planning and handled["planning"]:  # sent and handled during a re-plan
                latencies.append(float(handled["at"]) - sent)
            await asyncio.sleep(0.02)  # a person's keys are tens of ms apart, not back to back
        await pilot.press("ctrl+q")
    return {"planner": planner, "latency_s": latencies, "replans": replans}


async def quit_child(state: str) -> None:
    """Run the TUI, get it to ``state`` (idle or replanning), print when ctrl+q is sent."""
    from parsec_tui.tui.app import ParsecApp

    app = ParsecApp("handoff", data_dir=Path(tempfile.mkdtemp(prefix="parsec-bench-data-")), lexicon=None)
    async with app.run_test(size=(120, 40)) as pilot:
        screen = app.repair
        await _until(pilot, lambda: screen.phase in ("explain", "done") and screen.session is not None
                     and screen.scorer is not None and not screen.planning)
        if state == "replanning":
            for _ in range(100):  # a re-plan from the last good plan may take 0.1 s: try until caught
                before = screen.session.last
                _send(app, "f5")
                await _soon(lambda: screen.planning or screen.session.last is not before)
                await asyncio.sleep(0.05)  # into the solve
                if screen.planning:
                    break
                await _until(pilot, lambda: not screen.planning)
        print(json.dumps({"sent": time.time(), "planning": screen.planning}), flush=True)
        await pilot.press("ctrl+q")


# ---------------------------------------------------------------------- the bench's process
def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PARSEC_NO_FEASIBILITY"] = "1"  # a one-off background job per scenario: not what is measured
    env["TEXTUAL_ANIMATIONS"] = "none"
    env.setdefault("PARSEC_LOG_DIR", tempfile.mkdtemp(prefix="parsec-bench-log-"))
    env["XDG_DATA_HOME"] = tempfile.mkdtemp(prefix="parsec-bench-xdg-")
    return env


def run_keys(planner: str, keys: int) -> dict:
    out = subprocess.run([sys.executable, "-m", "bench.tui_latency", "--child-keys", planner, "--keys", str(keys)],
                         capture_output=True, text=True, env=_env(), cwd=ROOT, timeout=HANG_S * 2)
    if out.returncode != 0:
        raise RuntimeError(f"key bench child ({planner}) failed: {(out.stderr or out.stdout)[-600:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_quit(state: str) -> tuple[float, bool]:
    proc = subprocess.Popen([sys.executable, "-m", "bench.tui_latency", "--child-quit", state],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env(), cwd=ROOT)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    proc.wait(timeout=HANG_S)
    ended = time.time()
    if proc.returncode != 0 or not line:
        raise RuntimeError(f"quit bench child failed: {proc.stderr.read()[-600:] if proc.stderr else ''}")
    said = json.loads(line)
    return ended - said["sent"], bool(said["planning"])


def _ms(values: list[float]) -> str:
    return f"median {statistics.median(values) * 1000:6.1f} ms (worst {max(values) * 1000:6.1f}, n={len(values)})"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keys", type=int, default=30)
    parser.add_argument("--quits", type=int, default=5)
    parser.add_argument("--planners", default="process,local")
    parser.add_argument("--json", metavar="FILE")
    parser.add_argument("--child-keys", help=argparse.SUPPRESS)
    parser.add_argument("--child-quit", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child_keys:
        print(json.dumps(asyncio.run(measure_keys(args.child_keys, args.keys))))
        return 0
    if args.child_quit:
        from parsec_tui.tui import leave

        asyncio.run(quit_child(args.child_quit))
        leave(0)  # as the parsec-tui command ends once the app has closed
    report: dict = {"load_before": os.getloadavg()[0], "cores": os.cpu_count(), "keys": [], "quit": []}
    print(f"TUI keys during a re-plan and quit; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for planner in [p.strip() for p in args.planners.split(",") if p.strip()]:
        result = run_keys(planner, args.keys)
        values = result["latency_s"]
        met = "met" if values and statistics.median(values) * 1000 <= TARGETS["key_ms"] else "missed"
        where = "its own process" if planner == "process" else "the TUI's process"
        print(f"key -> handled during a re-plan, planner in {where:17}: {_ms(values) if values else 'no key'} "
              f"over {result['replans'] + 1} re-plans  [target {TARGETS['key_ms']:g} ms: {met}]"
              f"{'' if planner == 'process' else ' (for comparison)'}")
        report["keys"].append(result)
    for state in ("idle", "replanning"):
        times, planning = [], []
        for _ in range(args.quits):
            seconds, was_planning = run_quit(state)
            times.append(seconds)
            planning.append(was_planning)
        met = "met" if statistics.median(times) <= TARGETS["quit_s"] else "missed"
        print(f"quit (ctrl+q -> process ended), {state:10}: median {statistics.median(times):5.2f} s "
              f"(worst {max(times):5.2f}, n={len(times)}; planning at ctrl+q: {sum(planning)}/{len(planning)})  "
              f"[target {TARGETS['quit_s']:g} s: {met}]")
        report["quit"].append({"state": state, "seconds": times, "planning": planning})
    report["load_after"] = os.getloadavg()[0]
    print(f"load average after: {report['load_after']:.1f}")
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
