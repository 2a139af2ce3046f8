"""WordNet for the scorer, read lazily from one file: no NLTK import and no index load at start.

The scorer (``feedback.FeedbackScorer``) and the questioner ask WordNet a few hundred
things per explanation: a word's base forms (``morphy``), its senses (``synsets``), and of
each sense its lemmas with their SemCor counts, hypernyms, attributes, similar-tos, and
the lemmas' derivations and pertainyms. NLTK's reader answers them after importing NLTK
(~0.3 CPU s) and loading its whole lemma index (~150,000 lemmas: ~0.45 CPU s from
``wordnet_index``'s cache), most of the TUI's wait for its first question.

``WordStore`` answers the same questions from an SQLite file made once from the corpus
files NLTK reads (the lemma indexes, the exception lists, ``cntlist.rev``): one row per
lemma form, looked up only when asked, so a start reads a few hundred rows. A synset's data
line is read from the corpus's own data file at its offset (WordNet's synset offset is the
line's byte offset in ``data.<pos>``, as NLTK reads it), so the file holds no copy of them:
making it is ~0.6 CPU s, not ~0.9 (the first question of a first start waits for it). The answers are NLTK's (``tests/core/test_wordnet_store.py`` compares the
whole lemma index and exception lists, every sampled synset's relations and counts, and
the scorer's scores on every sentence of the explanation corpora); its objects carry only
what the scorer and questioner use. Anything else (``parsec-tui words``, definitions) uses
NLTK's reader (``wordnet_data.load_wordnet``).

The file is keyed by the corpus files (path, name, size, modification time) and this
module's ``FORMAT``; it is untrusted input. One that is missing is made (~3 CPU s, about
what NLTK's own first parse costs); one with another key is made again; one that cannot be
opened, or a row that cannot be read, is a notice (said once) and NLTK's reader answers
from then on in this process (the file is deleted, so the next start makes it again).
"""

from __future__ import annotations

import json
import logging
import os
import re
import sqlite3
import sys
import threading
import weakref
from collections import defaultdict
from pathlib import Path

from parsec_tui.core.disk_cache import Notices

log = logging.getLogger(__name__)

FORMAT = 2  # bump when what the file holds or how it is read changes (2: synsets read from the corpus)
_FILES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}
_POS_LIST = ("n", "v", "a", "r")  # NLTK's POS_LIST: what synsets(word) with no pos reads
_POS_NUMBER = {"n": 1, "v": 2, "a": 3, "r": 4, "s": 5}
SYNSET_POINTERS = ("@", "@i", "=", "&", "%p")  # hypernym, instance hypernym, attribute, similar to, part meronym
LEMMA_POINTERS = ("+", "\\")  # derivationally related form, pertainym
_SOURCES = tuple(f"index.{f}" for f in _FILES.values()) + tuple(f"{f}.exc" for f in _FILES.values()) + \
    tuple(f"data.{f}" for f in _FILES.values()) + ("cntlist.rev",)
# NLTK's morphological rules (WordNetCorpusReader.MORPHOLOGICAL_SUBSTITUTIONS, WordNet's morph(7WN))
SUBSTITUTIONS = {
    "n": (("s", ""), ("ses", "s"), ("ves", "f"), ("xes", "x"), ("zes", "z"), ("ches", "ch"),
          ("shes", "sh"), ("men", "man"), ("ies", "y")),
    "v": (("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"), ("ed", ""), ("ing", "e"), ("ing", "")),
    "a": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "r": (),
}
SUBSTITUTIONS["s"] = SUBSTITUTIONS["a"]
_MARKER = re.compile(r"(.*?)(\([^()]*\))?$")  # a lemma's syntactic marker ("galore(ip)")

_OPEN: weakref.WeakSet = weakref.WeakSet()  # the stores open in this process (a fork reopens them)
_NOTICES = Notices(log)  # a store that cannot be read, said once
notice, take_notices = _NOTICES.notice, _NOTICES.take


