"""Where feasibility checks are kept: one JSON file per scenario under the user cache dir
(``$PARSEC_CACHE_DIR/feasibility`` when set), keyed by everything that decides the check.

The key is built from data and declared versions, never from source code: the scenario,
domain and model files, drake's version, this package's version, ``FEASIBILITY_VERSION``
(bump it when what a check computes changes), ``planner.PLANNER_VERSION`` (bump it when a
change moves what a plan computes), ``core.grounding.VIOLATION_MODEL_VERSION`` and the
shared tables (``THRESHOLD_RANGE``, ``FAMILY_BOUND``, the mild-limit step). A check of an
older key is deleted once it is a week old (another checkout may still use it).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import re
import time
from dataclasses import asdict, dataclass
from importlib import metadata
from pathlib import Path

from parsec_tui.core.disk_cache import Notices
from parsec_tui.core.grounding import FAMILY_BOUND, THRESHOLD_RANGE, VIOLATION_MODEL_VERSION
from parsec_tui.resources import models_dir

log = logging.getLogger(__name__)

FEASIBILITY_VERSION = 5  # bump when what a check computes changes (5: violations the failed plan shares and sparse samples are not held against a candidate)
MILD = 0.1  # the mildest limit checked: 10% better than the failed plan measured (used by feasibility)
STALE_AFTER_S = 7 * 24 * 3600  # an older check of the same scenario is deleted after a week


@dataclass
class Verdict:
    """One candidate's verdict: could the robot do its skill with it (and what changed)?"""

    key: str  # the candidate's key (without a value)
    feasible: bool
    planned: str  # the constraint actually planned (with the limit used, if any)
    measured_before: float | None
    measured_after: float | None
    seconds: float
    limit: float | None = None  # the value planned with (None: the constraint has none)
    worst: str = "max"  # "max": the limit is an upper bound (tilt, speed); "min": a lower one

    def holds_for(self, value: float | None) -> bool | None:
        """Is a constraint with limit ``value`` feasible, as far as this check tells? A
        stricter limit than one found infeasible is infeasible too, a milder one than one
        found feasible is feasible; the other cases were not planned (None)."""
        if value is None or self.limit is None or math.isclose(value, self.limit, rel_tol=1e-6):
            return self.feasible
        milder = value > self.limit if self.worst == "max" else value < self.limit
        if self.feasible:
            return True if milder else None
        return None if milder else False


def _files_for(scenario) -> list[Path]:
    files = [Path(scenario.path)]
    domain_field = scenario.doc.data.get("domain") if hasattr(scenario.doc, "data") else None
    if isinstance(domain_field, str):  # else the domain is inline, inside the scenario file
        from parsec_tui.core.domain import domain_files

        files += domain_files(Path(scenario.path).parent / domain_field)  # and the domains it extends
    models = models_dir()
    if models.is_dir():
        files += sorted(p for p in models.rglob("*") if p.is_file())
    return files


def _package_version() -> str:
    try:
        return metadata.version("parsec-tui")
    except metadata.PackageNotFoundError:  # run from a checkout that is not installed
        return "unknown"


def _drake_version() -> str:
    """The installed drake's version, from its package metadata: pydrake has no
    ``__version__`` (the key said "drake ?" for every version), and importing it to ask
    costs 0.4 s in a process that never plans (the TUI's, reading the caches)."""
    try:
        return metadata.version("drake")
    except metadata.PackageNotFoundError:  # a drake built from source, or none
        return "unknown"


def cache_key(scenario) -> str:
    from parsec_tui.planning.versions import PLANNER_VERSION

    versions = (f"feasibility v{FEASIBILITY_VERSION} planner v{PLANNER_VERSION} "
                f"violation model v{VIOLATION_MODEL_VERSION} parsec-tui {_package_version()} "
                f"drake {_drake_version()}")
    h = hashlib.sha256(versions.encode())
    h.update(repr((MILD, THRESHOLD_RANGE, FAMILY_BOUND)).encode())
    for path in _files_for(scenario):
        h.update(str(path.name).encode())
        try:
            h.update(path.read_bytes())
        except OSError as exc:
            log.debug("feasibility cache key: %s unreadable (%s)", path, exc)
    return h.hexdigest()[:20]


def cache_dir() -> Path:
    override = os.environ.get("PARSEC_CACHE_DIR")
    if override:
        return Path(override) / "feasibility"
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("parsec-tui")) / "feasibility"


def cache_path(scenario, key: str | None = None) -> Path:
    """``key``: the scenario's ``cache_key`` when known (it reads the domain files: ~0.1 s)."""
    return cache_dir() / f"{scenario.name}-{key or cache_key(scenario)}.json"


# What one verdict in a cache file must look like: field -> accepted JSON types.
_VERDICT_FIELDS = {"key": (str,), "feasible": (bool,), "planned": (str,), "measured_before": (float, int, type(None)),
                   "measured_after": (float, int, type(None)), "seconds": (float, int),
                   "limit": (float, int, type(None)), "worst": (str,)}
