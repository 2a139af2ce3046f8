"""The session transcript: one JSON object a line, appended and flushed as the session goes.

Written to ``<user data dir>/sessions/`` so a crash loses nothing.  Every record has
``t`` (ISO time), ``event`` and event fields; ``to_script`` turns the records a person
typed (explanations, answers, values) back into the ``run --script`` format.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Iterable


def default_data_dir() -> Path:
    from platformdirs import user_data_dir

    return Path(user_data_dir("parsec-tui"))


@dataclass
class Transcript:
    """Appends records to ``path``; keeps them in memory too (tests and export read them)."""

    path: Path | None
    records: list[dict[str, Any]] = field(default_factory=list)
    error: str | None = None  # why the file could not be written (the session goes on in memory)

    @classmethod
    def start(cls, data_dir: Path | None, scenario_name: str) -> "Transcript":
        if data_dir is None:
            return cls(path=None)
        stamp = datetime.now().strftime("%Y%m%d-%H%M%S-%f")
        path = Path(data_dir) / "sessions" / f"{stamp}-{scenario_name}.jsonl"
        transcript = cls(path=path)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.touch()
        except OSError as exc:
            transcript.path = None
            transcript.error = f"cannot write the transcript to {path}: {exc.strerror or exc}"
        return transcript

    def write(self, event: str, **fields: Any) -> dict[str, Any]:
        record = {"t": datetime.now(timezone.utc).isoformat(timespec="milliseconds"), "event": event}
        record.update({k: v for k, v in fields.items() if v is not None})
        self.records.append(record)
        if self.path is not None:
            try:
                with self.path.open("a", encoding="utf-8") as handle:
                    handle.write(json.dumps(record, ensure_ascii=False, default=str) + "\n")
            except OSError as exc:
                self.error = f"cannot write the transcript to {self.path}: {exc.strerror or exc}"
                self.path = None
        return record

    def events(self, *names: str) -> list[dict[str, Any]]:
        return [r for r in self.records if r["event"] in names]


def read_transcript(path: Path) -> list[dict[str, Any]]:
    records = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if line:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue  # a line cut short by a crash: keep everything before and after it
    return records


def script_lines(records: Iterable[dict[str, Any]]) -> list[str]:
    """What the person said, in order, as ``run --script`` lines (format: parsec_tui/script.py).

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
        elif event == "screen":
            explains = [i for i, x in enumerate(lines) if x.startswith("explain:")]
            if len(explains) == 1 and not any(x.startswith("screen:") for x in lines):
                lines.insert(explains[0], f"screen: {'on' if record.get('used') else 'off'}")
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