class StoreDamaged(Exception):
    """The file cannot answer (damaged, or not a store of this key)."""


# ---------------------------------------------------------------------- where the corpus is
def corpus_root() -> Path | None:
    """The WordNet folder NLTK would read, found without importing NLTK: its data path in its
    order ($NLTK_DATA, ~/nltk_data, the venv's, the system's), then the user data dir where
    ``wordnet_data`` builds one. None when the first found is zipped, or none is found (then
    NLTK's reader is used: it reads a zip, and ``wordnet_data`` builds a missing corpus)."""
    from parsec_tui.core.wordnet_data import user_install_root

    paths = [p for p in os.environ.get("NLTK_DATA", "").split(os.pathsep) if p]
    paths.append(os.path.expanduser("~/nltk_data"))
    paths += [os.path.join(sys.prefix, d) for d in ("nltk_data", "share/nltk_data", "lib/nltk_data")]
    paths += ["/usr/share/nltk_data", "/usr/local/share/nltk_data", "/usr/lib/nltk_data",
              "/usr/local/lib/nltk_data", str(user_install_root())]
    for path in paths:
        folder = Path(path) / "corpora" / "wordnet"
        if folder.is_dir():
            return folder if all((folder / name).is_file() for name in _SOURCES) else None
        if (Path(path) / "corpora" / "wordnet.zip").exists():
            return None
    return None


def source_key(root: Path) -> str:
    """What the file is made from: the corpus folder, each source file's size and
    modification time, and ``FORMAT``."""
    from parsec_tui.core.disk_cache import files_key

    return files_key(f"wordnet store format {FORMAT} root {root}", root, _SOURCES)


def store_path(key: str) -> Path:
    from parsec_tui.core.disk_cache import cache_dir

    return cache_dir("wordnet") / f"store-{key}.sqlite"


# ---------------------------------------------------------------------- making the file
def build(root: Path, path: Path, key: str) -> None:
    """Make the store of the corpus at ``root`` in ``path`` (written beside it and renamed
    into place: a reader never sees half a file). It holds the corpus lines as they are,
    read when asked (~0.6 CPU s to make): each lemma's synset offsets per part of speech
    (with the adjective satellites apart, as NLTK lists them), the exception lists, the
    SemCor counts by sense key, and the corpus folder, whose data files the synsets are
    read from (``WordStore.synset_from_pos_and_offset``)."""
    satellites = set()
    n_synsets = 0
    for fpos, name in _FILES.items():
        with open(root / f"data.{name}", encoding="utf-8") as fp:
            for line in fp:
                if line.startswith(" ") or not line.strip():
                    continue
                n_synsets += 1
                if fpos == "a" and line.split(None, 3)[2] == "s":
                    satellites.add(int(line[:8]))
    lemmas = []
    for name in ("adj", "adv", "noun", "verb"):  # NLTK's order (a repeated line replaces the one before)
        with open(root / f"index.{name}", encoding="utf-8") as fp:
            for line in fp:
                if line.startswith(" "):
                    continue
                tokens = line.split()
                lemma, pos, n_senses, n_pointers = tokens[0], tokens[1], int(tokens[2]), int(tokens[3])
                at = 4 + n_pointers
                if int(tokens[at]) != n_senses or n_senses <= 0:
                    raise ValueError(f"index.{name}: '{lemma}': its sense counts disagree")
                offsets = tokens[at + 2: at + 2 + n_senses]
                lemmas.append((lemma, pos, " ".join(offsets)))
                if pos == "a":
                    lemmas.append((lemma, "s", " ".join(o for o in offsets if int(o) in satellites)))
    exceptions = []
    for pos, name in _FILES.items():
        with open(root / f"{name}.exc", encoding="utf-8") as fp:
            for line in fp:
                terms = line.split()
                if terms:
                    exceptions.append((terms[0], pos, " ".join(terms[1:])))
    counts = {}
    with open(root / "cntlist.rev", encoding="utf-8") as fp:
        for line in fp:
            parts = line.split()
            if len(parts) >= 2:
                counts.setdefault(parts[0], int(parts[-1]))
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp.unlink(missing_ok=True)
    db = sqlite3.connect(tmp)
    try:
        db.executescript("""
            PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;
            CREATE TABLE meta (k TEXT PRIMARY KEY, v TEXT) WITHOUT ROWID;
            CREATE TABLE lemma (form TEXT, pos TEXT, offsets TEXT, PRIMARY KEY (form, pos)) WITHOUT ROWID;
            CREATE TABLE exception (form TEXT, pos TEXT, bases TEXT, PRIMARY KEY (form, pos)) WITHOUT ROWID;
            CREATE TABLE count (sense TEXT PRIMARY KEY, n INTEGER) WITHOUT ROWID;
        """)
        db.executemany("INSERT OR REPLACE INTO lemma VALUES (?, ?, ?)", lemmas)
        db.executemany("INSERT OR REPLACE INTO exception VALUES (?, ?, ?)", exceptions)
        db.executemany("INSERT INTO count VALUES (?, ?)", counts.items())
        db.executemany("INSERT INTO meta VALUES (?, ?)", [
            ("key", key), ("format", str(FORMAT)), ("synsets", str(n_synsets)), ("root", str(root)),
            ("complete", "yes")])
        db.commit()
    finally:
        db.close()
    tmp.replace(path)


