"""WordNet that starts in a fraction of a second: NLTK's reader, without its start-up cost.

NLTK's ``WordNetCorpusReader`` does three costly things when it is made (3-4 CPU seconds,
3-12 s wall on a busy 2-core machine, before a person sees the first question):

* it parses the four lemma indexes (~150,000 lemmas), the exception lists and the whole
  adjective data file (for its satellite offsets);
* it maps every sense of WordNet 3.0 onto itself (``map_wn``: it compares the version
  string "3.0" with the corpus name "wordnet", finds them different, and reads
  ``index.sense`` twice) for the multilingual OMW data, which this product never uses;
* importing ``nltk`` at all imports ``scipy.stats`` for a collocation test we never call.

``IndexedWordNet`` is NLTK's reader with every method and answer unchanged. It skips the
self-mapping and reads the parsed indexes from one cache file, written the first time and
keyed by the corpus files it was parsed from (name, size, modification time), the NLTK
version and this file's format. The file is untrusted input: it carries a SHA-256 digest of
its own content and is checked for shape; anything wrong and it is ignored (logged once)
and parsed again from the corpus. ``load_wordnet`` in ``wordnet_data`` uses this reader.
"""

from __future__ import annotations

import hashlib
import logging
import marshal
import sys
import warnings
from collections import defaultdict
from functools import lru_cache
from pathlib import Path

log = logging.getLogger(__name__)

FORMAT = 1  # bump when the cached payload changes shape
MAGIC = b"parsec-tui wordnet index\n"
_POS = ("n", "v", "a", "r", "s")
# the corpus files whose parse the cache holds (what NLTK's start-up reads)
_SOURCES = tuple(f"index.{p}" for p in ("noun", "verb", "adj", "adv")) + \
    tuple(f"{p}.exc" for p in ("noun", "verb", "adj", "adv")) + ("data.adj", "lexnames")


def import_nltk():
    """``import nltk`` without the ``scipy.stats`` import its collocation module makes
    (about 1 CPU second; NLTK falls back to a stub for the one Fisher test that uses it).
    When scipy.stats is already loaded this changes nothing."""
    if "nltk" in sys.modules:
        return sys.modules["nltk"]
    masked = "scipy.stats" not in sys.modules
    if masked:
        sys.modules["scipy.stats"] = None  # makes "from scipy.stats import ..." an ImportError
    try:
        import nltk
    finally:
        if masked and sys.modules.get("scipy.stats", 0) is None:
            del sys.modules["scipy.stats"]
    return nltk


def cache_dir() -> Path:
    from parsec_tui.core.disk_cache import cache_dir as kind_dir

    return kind_dir("wordnet")


def source_key(root: Path) -> str:
    """What decides the parse: each source file's name, size and modification time, the
    NLTK version and this module's format."""
    import nltk

    from parsec_tui.core.disk_cache import files_key

    return files_key(f"format {FORMAT} nltk {nltk.__version__} root {root}", root, _SOURCES)


def _valid(payload, every: int = 50) -> bool:
    """The shape NLTK's reader needs, checked on the top level and on every ``every``-th
    entry (the digest already rules out a damaged file; a full walk costs 0.2 s at each
    start); anything else is not used."""
    if not isinstance(payload, dict) or set(payload) != {"key", "lemmas", "exceptions", "satellites"}:
        return False
    lemmas, exceptions, satellites = payload["lemmas"], payload["exceptions"], payload["satellites"]
    if not (isinstance(lemmas, dict) and isinstance(exceptions, dict) and isinstance(satellites, (list, tuple))):
        return False
    if not all(type(o) is int for o in satellites[::every]):
        return False
    for i, (lemma, by_pos) in enumerate(lemmas.items()):
        if i % every:
            continue
        if type(lemma) is not str or type(by_pos) is not dict:
            return False
        for pos, offsets in by_pos.items():
            if pos not in _POS or type(offsets) is not list or not all(type(o) is int for o in offsets):
                return False
    if set(exceptions) != {"n", "v", "a", "r"}:
        return False
    for table in exceptions.values():
        if type(table) is not dict:
            return False
        for i, (form, bases) in enumerate(table.items()):
            if i % every:
                continue
            if type(form) is not str or type(bases) is not list or not all(type(b) is str for b in bases):
                return False
    return True