# a problem the person should hear about once (a bad cache file, an unwritable cache dir);
# drivers print ``take_notices()``; the log has it too
_NOTICES = Notices(log)
notice, take_notices = _NOTICES.notice, _NOTICES.take


def digest(verdicts: dict, complete=True, skipped=()) -> str:
    """A digest of the check's own content, written beside it: an edited or truncated
    file (every verdict flipped, a value changed) no longer matches it."""
    content = {"verdicts": verdicts, "complete": complete, "skipped": sorted(skipped)}
    return hashlib.sha256(json.dumps(content, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _verdicts_from(data) -> dict[str, Verdict]:
    """The verdicts of a cache file's JSON; ValueError naming what is wrong with its shape."""
    if not isinstance(data, dict) or not isinstance(data.get("verdicts"), dict):
        raise ValueError("no 'verdicts' mapping")
    if data.get("version") != FEASIBILITY_VERSION:
        raise ValueError(f"version {data.get('version')!r}, not {FEASIBILITY_VERSION}")
    if data.get("digest") != digest(data["verdicts"], data.get("complete", True), data.get("skipped", [])):
        raise ValueError("its content does not match its digest (edited or damaged)")
    out = {}
    for key, v in data["verdicts"].items():
        if not isinstance(v, dict) or set(v) != set(_VERDICT_FIELDS):
            raise ValueError(f"verdict {key!r} has the wrong fields")
        for name, types in _VERDICT_FIELDS.items():
            value = v[name]
            if not isinstance(value, types) or (isinstance(value, bool) and bool not in types):
                raise ValueError(f"verdict {key!r}: {name} is {value!r}")
            if name in ("limit", "seconds") and isinstance(value, float) and not math.isfinite(value):
                raise ValueError(f"verdict {key!r}: {name} is {value!r}")
        if v["key"] != key or v["worst"] not in ("max", "min"):
            raise ValueError(f"verdict {key!r} is inconsistent")
        out[key] = Verdict(**v)
    return out


def load_check(scenario, key: str | None = None) -> tuple[dict[str, Verdict], bool, frozenset[str]] | None:
    """(verdicts, complete, keys checked without a verdict) of the scenario's cached check,
    partial or complete, or None. A file of the wrong shape, or whose content does not
    match its digest, is ignored (and computed again) with one notice."""
    path = cache_path(scenario, key)
    try:
        data = json.loads(path.read_text())
        table = _verdicts_from(data)
        skipped = data.get("skipped", [])
        if not isinstance(skipped, list) or not all(isinstance(k, str) for k in skipped):
            raise ValueError("'skipped' is not a list of keys")
        complete = data.get("complete", True)
        if not isinstance(complete, bool):
            raise ValueError("'complete' is not true or false")
        return table, complete, frozenset(skipped)
    except FileNotFoundError:
        return None
    except (OSError, ValueError, TypeError, UnicodeDecodeError, RecursionError) as exc:
        notice(f"The feasibility check cached in {path} is unusable ({exc}); I ignore it and check again.",
               once_per=str(path))
        return None


def check_state(scenario, key: str | None = None) -> str | None:
    """What the scenario's cached check is, for a key built on it (``tui.start_cache``):
    "none" (no usable check), the digest of a complete one, or None for a partial one (a
    check being made, or interrupted: what it says still changes)."""
    found = load_check(scenario, key)
    if found is None:
        return "none"
    table, complete, skipped = found
    if not complete:
        return None
    return digest({k: asdict(v) for k, v in table.items()}, True, skipped)


def load_cached(scenario) -> dict[str, Verdict] | None:
    """The scenario's complete cached check, or None (no check, a partial one, or an unusable file)."""
    found = load_check(scenario)
    return found[0] if found is not None and found[1] else None


def focus_path(scenario, key: str | None = None) -> Path:
    return cache_path(scenario, key).with_suffix(".focus.json")


def write_focus(scenario, keys) -> None:
    """Say which candidates a dialogue is looking at, best first: a running check plans
    those next. Best effort: a focus that cannot be written only leaves the order as it was."""
    _write_keys(focus_path(scenario), keys, "focus")


def _write_keys(path: Path, keys, what: str) -> None:
    """A list of keys, replaced whole (a reader never sees half a file); best effort."""
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps([str(k) for k in keys]))
        tmp.replace(path)
    except OSError as exc:
        log.debug("feasibility %s %s not written: %s", what, path, exc)


def read_focus(scenario, key: str | None = None) -> tuple[str, ...]:
    try:
        keys = json.loads(focus_path(scenario, key).read_text())
    except (OSError, ValueError):
        return ()
    return tuple(k for k in keys if isinstance(k, str)) if isinstance(keys, list) else ()


def planning_path(scenario, who: str, key: str | None = None) -> Path:
    """Where ``who`` ("check": the check process, "helper": the TUI's planner process) says
    which candidates it is planning now, so the other plans another (one writer each)."""
    return cache_path(scenario, key).with_suffix(f".{who}-planning.json")


def write_planning(scenario, who: str, keys, key: str | None = None) -> None:
    """Best effort, as the focus: a file that cannot be written only lets both plan one."""
    _write_keys(planning_path(scenario, who, key), keys, "planning")


def read_planning(scenario, who: str, key: str | None = None) -> frozenset[str]:
    try:
        keys = json.loads(planning_path(scenario, who, key).read_text())
    except (OSError, ValueError):
        return frozenset()
    return frozenset(k for k in keys if isinstance(k, str)) if isinstance(keys, list) else frozenset()


def helped_path(scenario, key: str | None = None) -> Path:
    return cache_path(scenario, key).with_suffix(".helped.json")


def save_helped(scenario, table: dict[str, Verdict], key: str | None = None) -> None:
    """The verdicts a planner that is loaded already made for a check being made (the
    TUI's planner process, while the person reads): the check takes them instead of
    planning them. One writer (that process); best effort: a file that cannot be
    written only leaves those candidates to the check."""
    path = helped_path(scenario, key)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")
    verdicts = {k: asdict(v) for k, v in table.items()}
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps({"version": FEASIBILITY_VERSION, "verdicts": verdicts,
                                   "complete": False, "skipped": [], "digest": digest(verdicts, False, ())}))
        tmp.replace(path)
    except OSError as exc:
        log.debug("feasibility helper verdicts %s not written: %s", path, exc)
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)