# ---------------------------------------------------------------------- reading it
class StoreLemma:
    """A lemma of a ``StoreSynset`` (NLTK's ``Lemma``: name, count, synset, relations)."""

    __slots__ = ("_synset", "_name", "_lex_id", "_pointers", "_count")

    def __init__(self, synset: StoreSynset, name: str, lex_id: int) -> None:
        self._synset, self._name, self._lex_id = synset, name, lex_id
        self._pointers: dict[str, list[tuple[str, int, int]]] = {}
        self._count: int | None = None

    def name(self) -> str:
        return self._name

    def key(self) -> str:
        """NLTK's sense key (``lemma.key()``): what its SemCor count is kept under."""
        synset = self._synset
        head_name = head_id = ""
        if synset._pos == "s":
            head = synset.similar_tos()[0].lemmas()[0]
            head_name, head_id = head._name, f"{head._lex_id:02d}"
        return (f"{self._name}%{_POS_NUMBER[synset._pos]}:{synset._lexname:02d}:{self._lex_id:02d}:"
                f"{head_name}:{head_id}").lower()

    def count(self) -> int:
        if self._count is None:
            self._count = self._synset._store._count(self.key())
        return self._count

    def synset(self) -> StoreSynset:
        return self._synset

    def _related(self, symbol: str) -> list[StoreLemma]:
        store = self._synset._store
        return [store.synset_from_pos_and_offset(p, o).lemmas()[i] for p, o, i in self._pointers.get(symbol, ())]

    def derivationally_related_forms(self) -> list[StoreLemma]:
        return self._related("+")

    def pertainyms(self) -> list[StoreLemma]:
        return self._related("\\")

    def __eq__(self, other: object) -> bool:
        return type(other) is StoreLemma and other._name == self._name and other._synset == self._synset

    def __hash__(self) -> int:
        return hash(("wordnet-store lemma", self._synset._name, self._name))

    def __repr__(self) -> str:
        return f"Lemma('{self._synset._name}.{self._name}')"


