"""Words a person taught, kept per user and domain (``"the tupperware"`` -> bowl).

A ``UserLexicon`` implements ``core.state.Lexicon``: the session layer makes one for the
person at the keyboard (the TUI, ``ask``) and passes it to each ``Dialogue``; eval and
tests pass none, so they never read or write anyone's words. Stored as JSON under the
user data dir (``lexicon/<user>--<domain>.json``), written atomically.
"""

from __future__ import annotations

import getpass
import json
import logging
import os
import re
from collections.abc import Sequence
from pathlib import Path

import platformdirs

from parsec_tui.core.domain import Domain
from parsec_tui.logs import record

log = logging.getLogger(__name__)


def default_lexicon_dir() -> Path:
    return Path(platformdirs.user_data_dir("parsec-tui")) / "lexicon"


def current_user() -> str:
    try:
        return getpass.getuser()
    except Exception as exc:  # no login name (a container without a passwd entry)
        record(log, "no user name; the lexicon is the default one", exc)
        return "default"


class UserLexicon:
    """One person's taught words, on disk."""

    def __init__(self, user: str | None = None, directory: str | Path | None = None):
        self.user = user if user is not None else current_user()
        self.directory = Path(directory) if directory is not None else default_lexicon_dir()

    def path(self, domain: Domain) -> Path:
        safe = lambda s: re.sub(r"[^A-Za-z0-9_.-]", "_", s)  # noqa: E731
        return self.directory / f"{safe(self.user)}--{safe(domain.name)}.json"

    def _counts(self, path: Path) -> dict:
        try:
            counts = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return {}
        except (OSError, ValueError) as exc:
            log.warning("lexicon %s unreadable, starting afresh: %s", path, exc)
            return {}
        return counts if isinstance(counts, dict) else {}

    def learned(self, domain: Domain) -> dict[str, dict[str, float]]:
        """word -> {element: weight}; a word taught for several elements splits its weight."""
        learned = {}
        for word, per_element in self._counts(self.path(domain)).items():
            if not isinstance(per_element, dict):
                continue
            total = sum(float(n) for n in per_element.values() if isinstance(n, (int, float)))
            if total <= 0:
                continue
            learned[word] = {e: 0.9 * float(n) / total for e, n in per_element.items()
                             if e in domain.values or e in domain.types}
        return learned

    def teach(self, domain: Domain, words: Sequence[str], elements: Sequence[str]) -> None:
        if not words or not elements:
            return
        path = self.path(domain)
        counts = self._counts(path)
        for word in words:
            entry = counts.setdefault(word, {})
            for element in elements:
                entry[element] = entry.get(element, 0) + 1.0 / len(elements)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(".tmp")
            tmp.write_text(json.dumps(counts, indent=1, sort_keys=True), encoding="utf-8")
            os.replace(tmp, path)
        except OSError as exc:  # failing to remember a word must not break the dialogue
            log.warning("cannot write the lexicon %s: %s", path, exc)
