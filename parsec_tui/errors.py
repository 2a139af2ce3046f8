"""The product's errors: every failure a person can act on is a ``ParsecError``.

``user_message`` is one line fit to show as it is (no traceback); ``exit_code`` is what
the CLI returns for it (2: a file, argument or answer it could not use; 3: WordNet is
missing). The CLI catches ``ParsecError`` once, and the TUI shows ``user_message``.
Nothing matches errors by class name.

This module imports nothing of the project, so every layer (core included) may raise
these.
"""

from __future__ import annotations

from pathlib import Path


class ParsecError(Exception):
    """A problem the person can act on; ``user_message`` says what and, where it helps, what to do."""

    exit_code = 2

    @property
    def user_message(self) -> str:
        return str(self).strip() or type(self).__name__


class FileError(ParsecError, ValueError):
    """A human-readable problem in a scenario, domain, script or corpus file."""

    def __init__(self, path: str | Path, message: str, line: int | None = None, field: str | None = None):
        self.path = str(path)
        self.line = line
        self.field = field
        where = self.path
        if line is not None:
            where += f", line {line}"
        if field:
            where += f", field '{field}'"
        super().__init__(f"{where}: {message}")


class NotAScenarioError(FileError):
    """A domain file given where a scenario was expected (``eval dir/*.yaml`` with the
    scenarios' own domain beside them): eval passes over it, saying so."""


class AnswerError(ParsecError, ValueError):
    """The answer could not be read; the message is fit to show to the user."""


class ExplanationError(AnswerError):
    """An explanation the dialogue cannot start from (too long); the message says why."""


class WordNetMissing(ParsecError, RuntimeError):
    """WordNet is neither on NLTK's path nor buildable from Debian's copy."""

    exit_code = 3


class PlanningFault(ParsecError):
    """A planning problem the user can act on (message in plain words)."""


class PlannerUnavailable(PlanningFault):
    """The planner cannot start here (no pydrake)."""


class EncodingError(ParsecError, ValueError):
    """A constraint that cannot be turned into an optimisation term (message for the user)."""


class SpeechError(ParsecError):
    """Speech input cannot be used as asked; the message says why and what to do."""


def describe(exc: BaseException) -> str:
    """One line for the person about any exception: a ParsecError's own message, else
    the text with its type (an unexpected fault, worth reporting)."""
    if isinstance(exc, ParsecError):
        return exc.user_message
    if isinstance(exc, MemoryError):
        return "out of memory"
    text = str(exc).strip() or type(exc).__name__
    return f"{text} ({type(exc).__name__})"
