"""Logging: one file in the user log dir, never the terminal.

``setup(level)`` (the CLI calls it; level from ``--log-level`` or ``$PARSEC_LOG``, default
info) sends the ``parsec_tui`` loggers to ``<user log dir>/parsec-tui.log`` (or
``$PARSEC_LOG_DIR``). Nothing goes
to stdout or stderr: they belong to the one-line errors, the JSON records and the
terminal the TUI draws on. Without ``setup`` (tests, use as a library) records go nowhere.

``record(log, what, exc)`` is how a broad ``except`` says what it caught: one line at
``level`` (info by default), the traceback at debug.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

ENV = "PARSEC_LOG"
DIR_ENV = "PARSEC_LOG_DIR"
LEVELS = ("debug", "info", "warning", "error")
DEFAULT_LEVEL = "info"
MAX_BYTES = 5_000_000  # a log this big is moved to parsec-tui.log.1 at the next start

_root = logging.getLogger("parsec_tui")  # parsec_tui/__init__ gives it a NullHandler
_root.propagate = False  # the root logger is the program's, not ours


def log_path(directory: Path | None = None) -> Path:
    """The log file in ``directory`` (default: the user log dir): where ``setup`` logs, and
    where a child process's output is appended."""
    return (directory or log_dir()) / "parsec-tui.log"


def log_dir() -> Path:
    override = os.environ.get(DIR_ENV)
    if override:
        return Path(override)
    import platformdirs  # lazy: only the CLI's start pays for it

    return Path(platformdirs.user_log_dir("parsec-tui"))


def level_from(text: str | None) -> int:
    """``--log-level`` / ``$PARSEC_LOG`` as a logging level (ValueError for an unknown one)."""
    name = (text or os.environ.get(ENV) or DEFAULT_LEVEL).strip().lower()
    if name not in LEVELS:
        raise ValueError(f"log level must be one of {', '.join(LEVELS)}, not {name!r}")
    return getattr(logging, name.upper())


def setup(level: str | None = None, directory: Path | None = None) -> Path | None:
    """Log to the file in ``directory`` (default: the user log dir); returns its path, or
    None when it cannot be written (then nothing is logged, and nothing else changes)."""
    _root.setLevel(level_from(level))
    for handler in list(_root.handlers):
        if isinstance(handler, logging.FileHandler):
            _root.removeHandler(handler)
            handler.close()
    path = log_path(directory)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.exists() and path.stat().st_size > MAX_BYTES:
            os.replace(path, path.with_name(path.name + ".1"))
        handler = logging.FileHandler(path, encoding="utf-8", delay=True)
    except OSError:
        return None
    handler.setFormatter(logging.Formatter("%(asctime)s %(process)d %(levelname)s %(name)s: %(message)s"))
    _root.addHandler(handler)
    return path


def record(log: logging.Logger, what: str, exc: BaseException, level: int = logging.INFO) -> None:
    """A broad ``except`` says what it caught: one line at ``level``, the traceback at debug."""
    log.log(level, "%s: %s: %s", what, type(exc).__name__, exc)
    if log.isEnabledFor(logging.DEBUG):
        log.debug("%s: traceback", what, exc_info=(type(exc), exc, exc.__traceback__))
