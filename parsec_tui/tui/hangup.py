"""Ending the app when its terminal goes away (the tmux server killed, an ssh link dropped).

A closed terminal normally sends SIGHUP to the session leader's process group, and that
ends the app. Under ``make run`` make leads the session and takes the hang-up, so the app
is never told: Textual's output thread dies on the first EIO, its input thread spins on the
end-of-file reads of the dead terminal, and the process stayed at ~95 % CPU for good
(session 13). So the app both handles SIGHUP and looks at its terminal every second."""
from __future__ import annotations

import os
import signal
import threading
from typing import Callable

POLL_S = 1.0  # how often the terminal is looked at; a hung-up one is found within this


def terminal_gone(fd: int) -> bool:
    """The terminal behind ``fd`` was hung up or closed: it is no longer a terminal (its
    termios calls fail with EIO)."""
    return not os.isatty(fd)


class TerminalWatch:
    """Calls ``on_gone`` once when the terminal behind ``fd`` goes away: from a daemon
    thread that looks every ``poll_s``, or from the SIGHUP handler (installed when made in
    the main thread). ``close`` ends the watch and puts the old SIGHUP handler back."""

    def __init__(self, fd: int, on_gone: Callable[[], object], *, poll_s: float = POLL_S) -> None:
        self.fd, self.on_gone, self.poll_s = fd, on_gone, poll_s
        self._stop = threading.Event()
        self._once = threading.Lock()
        self._old_handler = None
        if threading.current_thread() is threading.main_thread():
            self._old_handler = signal.signal(signal.SIGHUP, self._hang_up)
        threading.Thread(target=self._watch, name="parsec-terminal-watch", daemon=True).start()

    def close(self) -> None:
        self._stop.set()
        if self._old_handler is not None:
            signal.signal(signal.SIGHUP, self._old_handler)
            self._old_handler = None

    def _gone(self) -> None:
        if not self._stop.is_set() and self._once.acquire(blocking=False):
            self.on_gone()

    def _hang_up(self, signum: int, frame: object) -> None:
        self._gone()

    def _watch(self) -> None:
        while not self._stop.wait(self.poll_s):
            if terminal_gone(self.fd):
                self._gone()
                return


def watch_terminal(fd: int, on_gone: Callable[[], object], *, poll_s: float = POLL_S) -> TerminalWatch | None:
    """A ``TerminalWatch`` of ``fd``; None, and nothing watched, when ``fd`` is not a
    terminal to begin with (a pipe, a test)."""
    return TerminalWatch(fd, on_gone, poll_s=poll_s) if os.isatty(fd) else None
