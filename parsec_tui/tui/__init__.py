"""The Textual TUI. ``run_tui`` is what the CLI calls; textual is imported only then."""
from __future__ import annotations

import sys
from pathlib import Path
from typing import NoReturn


def run_tui(scenario_path: str | Path = "handoff", method: str | None = None,
            seed: int = 0) -> int:
    """Open the TUI on a scenario (a path, or a name from scenarios/); returns the exit code."""
    from parsec_tui.core.methods import DEFAULT_METHOD, get_method

    method = method or DEFAULT_METHOD
    get_method(method)  # an unknown one raises UnknownMethod, which the CLI says in the one wording
    from parsec_tui.session.lexicon import UserLexicon

    from .app import ParsecApp
    from .hangup import watch_terminal

    # remember this user's confirmed new words ("the tupperware" -> bowl)
    # (words that name a thing of one scene are kept for the scenario the app opened with)
    app = ParsecApp(scenario_path, method=method, seed=seed,
                    lexicon=UserLexicon(scenario=Path(str(scenario_path)).stem if scenario_path else None))
    # a terminal that goes away ends the app and its checks (never a process left spinning)
    watch = watch_terminal(_terminal_fd(), lambda: _hung_up(app))
    result = app.run()
    if watch is not None:
        watch.close()
    # The background steps run in daemon threads and the planner in its own process (stopped
    # on quit): nothing keeps the interpreter up.
    return int(app.return_code or result or 0)  # 1 after an internal error


def _terminal_fd() -> int:
    """The descriptor Textual draws on (-1, not a terminal, when there is none)."""
    try:
        return sys.__stdout__.fileno() if sys.__stdout__ is not None else -1
    except (OSError, ValueError):
        return -1


def _hung_up(app) -> NoReturn:
    """The terminal is gone: stop the feasibility check's workers (their own process
    groups) and end at once. The app's loop may be stuck writing to the dead terminal, so
    nothing is asked of it; the session log is on disk already."""
    import logging

    logging.getLogger(__name__).warning("the terminal went away: parsec-tui ends")
    try:
        app.checks.stop()
    finally:
        leave(128 + 1)  # as a SIGHUP would


def leave(code: int) -> NoReturn:
    """End the process at once once the TUI has closed. The session log, the person's
    words and the log file are written as they go and the planner process is stopped at
    quit, so the interpreter's own teardown (freeing WordNet's index and the rest: 2-5 s on
    a busy machine, measured by bench.tui_latency) would only be a wait for the person."""
    import logging
    import multiprocessing
    import os
    import sys

    for child in multiprocessing.active_children():  # stopped at quit already; not after a crash
        child.kill()
    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(code)