class StoreSynset:
    """A synset (NLTK's ``Synset`` for what the scorer asks: name, pos, lemmas, hypernyms,
    instance hypernyms, attributes, similar-tos, part meronyms, max depth), parsed from its data line as
    NLTK's ``_synset_from_pos_and_line`` does. Equal by name, like NLTK's, but never equal
    to an NLTK synset (a process may hold both)."""

    __slots__ = ("_store", "_name", "_pos", "_offset", "_lexname", "_lemmas", "_pointers", "_depth")

    def __init__(self, store: WordStore, line: str) -> None:
        it = iter(line.split())
        self._store = store
        self._offset, self._lexname, self._pos = int(next(it)), int(next(it)), next(it)
        if self._pos not in _POS_NUMBER:
            raise ValueError(f"part of speech {self._pos!r}")
        self._lemmas: list[StoreLemma] = []
        for _ in range(int(next(it), 16)):
            word, lex_id = next(it), int(next(it), 16)
            self._lemmas.append(StoreLemma(self, _MARKER.match(word).group(1), lex_id))
        if not self._lemmas:
            raise ValueError("a synset without lemmas")
        self._pointers: dict[str, list[tuple[str, int]]] = {}
        for _ in range(int(next(it))):
            symbol, target, target_pos, ids = next(it), int(next(it)), next(it), next(it)
            if ids == "0000":
                if symbol in SYNSET_POINTERS:
                    listed = self._pointers.setdefault(symbol, [])
                    if (target_pos, target) not in listed:  # NLTK keeps a set
                        listed.append((target_pos, target))
            elif symbol in LEMMA_POINTERS:
                lemma = self._lemmas[int(ids[:2], 16) - 1]
                lemma._pointers.setdefault(symbol, []).append((target_pos, target, int(ids[2:], 16) - 1))
        first = self._lemmas[0]._name.lower()
        offsets = store._offsets(first, self._pos)
        if self._offset not in offsets:
            raise ValueError(f"'{first}' does not list synset {self._offset}")
        self._name = f"{first}.{self._pos}.{offsets.index(self._offset) + 1:02d}"
        self._depth: int | None = None

    def name(self) -> str:
        return self._name

    def pos(self) -> str:
        return self._pos

    def offset(self) -> int:
        return self._offset

    def lemmas(self) -> list[StoreLemma]:
        return list(self._lemmas)

    def lemma_names(self) -> list[str]:
        return [lemma._name for lemma in self._lemmas]

    def _related(self, symbol: str) -> list[StoreSynset]:
        return [self._store.synset_from_pos_and_offset(p, o) for p, o in self._pointers.get(symbol, ())]

    def hypernyms(self) -> list[StoreSynset]:
        return self._related("@")

    def instance_hypernyms(self) -> list[StoreSynset]:
        return self._related("@i")

    def attributes(self) -> list[StoreSynset]:
        return self._related("=")

    def similar_tos(self) -> list[StoreSynset]:
        return self._related("&")

    def part_meronyms(self) -> list[StoreSynset]:
        return self._related("%p")

    def max_depth(self) -> int:
        """The longest hypernym path to a root (NLTK's ``max_depth``), without recursion."""
        if self._depth is None:
            stack: list[tuple[StoreSynset, bool]] = [(self, False)]
            while stack:
                synset, expanded = stack.pop()
                if synset._depth is not None:
                    continue
                parents = synset.hypernyms() + synset.instance_hypernyms()
                if expanded or not parents:
                    synset._depth = 1 + max((p._depth for p in parents), default=-1)
                    continue
                stack.append((synset, True))
                stack.extend((p, False) for p in parents if p._depth is None)
        return self._depth

    def __eq__(self, other: object) -> bool:
        return type(other) is StoreSynset and other._name == self._name

    def __hash__(self) -> int:
        return hash(("wordnet-store synset", self._name))

    def __repr__(self) -> str:
        return f"Synset('{self._name}')"


