"""Background steps: the session's steps run one at a time, in order, off the UI thread.

A ``RepairSession`` is not thread-safe and its steps must happen in the order the person
asked for them (undo after the plan it cancels, the next answer after the last), so they
go through one FIFO queue on one thread rather than through independent workers. The
thread is a daemon: quitting never waits for a step (loading WordNet cannot be
interrupted; Textual's thread workers run in asyncio's default executor, which joins its
threads at exit). A plan step gets a cancel flag that ``cancel_current`` sets; the planner
polls it.

Errors are caught here, once: a ``ParsecError`` becomes its ``user_message``, anything
else is logged with its traceback and said in one line (``errors.describe``).
"""

from __future__ import annotations

import logging
import queue
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from textual.message import Message

from parsec_tui.errors import ParsecError, describe
from parsec_tui.logs import record

from .messages import StepFailed

log = logging.getLogger(__name__)

Step = Callable[[Callable[[], bool]], Message | Iterable[Message] | None]  # gets `cancelled`, returns messages


@dataclass
class _Job:
    what: str
    step: Step
    cancel: threading.Event = field(default_factory=threading.Event)


class StepRunner:
    """One daemon thread that runs submitted steps in order and posts what they return."""

    def __init__(self, post: Callable[[Message], object], name: str = "parsec-steps") -> None:
        self._post = post
        self._jobs: queue.SimpleQueue[_Job | None] = queue.SimpleQueue()
        self._lock = threading.Lock()
        self._current: _Job | None = None
        self._waiting = 0  # jobs submitted and not finished
        self._closed = False
        self._thread = threading.Thread(target=self._loop, name=name, daemon=True)
        self._thread.start()

    @property
    def busy(self) -> bool:
        """A step is running or waiting."""
        with self._lock:
            return self._waiting > 0

    @property
    def running(self) -> str | None:
        """What the running step is (its ``what``), or None."""
        with self._lock:
            return self._current.what if self._current is not None else None

    def submit(self, what: str, step: Step) -> None:
        with self._lock:
            if self._closed:
                return
            self._waiting += 1
        self._jobs.put(_Job(what, step))

    def cancel_current(self) -> bool:
        """Ask the running step to stop (a plan stops at the planner's next check)."""
        with self._lock:
            job = self._current
        if job is None:
            return False
        job.cancel.set()
        return True

    def close(self) -> None:
        """Take no more steps; the running one is asked to stop and its result is dropped."""
        with self._lock:
            self._closed = True
            job = self._current
        if job is not None:
            job.cancel.set()
        self._jobs.put(None)

    def _loop(self) -> None:
        while True:
            job = self._jobs.get()
            if job is None:
                return
            with self._lock:
                if self._closed:
                    return
                self._current = job
            try:
                out = job.step(job.cancel.is_set)
            except ParsecError as exc:
                record(log, f"TUI step {job.what}", exc, logging.INFO)
                out = StepFailed(job.what, exc.user_message)
            except Exception as exc:  # a bug or a fault: one line for the person, the traceback in the log
                record(log, f"TUI step {job.what}", exc, logging.WARNING)
                out = StepFailed(job.what, describe(exc))
            with self._lock:
                self._current = None
                self._waiting -= 1
                closed = self._closed
            if closed:
                return
            messages = [] if out is None else [out] if isinstance(out, Message) else list(out)
            for message in messages:
                self._post(message)
