"""Scripts: what a person said in a repair session, replayable by ``parsec-tui run --script FILE``.

This module reads the format and writes it (the TUI's "save session"), and replays it
(``ScriptResponder``). A script is plain text, one turn per line:

    # a comment; blank lines are ignored
    method: eig                                            <- optional, before the first explain:
                                                              (the query method the answers were given to)
    feasibility: on                                        <- optional, before the first explain: did the
                                                              first dialogue use the feasibility check
                                                              (``screen:`` is the older spelling)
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
from typing import Any, Iterable

from parsec_tui.core.answers import parse_answer
from parsec_tui.core.domain import MODES
from parsec_tui.core.turns import Answer, Question
from parsec_tui.errors import AnswerError, FileError, SpeechError
from parsec_tui.yamlio import read_text_file

KEYWORDS = ("explain", "answer", "mode", "method", "feasibility", "screen")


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
    feasibility: bool | None = None  # whether the first dialogue used the feasibility check


def parse_script(text: str, path: str | Path = "<script>") -> Script:
    iterations: list[ScriptIteration] = []
    pending_undo = 0
    gives_up = False
    method = None
    feasibility = None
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
            raise FileError(path, f"expected 'explain: ...', 'answer: ...', 'mode: bound|cost', 'method: ...', 'feasibility: on|off', 'undo' or "
                                  f"'give up', got '{line[:40]}'", number)
        if not rest:
            raise FileError(path, f"'{keyword}:' needs some text after it", number)
        if keyword == "method":
            if iterations:
                raise FileError(path, "'method:' must come before the first 'explain:' line", number)
            method = rest
            continue
        if keyword in ("feasibility", "screen"):
            if iterations:
                raise FileError(path, f"'{keyword}:' must come before the first 'explain:' line", number)
            if rest.lower() not in ("on", "off"):
                raise FileError(path, f"{keyword} must be 'on' or 'off', not '{rest}'", number)
            feasibility = rest.lower() == "on"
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
    return Script(Path(path), iterations, gives_up, pending_undo, method, feasibility)


def load_script(path: str | Path, check_audio: bool = True) -> Script:
    """Read and check a script; with ``check_audio`` every WAV file it names is opened now
    (missing, empty, unreadable or too long: a FileError naming its line), so a bad one
    fails before any planning rather than after the skill has been planned."""
    script = parse_script(read_text_file(path, "a script file"), Path(path))
    if check_audio:
        check_audio_lines(script)
    return script


def audio_lines(script: Script) -> list[ScriptLine]:
    """The ``explain:`` and ``answer:`` lines that name a WAV file."""
    lines = [line for it in script.iterations for line in (it.explanation, *it.answers)]
    return [line for line in lines if line.text.strip().lower().endswith(".wav")]


def check_audio_lines(script: Script) -> None:
    wavs = audio_lines(script)
    if not wavs:
        return
    from parsec_tui.speech.audio import read_wav  # no speech engine: only the file is read

    base = Path(str(script.path)).parent
    for line in wavs:
        path = Path(line.text.strip())
        try:
            read_wav(path if path.is_absolute() else base / path)
        except SpeechError as exc:
            raise FileError(script.path, str(exc), line.line) from None


# ---------------------------------------------------------------------- replay


class ScriptResponder:
    """Replays ``explain:`` / ``answer:`` lines of a script; bad answers name their line."""

    def __init__(self, script: Script, explanation: str | None = None, scenario: Any = None):
        self.script = script
        self.override = explanation  # --explanation replaces the first explain: line
        self.scenario = scenario  # its vocabulary adapts recognition of turns that name a WAV file
        self._answers: list = []
        self._started = 0  # iterations whose explanation was taken
        self._left: list[int] = []  # answer lines a finished dialogue did not need

    def explanation(self, iteration: int, last: Any) -> str | None:
        if iteration >= len(self.script.iterations):
            return None
        item = self.script.iterations[iteration]
        self._left += [a.line for a in self._answers]
        self._answers = list(item.answers)
        self._started = max(self._started, iteration + 1)
        if iteration == 0 and self.override:
            return self.override
        return self._heard(item.explanation, "free")

    def _heard(self, line, mode: str, question: str | None = None) -> str:
        """The line's text, or what is heard in the WAV file it names (relative to the script),
        by the product's default engine, told the pending question as push-to-talk does."""
        if not line.text.strip().lower().endswith(".wav"):
            return line.text
        from parsec_tui.speech import script_turn_text  # speech loads its engines only for a WAV turn

        try:
            return script_turn_text(line.text, Path(str(self.script.path)).parent, self.scenario, mode,
                                    question=question)
        except SpeechError as exc:
            raise FileError(self.script.path, str(exc), line.line) from None

    def answer(self, question: Question) -> Answer | None:
        if not self._answers:
            return None
        self._line = self._answers.pop(0)
        text = self._line.text
        if text.strip().lower().endswith(".wav"):
            from parsec_tui.speech import mode_for  # as above: only for a WAV turn

            heard = self._heard(self._line, mode_for(question), question.text)  # its grammar and prompt
            self._line = type(self._line)(self._line.line, f"{text.strip()} (heard '{heard}')")
            text = heard
        try:
            return parse_answer(text, question)
        except AnswerError as exc:
            raise self.answer_error(question, exc) from None

    def answer_error(self, question: Question, exc: AnswerError) -> FileError:
        """The dialogue refused the last answer: blame its script line."""
        return FileError(self.script.path, f"'{self._line.text}' does not answer \"{question.text}\": {exc}",
                         self._line.line)

    def unused_lines(self) -> list[int]:
        """Script lines the session never used: answers after a dialogue had ended, and the
        explain:/answer: lines of iterations it never reached (repaired earlier, or out of turns)."""
        lines = self._left + [a.line for a in self._answers]
        for item in self.script.iterations[self._started:]:
            lines += [item.explanation.line] + [a.line for a in item.answers]
        return sorted(lines)

    def mode(self, iteration: int) -> str:
        return self.script.iterations[iteration].mode

    def undo(self, iteration: int) -> int:
        return self.script.iterations[iteration].undo_before

    def trailing_undo(self) -> int:
        """``undo`` lines after the last explanation: constraints taken back at the end
        (only when the session got that far)."""
        return self.script.trailing_undo if self._started >= len(self.script.iterations) else 0