class WordStore:
    """WordNet's answers for the scorer from the store at ``path`` (see the module docstring)."""

    def __init__(self, path: Path, key: str) -> None:
        self.path = path
        self._lock = threading.RLock()  # the TUI scores on two threads (loader, steps)
        self._lemma_rows: dict[str, dict[str, list[int]]] = {}  # form -> pos -> offsets
        self._exception_rows: dict[str, dict[str, list[str]]] = {}  # form -> pos -> base forms
        self._synsets: dict[tuple[str, int], StoreSynset] = {}
        self._nltk = None  # NLTK's reader, once the file could not answer
        self._db = self._connect()
        try:
            meta = dict(self._db.execute("SELECT k, v FROM meta").fetchall())
        except sqlite3.Error as exc:
            self._db.close()
            raise StoreDamaged(f"it cannot be read: {exc}") from None
        if meta.get("key") != key or meta.get("format") != str(FORMAT) or meta.get("complete") != "yes" \
                or not meta.get("root"):
            self._db.close()
            raise StoreDamaged("it is not a complete store of this corpus")
        self._root = Path(meta["root"])
        self._data: dict[str, int] = {}  # fpos -> the open data file (read with pread: no shared offset)
        _OPEN.add(self)

    def _connect(self) -> sqlite3.Connection:
        # as_uri() percent-escapes the path: a cache dir with '?', '#' or '%' in its name is a path, not a query
        uri = Path(self.path).resolve().as_uri()
        return sqlite3.connect(f"{uri}?mode=ro", uri=True, check_same_thread=False)

    def _after_fork(self) -> None:  # a forked child (eval's workers) opens its own connection
        self._lock = threading.RLock()  # the data files' descriptors are shared: pread moves no offset
        try:
            self._db = self._connect()
        except sqlite3.Error:
            self._db = None

    def get_version(self) -> str:
        return "3.0"

    # -- the file, and what answers when it cannot
    def _damaged(self, what: str) -> None:
        if self._nltk is not None:
            return
        notice(f"The word list WordNet is read from ({self.path}) is damaged ({what}); I read WordNet "
               "the slower way meanwhile, and make the list again next time.", once_per=f"damaged {self.path}")
        from parsec_tui.core.wordnet_data import load_wordnet

        self._nltk = load_wordnet()
        try:
            self.path.unlink(missing_ok=True)
        except OSError:
            pass

    def _rows(self, sql: str, args: tuple) -> list[tuple] | None:
        """The rows of one query; None once the file cannot answer (NLTK answers then)."""
        if self._nltk is not None:
            return None
        try:
            with self._lock:
                if self._db is None:
                    raise sqlite3.OperationalError("no connection")
                return self._db.execute(sql, args).fetchall()
        except sqlite3.Error as exc:
            self._damaged(str(exc))
            return None

    def _data_line(self, fpos: str, offset: int) -> str | None:
        """The data line of the synset at ``offset`` in ``data.<pos>`` without its gloss; None
        once the file cannot answer (NLTK answers then)."""
        if self._nltk is not None:
            return None
        try:
            with self._lock:
                fd = self._data.get(fpos)
                if fd is None:
                    fd = self._data[fpos] = os.open(self._root / f"data.{_FILES[fpos]}", os.O_RDONLY)
            chunk = b""
            while b"\n" not in chunk:
                more = os.pread(fd, 4096, offset + len(chunk))
                if not more:
                    break
                chunk += more
            line = chunk.split(b"\n", 1)[0].decode("utf-8").split("|", 1)[0].rstrip()
        except (OSError, UnicodeDecodeError) as exc:
            self._damaged(f"the data file of {fpos}: {exc}")
            return None
        if not line[:8].isdigit() or int(line[:8]) != offset:
            self._damaged(f"no synset {fpos} {offset}")
            return None
        return line

    def __del__(self) -> None:
        for fd in getattr(self, "_data", {}).values():
            try:
                os.close(fd)
            except OSError:
                pass

    def _offsets(self, form: str, pos: str) -> list[int]:
        return self._lemma(form).get(pos, [])

    def _lemma(self, form: str) -> dict[str, list[int]]:
        """pos -> synset offsets of the lemma ``form`` (NLTK's ``_lemma_pos_offset_map[form]``)."""
        entry = self._lemma_rows.get(form)
        if entry is None:
            rows = self._rows("SELECT pos, offsets FROM lemma WHERE form = ?", (form,))
            try:
                entry = {} if rows is None else {str(p): [int(o) for o in str(offsets).split()] for p, offsets in rows}
            except ValueError as exc:
                self._damaged(f"the word '{form}': {exc}")
                rows = None
            if rows is None:
                index = self._nltk._lemma_pos_offset_map
                entry = {p: list(v) for p, v in index[form].items()} if form in index else {}
            self._lemma_rows[form] = entry
        return entry

    def _exceptions(self, form: str) -> dict[str, list[str]]:
        entry = self._exception_rows.get(form)
        if entry is None:
            rows = self._rows("SELECT pos, bases FROM exception WHERE form = ?", (form,))
            if rows is None:
                entry = {p: list(t[form]) for p, t in self._nltk._exception_map.items() if p != "s" and form in t}
            else:
                entry = {str(p): str(bases).split() for p, bases in rows}
            self._exception_rows[form] = entry
        return entry

    def _count(self, sense_key: str) -> int:
        rows = self._rows("SELECT n FROM count WHERE sense = ?", (sense_key,))
        if rows is None:
            try:
                return self._nltk.lemma_from_key(sense_key).count()
            except Exception:  # noqa: BLE001 - NLTK has no lemma of that key: no count
                return 0
        try:
            return int(rows[0][0]) if rows else 0
        except (TypeError, ValueError):
            self._damaged(f"the count of {sense_key}")
            return self._count(sense_key)

    # -- NLTK's reader's answers
    def _morphy(self, form: str, pos: str, check_exceptions: bool = True) -> list[str]:
        """NLTK's ``_morphy``: the base forms of ``form`` in ``pos`` that WordNet has."""
        exceptions = self._exceptions(form) if check_exceptions else {}
        table_pos = "a" if pos == "s" else pos
        if table_pos in exceptions:
            forms = exceptions[table_pos]
        else:
            forms = [form[: -len(old)] + new for old, new in SUBSTITUTIONS[pos] if form.endswith(old)]
        result, seen = [], set()
        for candidate in [form, *forms]:
            if candidate not in seen and pos in self._lemma(candidate):
                result.append(candidate)
                seen.add(candidate)
        return result

    def morphy(self, form: str, pos: str | None = None, check_exceptions: bool = True) -> str | None:
        for p in [pos] if pos else _POS_LIST:
            analyses = self._morphy(form, p, check_exceptions)
            if analyses:
                return analyses[0]
        return None

    def synsets(self, lemma: str, pos: str | None = None) -> list[StoreSynset]:
        lemma = lemma.lower()
        return [self.synset_from_pos_and_offset(p, offset)
                for p in (_POS_LIST if pos is None else pos)
                for form in self._morphy(lemma, p)
                for offset in self._offsets(form, p)]

    def synset(self, name: str) -> StoreSynset:
        lemma, pos, number = name.lower().rsplit(".", 2)
        entry = self._lemma(lemma)
        if pos not in entry:
            raise LookupError(f"No lemma {lemma!r} with part of speech {pos!r}")
        offsets, index = entry[pos], int(number) - 1
        if not 0 <= index < len(offsets):
            raise LookupError(f"Lemma {lemma!r} with part of speech {pos!r} only has {len(offsets)} senses")
        synset = self.synset_from_pos_and_offset(pos, offsets[index])
        if pos == "s" and synset.pos() == "a":
            raise LookupError(f"Adjective satellite requested but only plain adjective found for lemma {lemma!r}")
        return synset

    def synset_from_pos_and_offset(self, pos: str, offset: int) -> StoreSynset:
        key = ("a" if pos == "s" else pos, int(offset))
        synset = self._synsets.get(key)
        if synset is None:
            line = self._data_line(*key)
            if line is not None:
                try:
                    synset = StoreSynset(self, line)
                except (ValueError, StopIteration, IndexError, AttributeError) as exc:
                    self._damaged(f"synset {key[0]} {key[1]}: {exc}")
            if synset is None:
                synset = _from_nltk(self, self._nltk.synset_from_pos_and_offset(*key))
            self._synsets[key] = synset
        return synset


