"""The session log: one JSON object a line, appended and flushed as the session goes.

Written to ``<user data dir>/sessions/`` so a crash loses nothing. Every record has
``t`` (ISO time), ``event`` and event fields; ``session.script.write_script`` turns the
records a person typed (explanations, answers, values) back into the ``run --script``
format.
"""
from __future__ import annotations

import json
import logging
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)


def default_data_dir() -> Path:
    from platformdirs import user_data_dir

    return Path(user_data_dir("parsec-tui"))


@dataclass
class SessionLog:
    """Appends records to ``path``; keeps them in memory too (tests and export read them)."""

    path: Path | None
    records: list[dict[str, Any]] = field(default_factory=list)
    error: str | None = None  # why the file could not be written (the session goes on in memory)

    @classmethod
    def start(cls, data_dir: Path | None, scenario_name: str) -> "SessionLog":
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
            transcript.error = f"cannot write the session log to {path}: {exc.strerror or exc}"
            log.warning("%s", transcript.error)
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
                self.error = f"cannot write the session log to {self.path}: {exc.strerror or exc}"
                log.warning("%s", self.error)
                self.path = None
        return record

    def events(self, *names: str) -> list[dict[str, Any]]:
        return [r for r in self.records if r["event"] in names]


def read_log(path: Path) -> list[dict[str, Any]]:
    records = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if line:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                log.debug("skipped a cut-short line in %s", path)
                continue  # a line cut short by a crash: keep everything before and after it
    return records
