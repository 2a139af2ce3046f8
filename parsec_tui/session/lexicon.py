"""Words a person taught, kept per user and domain (``"the tupperware"`` -> bowl).

A ``UserLexicon`` implements ``core.state.Lexicon``: the session layer makes one for the
person at the keyboard (the TUI, ``ask``) and passes it to each ``Dialogue``; eval and
tests pass none, so they never read or write anyone's words. Stored as JSON under the
user data dir (``lexicon/<user>--<domain>.json``), written atomically:

    {"version": 2, "domain": {word: {value: count}},
     "scenarios": {scenario name: {word: {value: count}}}}

A word that names a thing of one scene ("Jamie" for the child) is kept under its
scenario; the others under the domain. The rules hold on every read and write, whatever
the file says: a stop word, a word the domain already uses for something, a value the
domain does not have, or a count that is not a finite positive number is never used nor
written back. A damaged file never stops a dialogue: it is read as far as it is sound,
said once, and a finished dialogue's words are written to a fresh file beside it.
"""

from __future__ import annotations

import getpass
import json
import logging
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path

import platformdirs

from parsec_tui.core.domain import Domain
from parsec_tui.core.text import STOP_WORDS
from parsec_tui.logs import record

log = logging.getLogger(__name__)

LEXICON_VERSION = 2
WORD = re.compile(r"[a-z][a-z'-]{2,39}")
WEIGHT = 0.9  # a taught word is a strong mention, never as sure as a word of the domain


def default_lexicon_dir() -> Path:
    return Path(platformdirs.user_data_dir("parsec-tui")) / "lexicon"


def current_user() -> str:
    try:
        return getpass.getuser()
    except Exception as exc:  # no login name (a container without a passwd entry)
        record(log, "no user name; the lexicon is the default one", exc)
        return "default"


def _safe(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]", "_", text)


def allowed(domain: Domain, word: str, element: str) -> bool:
    """May the lexicon hold ``word`` -> ``element``? (The rules of this module.)"""
    from parsec_tui.core.methods.eig import domain_words

    return (isinstance(word, str) and bool(WORD.fullmatch(word)) and word not in STOP_WORDS
            and word not in domain_words(domain)
            and isinstance(element, str) and (element in domain.values or element in domain.types))


def _count(value) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    value = float(value)
    return value if math.isfinite(value) and value > 0 else None