def _from_nltk(store: WordStore, synset) -> StoreSynset:
    """The same synset made from NLTK's (what a damaged file is replaced by)."""
    lemmas = " ".join(f"{lemma.name()} {lemma._lex_id:x}" for lemma in synset.lemmas())
    pointers = []
    for symbol, related in (("@", synset.hypernyms()), ("@i", synset.instance_hypernyms()),
                            ("=", synset.attributes()), ("&", synset.similar_tos()),
                            ("%p", synset.part_meronyms())):
        pointers += [f"{symbol} {s.offset():08d} {s.pos()} 0000" for s in related]
    for i, lemma in enumerate(synset.lemmas(), 1):
        for symbol, related in (("+", lemma.derivationally_related_forms()), ("\\", lemma.pertainyms())):
            pointers += [f"{symbol} {r.synset().offset():08d} {r.synset().pos()} "
                         f"{i:02x}{r.synset().lemmas().index(r) + 1:02x}" for r in related]
    line = (f"{synset.offset():08d} {synset.lemmas()[0]._lexname_index:02d} "
            f"{synset.pos()} {len(synset.lemmas()):02x} {lemmas} {len(pointers):03d} {' '.join(pointers)}")
    return StoreSynset(store, line)


def _reopen_after_fork() -> None:
    for store in list(_OPEN):
        store._after_fork()