def read_cache(path: Path, key: str) -> dict | None:
    """The cached parse at ``path`` for ``key``, or None (missing, stale or malformed)."""
    try:
        blob = path.read_bytes()
    except FileNotFoundError:
        return None
    except OSError as exc:
        log.warning("WordNet index %s unreadable (%s); parsing the corpus instead", path, exc)
        return None
    head, _, rest = blob.partition(b"\n\n")
    lines = head.split(b"\n")
    problem = None
    if len(lines) != 3 or lines[0] + b"\n" != MAGIC:
        problem = "not an index file"
    elif lines[1].decode("ascii", "replace") != key:
        return None  # made from other corpus files: parsed again, and replaced
    elif hashlib.sha256(rest).hexdigest().encode() != lines[2]:
        problem = "its content does not match its digest"
    else:
        try:
            payload = marshal.loads(rest)
        except (ValueError, EOFError, TypeError) as exc:
            payload, problem = None, f"unreadable ({exc})"
        if problem is None and not (_valid(payload) and payload["key"] == key):
            problem = "its content has the wrong shape"
    if problem:
        log.warning("WordNet index %s ignored: %s; parsing the corpus instead", path, problem)
        return None
    return payload


def write_cache(path: Path, payload: dict) -> bool:
    """Write atomically (a reader never sees half a file); False when it cannot be written."""
    from parsec_tui.core.disk_cache import write_atomically

    body = marshal.dumps(payload)
    digest = hashlib.sha256(body).hexdigest().encode()
    return write_atomically(path, MAGIC + payload["key"].encode() + b"\n" + digest + b"\n\n" + body)


@lru_cache(maxsize=1)
def make_reader_class():
    """NLTK's reader class with a cached start (a function: NLTK is imported only here)."""
    import_nltk()
    from nltk.corpus.reader.wordnet import ADJ, ADJ_SAT, WordNetCorpusReader

    class IndexedWordNet(WordNetCorpusReader):
        """NLTK's WordNet reader; its lemma index, exceptions and satellites come from the
        cache when it is valid. Every lookup then runs NLTK's own code."""

        cache_path: Path | None = None
        loaded_from_cache = False

        def __init__(self, root, cache: Path | None = None):
            root_path = Path(str(root))
            self._index_key = source_key(root_path)
            self.cache_path = cache if cache is not None else cache_dir() / f"index-{self._index_key}.bin"
            self._cached = read_cache(self.cache_path, self._index_key)
            with warnings.catch_warnings():  # "multilingual functions are not available": as meant
                warnings.simplefilter("ignore")
                super().__init__(str(root_path), None)
            if self._cached is None:
                write_cache(self.cache_path, {
                    "key": self._index_key,
                    "lemmas": {k: dict(v) for k, v in self._lemma_pos_offset_map.items()},
                    "exceptions": {p: self._exception_map[p] for p in ("n", "v", "a", "r")},
                    "satellites": sorted(self.satellite_offsets),
                })
            else:
                self.loaded_from_cache = True
            self._cached = None

        def _scan_satellites(self):
            if self._cached is None:
                return super()._scan_satellites()
            self.satellite_offsets = set(self._cached["satellites"])

        def _load_lemma_pos_offset_map(self):
            if self._cached is None:
                return super()._load_lemma_pos_offset_map()
            self._lemma_pos_offset_map = defaultdict(dict, self._cached["lemmas"])

        def _load_exception_map(self):
            if self._cached is None:
                return super()._load_exception_map()
            self._exception_map = dict(self._cached["exceptions"])
            self._exception_map[ADJ_SAT] = self._exception_map[ADJ]

        def map_wn(self, version="wordnet"):
            # The loaded corpus *is* "wordnet" (3.0): NLTK's check compares "3.0" with the
            # name and maps it onto itself; the mapping only serves OMW, never used here.
            if version == "wordnet":
                return None
            return super().map_wn(version)

    return IndexedWordNet


def open_wordnet(root, cache: Path | None = None):
    """The WordNet reader on the corpus at ``root`` (a folder in NLTK's layout)."""
    return make_reader_class()(root, cache)
