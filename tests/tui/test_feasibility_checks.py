"""The TUI's background feasibility check (tui/planners.FeasibilityChecks): what it prints
goes to the log, and a stopped or killed check leaves no process behind (by pid)."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

from parsec_tui.scenario import load_scenario
from parsec_tui.tui.planners import FeasibilityChecks

HANG_S = 300.0  # a hang detector only: every wait below waits for a state


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, parent pid, process group) of ``pid``, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text.rsplit(")", 1)[1].split()
    return fields[0], int(fields[1]), int(fields[2])


def _alive(pid: int) -> bool:
    stat = _stat(pid)
    return stat is not None and stat[0] not in ("Z", "X")


def _children(pid: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            stat = _stat(int(entry))
            if stat is not None and stat[1] == pid and stat[0] not in ("Z", "X"):
                out.append(int(entry))
    return out


def _wait_for(condition, what: str) -> None:
    started = time.monotonic()
    while not condition():
        assert time.monotonic() - started < HANG_S, f"hang: {what}"
        time.sleep(0.05)


@pytest.fixture
def check_env(tmp_path, monkeypatch):
    if not Path("/proc/self/stat").exists():
        pytest.skip("reads processes from /proc")
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("PARSEC_LOG_DIR", str(tmp_path / "log"))
    for name in ("PARSEC_NO_FEASIBILITY", "PARSEC_NO_SCREEN"):
        monkeypatch.delenv(name, raising=False)
    return tmp_path


def _started_with_workers(checks: FeasibilityChecks) -> tuple[int, list[int]]:
    assert checks.start(load_scenario("pouring"), cached=False)
    (pid,) = checks.pids
    _wait_for(lambda: len(_children(pid)) >= 2 or not _alive(pid), "the check's workers start")
    workers = _children(pid)
    assert len(workers) >= 2, "the check ended before its workers were seen"
    return pid, workers


def test_a_stopped_check_leaves_no_process_behind(check_env):
    checks = FeasibilityChecks()
    pid, workers = _started_with_workers(checks)
    checks.stop()
    assert not checks.running() and checks.pids == []
    _wait_for(lambda: not any(_alive(p) for p in [pid, *workers]), "the check and its workers end")


def test_a_killed_check_takes_its_workers_with_it(check_env):
    checks = FeasibilityChecks()
    pid, workers = _started_with_workers(checks)
    os.kill(pid, signal.SIGKILL)  # not stopped: killed from outside
    _wait_for(lambda: not any(_alive(p) for p in workers), "the workers end with their check")
    checks.stop()


def test_what_the_check_prints_goes_to_the_log(check_env):
    checks = FeasibilityChecks()
    assert checks.start(SimpleNamespace(path=check_env / "no-such-scenario.yaml"), cached=False)
    (pid,) = checks.pids
    _wait_for(lambda: not checks.running(), "the check ends (there is no such scenario)")
    log = (check_env / "log" / "parsec-tui.log").read_text(encoding="utf-8")
    assert "parsec-tui:" in log and "no-such-scenario" in log
    checks.stop()