os.register_at_fork(after_in_child=_reopen_after_fork)


# ---------------------------------------------------------------------- the process's one reader
_LOADED = None
_LOAD_LOCK = threading.Lock()


def open_store(root: Path | None = None, path: Path | None = None) -> WordStore | None:
    """The store of the corpus at ``root`` (default: the one NLTK would read), made when
    missing; None when there is no corpus folder to make it from, or it cannot be made or
    read (said once; NLTK's reader is used then)."""
    root = root if root is not None else corpus_root()
    if root is None:
        return None
    key = source_key(root)
    path = path if path is not None else store_path(key)
    if path.exists():
        try:
            return WordStore(path, key)
        except StoreDamaged as exc:
            notice(f"The word list WordNet is read from ({path}) cannot be used ({exc}); I make it again.",
                   once_per=f"unusable {path}")
    try:
        build(root, path, key)
        return WordStore(path, key)
    except (OSError, ValueError, KeyError, IndexError, StopIteration, sqlite3.Error, StoreDamaged) as exc:
        notice(f"The word list WordNet is read from could not be made in {path.parent} ({exc}); I read "
               "WordNet the slower way.", once_per=f"unmade {path.parent}")
        return None


def load_words():
    """What the scorer reads WordNet with, once per process: the store, else NLTK's reader
    (``wordnet_data.load_wordnet``: a zipped corpus, none to build from, a store that cannot
    be made; it raises ``WordNetMissing`` when there is no WordNet at all)."""
    global _LOADED
    with _LOAD_LOCK:
        if _LOADED is None:
            store = open_store()
            if store is None:
                from parsec_tui.core.wordnet_data import load_wordnet

                reader = load_wordnet()  # builds a missing corpus (or raises WordNetMissing)
                store = open_store()  # the corpus it may have built
                _LOADED = store if store is not None else reader
            else:
                _LOADED = store
        return _LOADED


def is_under(sense, roots) -> bool:
    """Is ``sense`` one of the synsets named ``roots`` or below one (WordNet's hypernyms)?
    For a store's synsets and NLTK's alike."""
    seen, frontier = set(), [sense]
    while frontier:
        s = frontier.pop()
        if s.name() in roots:
            return True
        if s.name() not in seen:
            seen.add(s.name())
            frontier.extend(s.hypernyms())
    return False
