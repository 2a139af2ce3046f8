"""Scripts: what a person said in a repair session, replayable by ``parsec-tui run --script FILE``.

A script is plain text, one turn per line (the TUI's "save session" writes the same format):

    # a comment; blank lines are ignored
    method: eig                                            <- optional, before the first explain:
                                                              (the query method the answers were given to)
    screen: on                                             <- optional, before the first explain: did the
                                                              first dialogue use the feasibility screen
    explain: You spilled the tea, keep the cup upright     <- starts a repair iteration
    answer: yes                                            <- answers the next question
    answer: no
    answer: 20 degrees                                     <- a value for a follow-up question
    mode: cost                                             <- optional: add this iteration's constraint as a cost
    undo                                                   <- drop the constraint added last
    give up                                                <- stop repairing

Answers are read by the core answer parser, so anything the dialogue accepts works
("y", "nope", "not sure", "30 cm", "a foot"). An ``explain:`` or ``answer:`` turn may name
a WAV file instead (``answer: recordings/yes.wav``, relative to the script's folder): it is
transcribed offline (parsec_tui.speech; an answer in the pending question's grammar). An ``explain:`` line whose iteration runs
out of ``answer:`` lines ends that dialogue as "no constraint found". No Drake here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from parsec_tui.yamlio import FileError, read_text_file

KEYWORDS = ("explain", "answer", "mode", "method", "screen")
MODES = ("bound", "cost")


@dataclass
class ScriptLine:
    line: int
    text: str


@dataclass
class ScriptIteration:
    """One explanation and the answers that follow it."""

    explanation: ScriptLine
    answers: list[ScriptLine] = field(default_factory=list)
    mode: str = "bound"
    undo_before: int = 0  # how many constraints to drop before this iteration


@dataclass
class Script:
    path: Path
    iterations: list[ScriptIteration]
    gives_up: bool = False
    trailing_undo: int = 0
    method: str | None = None  # the query method the session's answers were given to
    screen: bool | None = None  # whether the first dialogue used the feasibility screen


def parse_script(text: str, path: str | Path = "<script>") -> Script:
    iterations: list[ScriptIteration] = []
    pending_undo = 0
    gives_up = False
    method = None
    screen = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if gives_up:
            raise FileError(path, "nothing may follow 'give up'", number)
        lowered = line.lower()
        if lowered in ("give up", "giveup", "stop", "quit"):
            gives_up = True
            continue
        if lowered == "undo":
            pending_undo += 1
            continue
        keyword, sep, rest = line.partition(":")
        keyword = keyword.strip().lower()
        rest = rest.strip()
        if not sep or keyword not in KEYWORDS:
            raise FileError(path, f"expected 'explain: ...', 'answer: ...', 'mode: bound|cost', 'method: ...', 'screen: on|off', 'undo' or "
                                  f"'give up', got '{line[:40]}'", number)
        if not rest:
            raise FileError(path, f"'{keyword}:' needs some text after it", number)
        if keyword == "method":
            if iterations:
                raise FileError(path, "'method:' must come before the first 'explain:' line", number)
            method = rest
            continue
        if keyword == "screen":
            if iterations:
                raise FileError(path, "'screen:' must come before the first 'explain:' line", number)
            if rest.lower() not in ("on", "off"):
                raise FileError(path, f"screen must be 'on' or 'off', not '{rest}'", number)
            screen = rest.lower() == "on"
            continue
        if keyword == "explain":
            iterations.append(ScriptIteration(ScriptLine(number, rest), undo_before=pending_undo))
            pending_undo = 0
            continue
        if not iterations:
            raise FileError(path, f"'{keyword}:' before any 'explain:' line", number)
        if keyword == "answer":
            iterations[-1].answers.append(ScriptLine(number, rest))
        else:
            if rest.lower() not in MODES:
                raise FileError(path, f"mode must be 'bound' or 'cost', not '{rest}'", number)
            iterations[-1].mode = rest.lower()
    if not iterations:
        raise FileError(path, "the script has no 'explain:' line, so there is nothing to repair with")
    return Script(Path(path), iterations, gives_up, pending_undo, method, screen)


def load_script(path: str | Path) -> Script:
    return parse_script(read_text_file(path, "a script file"), Path(path))