def load_helped(scenario, key: str | None = None) -> dict[str, Verdict]:
    """The helper's verdicts ({} when there are none, or the file is unusable: the check
    then plans those candidates itself)."""
    path = helped_path(scenario, key)
    try:
        return _verdicts_from(json.loads(path.read_text()))
    except FileNotFoundError:
        return {}
    except (OSError, ValueError, TypeError, UnicodeDecodeError, RecursionError) as exc:
        log.warning("feasibility helper verdicts %s ignored (%s)", path, exc)
        return {}


def save(scenario, table: dict[str, Verdict], complete: bool = True, skipped=(), key: str | None = None
         ) -> Path | None:
    """Write the check to the cache (``complete`` False: a check still running or
    interrupted; ``skipped``: keys checked that have no verdict); None when the cache
    cannot be written (the check is then used from memory this time and computed again
    next time). ``key``: the scenario's ``cache_key`` when known (a running check saves
    twice a second, and the key reads every model file: ~0.07 CPU s each time)."""
    path = cache_path(scenario, key)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")  # one per process: two writers never mix
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        verdicts = {k: asdict(v) for k, v in table.items()}
        tmp.write_text(json.dumps({"version": FEASIBILITY_VERSION, "scenario": str(scenario.path),
                                   "complete": bool(complete), "skipped": sorted(skipped),
                                   "verdicts": verdicts, "digest": digest(verdicts, bool(complete), skipped)}, indent=1))
        tmp.replace(path)  # atomic: a reader never sees half a file
        # checks of this scenario's older files or versions, once they are a week old
        # (another checkout sharing the cache may still use a recent one)
        mine = re.compile(rf"^{re.escape(scenario.name)}-[0-9a-f]{{20}}\.json$")
        for stale in path.parent.iterdir():
            if stale != path and mine.match(stale.name) and time.time() - stale.stat().st_mtime > STALE_AFTER_S:
                stale.unlink(missing_ok=True)
    except OSError as exc:
        notice(f"I cannot write the feasibility cache in {path.parent} ({exc.strerror or exc}); the check is "
               "used from memory and computed again next time (set PARSEC_CACHE_DIR to a writable folder).",
               once_per=f"unwritable {path.parent}")
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        return None
    return path


REFRESH_S = 0.5  # a running check's file is read again at most this often


class RunningCheck:
    """A feasibility check another process is still making: its partial table, read from
    the cache as it grows, and the focus it plans next."""

    def __init__(self, scenario):
        self.scenario = scenario
        self._read_at = -1e9
        self._last: tuple[dict, bool] = ({}, False)
        self._key: str | None = None  # the check's cache key: read once (it reads the data files, ~0.04 s)

    def table(self) -> tuple[dict, bool]:
        import time

        if time.monotonic() - self._read_at >= REFRESH_S:
            self._read_at = time.monotonic()
            if self._key is None:
                self._key = cache_key(self.scenario)
            key = self._key
            found = load_check(self.scenario, key)
            helped = load_helped(self.scenario, key) if found is None or not found[1] else {}
            if found is not None or helped:  # the check's, and what a loaded planner made meanwhile
                table, complete = (found[0], found[1]) if found is not None else ({}, False)
                self._last = ({**helped, **table}, complete)
        return self._last

    def focus(self, keys) -> None:
        write_focus(self.scenario, keys)

    def feasible(self, constraint, domain) -> bool | None:
        """``PlanGrounding.feasible`` of the plan the check is made for, read from its
        files: None when ``constraint`` is not checked yet, or its value is one the
        verdict does not cover."""
        found = self.table()[0].get(constraint.key)
        if found is None:
            return None
        lifted = constraint.lifted_types(domain) if domain is not None else []
        return found.holds_for(constraint.value(lifted[0]) if len(lifted) == 1 else None)