class UserLexicon:
    """One person's taught words, on disk; ``scenario``: the scene words are kept for."""

    def __init__(self, user: str | None = None, directory: str | Path | None = None, scenario: str | None = None):
        self.user = user if user is not None else current_user()
        self.directory = Path(directory) if directory is not None else default_lexicon_dir()
        self.scenario = scenario
        self.notices: list[str] = []  # said once each: a damaged or unwritable file
        self._said: set[str] = set()
        self._broken: dict[Path, int] = {}  # per file: entries the last read ignored

    def _notice(self, message: str) -> None:
        log.warning("%s", message)
        if message not in self._said:
            self._said.add(message)
            self.notices.append(message)

    def path(self, domain: Domain) -> Path:
        return self.directory / f"{_safe(self.user)}--{_safe(domain.name)}.json"

    # --- reading ---------------------------------------------------------------------

    def _read(self, domain: Domain) -> dict:
        """The file as {"domain": {...}, "scenarios": {...}}, only its sound entries."""
        path = self.path(domain)
        try:
            raw = json.loads(path.read_text(encoding="utf-8"))
        except (FileNotFoundError, NotADirectoryError):  # nothing taught yet (or no folder to keep it)
            return {"domain": {}, "scenarios": {}}
        except (OSError, ValueError, UnicodeDecodeError, RecursionError) as exc:
            self._notice(f"the words you taught ({path}) cannot be read ({exc.__class__.__name__}); "
                         "I go on without them")
            return {"domain": {}, "scenarios": {}}
        if isinstance(raw, dict) and raw.get("version") == LEXICON_VERSION:
            domain_part, scenarios = raw.get("domain"), raw.get("scenarios")
        else:  # version 1: a flat {word: {element: count}}
            domain_part, scenarios = raw, {}
        dropped = 0
        out = {"domain": {}, "scenarios": {}}
        clean, n = self._clean(domain, domain_part)
        out["domain"], dropped = clean, dropped + n
        if isinstance(scenarios, dict):
            for name, part in scenarios.items():
                if isinstance(name, str):
                    clean, n = self._clean(domain, part)
                    dropped += n
                    if clean:
                        out["scenarios"][name] = clean
        else:
            dropped += 1
        self._broken[path] = dropped
        if dropped:
            one = dropped == 1
            self._notice(f"{dropped} entr{'y' if one else 'ies'} of {path} broke the lexicon's rules "
                         "(a stop word, a word the domain knows, an unknown value or a bad count) and "
                         f"{'is' if one else 'are'} ignored; the file is written without "
                         f"{'it' if one else 'them'} when you next teach or forget a word")
        return out

    @staticmethod
    def _clean(domain: Domain, part) -> tuple[dict, int]:
        if not isinstance(part, dict):
            return {}, (0 if part is None else 1)
        out, dropped = {}, 0
        for word, per_element in part.items():
            if not isinstance(per_element, dict):
                dropped += 1
                continue
            kept = {}
            for element, value in per_element.items():
                n = _count(value)
                if n is None or not allowed(domain, word, element):
                    dropped += 1
                    continue
                kept[element] = n
            if kept:
                out[word] = kept
        return out, dropped

    def entries(self, domain: Domain) -> list[tuple[str, str, str, float]]:
        """(scope, word, value, count): scope is "domain" or "scenario NAME"."""
        data = self._read(domain)
        rows = [("domain", w, e, n) for w, per in data["domain"].items() for e, n in per.items()]
        for name, part in data["scenarios"].items():
            rows += [(f"scenario {name}", w, e, n) for w, per in part.items() for e, n in per.items()]
        return sorted(rows)

    def learned(self, domain: Domain) -> dict[str, dict[str, float]]:
        """word -> {element: weight}; a word taught for several elements splits its weight.
        Words of this lexicon's scenario join the domain's."""
        data = self._read(domain)
        merged: dict[str, dict[str, float]] = {}
        parts = [data["domain"]] + ([data["scenarios"].get(self.scenario, {})] if self.scenario else [])
        for part in parts:
            for word, per in part.items():
                entry = merged.setdefault(word, {})
                for element, n in per.items():
                    entry[element] = entry.get(element, 0.0) + n
        out = {}
        for word, per in merged.items():
            total = sum(per.values())
            out[word] = {e: WEIGHT * n / total for e, n in per.items()}
        return out

    # --- writing ---------------------------------------------------------------------

    def teach(self, domain: Domain, words: Sequence[str], elements: Sequence[str], *,
              scene_specific: bool = False) -> None:
        pairs = [(w, e) for w in words for e in elements if allowed(domain, w, e)]
        if not pairs:
            return
        data = self._read(domain)
        if scene_specific and self.scenario:
            part = data["scenarios"].setdefault(self.scenario, {})
        else:
            part = data["domain"]
        for word, element in pairs:
            entry = part.setdefault(word, {})
            entry[element] = entry.get(element, 0.0) + 1.0 / len(elements)
        self._write(domain, data)

    def forget(self, domain: Domain, word: str | None = None, scenario: str | None = None) -> int:
        """Forget ``word`` (every scope), or everything (``word`` None); ``scenario``: only
        that scenario's words. Returns how many entries went."""
        data = self._read(domain)
        gone = 0
        parts = [data["scenarios"].get(scenario, {})] if scenario else [data["domain"], *data["scenarios"].values()]
        for part in parts:
            for w in [w for w in part if word is None or w == word]:
                gone += len(part.pop(w))
        data["scenarios"] = {k: v for k, v in data["scenarios"].items() if v}
        if gone or self._broken.get(self.path(domain)):  # the entries the rules ignore go too
            self._write(domain, data)
        return gone

    def _write(self, domain: Domain, data: dict) -> None:
        path = self.path(domain)
        tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp.write_text(json.dumps({"version": LEXICON_VERSION, **data}, indent=1, sort_keys=True),
                           encoding="utf-8")
            os.replace(tmp, path)
        except OSError as exc:  # failing to remember a word must not break the dialogue
            self._notice(f"cannot save the words you taught in {path} ({exc.strerror or exc}); "
                         "they are not kept")
            try:
                tmp.unlink(missing_ok=True)
            except OSError:
                pass
