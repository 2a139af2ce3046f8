"""What every subcommand shares: the one error prefix, plain-text help, output checks,
and the one wording of an unknown method."""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

PREFIX = "parsec-tui:"


def fail(message: str, code: int = 2) -> int:
    """Say ``message`` on one line with the one prefix; returns the exit code (2: bad input)."""
    print(f"{PREFIX} {message}", file=sys.stderr)
    return code


def note(message: str) -> None:
    print(f"{PREFIX} note: {message}", file=sys.stderr)


def plain(text: str) -> str:
    """A docstring line as plain text for --help (no reST ``literal`` markup)."""
    return re.sub(r"``([^`]*)``", r"\1", text).strip()


def description(doc: str | None) -> str:
    """A module docstring's first paragraph, plain, for a subcommand's --help."""
    first = (doc or "").strip().split("\n\n")[0]
    return plain(" ".join(line.strip() for line in first.splitlines()))


def method_problem(name: str, source: str = "") -> str | None:
    """None when ``name`` is a query method, else the one message for an unknown one."""
    from parsec_tui.core.methods import METHODS, unknown_method_message

    if name in METHODS:
        return None
    return unknown_method_message(name) + (f" {source}" if source else "")


def output_problem(path: str, directory: bool = False, force: bool = False) -> str | None:
    """Why an output file (or, with ``directory``, folder) cannot be written at ``path``, or None.

    Missing parent folders are created, so a subcommand can say so before its long work. An
    existing file is never replaced silently (``force`` allows it); a report folder is reused.
    """
    target = Path(path)
    if target.exists() and target.is_dir() != directory:
        return "it is a directory" if target.is_dir() else "it is a file, not a folder"
    if not directory and target.exists() and not force:
        return "a file of that name already exists (add --force to replace it)"
    folder = target if directory else target.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return exc.strerror or str(exc)
    if not os.access(folder, os.W_OK) or not directory and target.exists() and not os.access(target, os.W_OK):
        return "permission denied"
    return None