# ---------------------------------------------------------------------- writing


def write_script(records: Iterable[dict[str, Any]], scenario_path: Path | str) -> str:
    """A session log as a replayable script, with a header that says how to replay it."""
    header = [f"# parsec-tui session on {scenario_path}",
              f"# replay: parsec-tui run {scenario_path} --script THIS_FILE"]
    return "\n".join([*header, *script_lines(records)]) + "\n"


def script_lines(records: Iterable[dict[str, Any]]) -> list[str]:
    """What the person said, in order, as ``run --script`` lines (this module's format), from
    the session log's records (``session.log``).

    Only accepted answers are written (a refused answer was asked again). A bound/cost
    switch of the constraint found last becomes ``mode:``; other edits the format cannot
    replay (removing an older constraint) are kept as comments.
    """
    lines: list[str] = []
    added: list[str] = []  # constraint keys in the order they were added
    for record in records:
        event = record["event"]
        if event == "scenario":
            lines.append(f"# scenario: {record.get('name', '')} ({record.get('path', '')})")
            if record.get("method") and not any(x.startswith("explain:") for x in lines):
                lines.append(f"method: {record['method']}")
        elif event == "explanation":
            lines.append(f"explain: {_one_line(record['text'])}")
        elif event in ("feasibility", "screen"):
            explains = [i for i, x in enumerate(lines) if x.startswith("explain:")]
            if len(explains) == 1 and not any(x.startswith("feasibility:") for x in lines):
                lines.insert(explains[0], f"feasibility: {'on' if record.get('used') else 'off'}")
        elif event == "answer":
            lines.append(f"answer: {_one_line(record['text'])}")
        elif event == "constraint":
            added.append(record.get("constraint", ""))
        elif event == "undo":
            lines.append("undo")
            if added:
                added.pop()
        elif event == "mode":
            if added and record.get("constraint") == added[-1]:
                lines.append(f"mode: {record.get('mode', 'bound')}")
            else:
                lines.append(f"# set {record.get('constraint', '')} to {record.get('mode', '')}")
        elif event == "dropped":  # taken back by the session itself: a replay does the same
            for key in record.get("constraints", []):
                if key in added:
                    added.remove(key)
        elif event == "remove_constraint":
            key = record.get("constraint", "")
            if added and key == added[-1]:
                lines.append("undo")
                added.pop()
            else:
                lines.append(f"# removed: {key}")
                if key in added:
                    added.remove(key)
    return lines


def _one_line(text: str) -> str:
    return " ".join(str(text).split())
