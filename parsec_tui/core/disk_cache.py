"""Small derived-data caches on disk (what costs a second to compute at each start and is
the same every time): where they live, and reading them as untrusted input.

A cache file carries the key it was made for and a SHA-256 digest of its own content; a
file with another key is stale (made again), and a damaged one is ignored with one log
line and made again. Nothing here is user data: deleting the folder only costs time.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
from pathlib import Path

log = logging.getLogger(__name__)


class Notices:
    """Problems a person should hear about once (a damaged cache file, a folder that cannot
    be written): each is logged every time, on ``log``, and handed out once by ``take``;
    drivers say what they take."""

    def __init__(self, log: logging.Logger) -> None:
        self._log = log
        self._pending: list[str] = []
        self._said: set[str] = set()

    def notice(self, message: str, once_per: str) -> None:
        self._log.warning("%s", message)
        if once_per not in self._said:
            self._said.add(once_per)
            self._pending.append(message)

    def take(self) -> list[str]:
        """The notices not handed out yet (each once)."""
        out, self._pending = self._pending, []
        return out


def files_key(head: str, root: Path, names) -> str:
    """A cache key for what is made from the files ``names`` in ``root``: ``head`` (the
    format and versions), then each file's name, size and modification time."""
    h = hashlib.sha256(head.encode())
    for name in names:
        try:
            st = (root / name).stat()
            h.update(f"{name} {st.st_size} {st.st_mtime_ns}\n".encode())
        except OSError:
            h.update(f"{name} missing\n".encode())
    return h.hexdigest()[:24]


def cache_dir(kind: str) -> Path:
    """``$PARSEC_CACHE_DIR/<kind>`` when set, else the user cache dir's (``resources.cache_root``)."""
    from parsec_tui.resources import cache_root

    return cache_root() / kind


def write_atomically(path: Path, blob: bytes) -> bool:
    """A reader never sees half a file; False (logged) when it cannot be written."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_bytes(blob)
        tmp.replace(path)
        return True
    except OSError as exc:
        log.warning("cannot write the cache %s: %s (it is made again next time)", path, exc)
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        return False


def read_json(path: Path, key: str):
    """The payload cached at ``path`` for ``key``, or None (missing, stale or damaged)."""
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as exc:
        log.warning("cache %s ignored: unreadable (%s)", path, exc)
        return None
    if not isinstance(record, dict) or not isinstance(record.get("payload"), (dict, list)):
        log.warning("cache %s ignored: not a cache file", path)
        return None
    if record.get("key") != key:
        return None
    body = json.dumps(record["payload"], sort_keys=True, ensure_ascii=True)
    if record.get("digest") != hashlib.sha256(body.encode()).hexdigest():
        log.warning("cache %s ignored: its content does not match its digest", path)
        return None
    return record["payload"]


def write_json(path: Path, key: str, payload) -> bool:
    body = json.dumps(payload, sort_keys=True, ensure_ascii=True)
    record = {"key": key, "digest": hashlib.sha256(body.encode()).hexdigest(), "payload": payload}
    return write_atomically(path, json.dumps(record, sort_keys=True).encode())
