"""WordNet's cached start (core/wordnet_index.py): the same answers as NLTK's own reader,
and a cache file that is checked like any untrusted input."""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import pytest

from parsec_tui.core import wordnet_index
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.wordnet_data import load_wordnet
from parsec_tui.resources import scenarios_dir
from parsec_tui.scenario import load_scenario


def _root() -> Path:
    import nltk

    load_wordnet()  # makes the corpus findable
    return Path(nltk.data.find("corpora/wordnet").path)


@pytest.fixture(scope="module")
def plain_nltk():
    """NLTK's reader exactly as NLTK makes it (every index parsed, OMW mapping and all)."""
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return WordNetCorpusReader(str(_root()), None)


def _explanations() -> list[str]:
    out = []
    for corpus in sorted((scenarios_dir() / "explanations").glob("*.txt")):
        for line in corpus.read_text(encoding="utf-8").splitlines():
            line = line.strip()
            if line and not line.startswith("#"):
                out.append(line.split("|", 1)[-1])
    return out


def test_scores_are_identical_with_and_without_the_index(plain_nltk):
    """Every shipped explanation scores the same through the cached reader as through NLTK's."""
    indexed = load_wordnet()
    assert isinstance(indexed, wordnet_index.make_reader_class())
    texts = _explanations()
    assert len(texts) > 100
    for name in ("handoff", "pouring"):
        domain = load_scenario(name).domain
        fast, slow = FeedbackScorer(domain, wordnet=indexed), FeedbackScorer(domain, wordnet=plain_nltk)
        for text in texts:
            assert fast.score(text) == slow.score(text), text
            for fn in domain.functions:
                for word in fast.content_words(text):
                    assert fast.function_similarity(fn, word) == slow.function_similarity(fn, word)


def test_lookups_match_nltk(plain_nltk):
    indexed = load_wordnet()
    for word in ("cup", "tilted", "nearer", "geese", "ran", "upright", "far", "spilt", "rapidly", "xyzzy"):
        for pos in ("n", "v", "a", "r", "s", None):
            assert indexed.synsets(word, pos) == plain_nltk.synsets(word, pos), (word, pos)
            if pos:
                assert indexed._morphy(word, pos) == plain_nltk._morphy(word, pos)
    assert indexed.satellite_offsets == plain_nltk.satellite_offsets
    assert dict(indexed._lemma_pos_offset_map) == dict(plain_nltk._lemma_pos_offset_map)


def _damage(path: Path, how: str) -> None:
    blob = path.read_bytes()
    head, _, body = blob.partition(b"\n\n")
    if how == "random":
        path.write_bytes(os.urandom(2048))
    elif how == "truncated":
        path.write_bytes(blob[: len(blob) // 2])
    elif how == "flipped":  # one byte of the content changed: the digest no longer matches
        body = bytearray(body)
        body[len(body) // 2] ^= 0xFF
        path.write_bytes(head + b"\n\n" + bytes(body))
    elif how == "wrong shape":  # a well-formed file, digest and all, of the wrong content
        import hashlib
        import marshal

        lines = head.split(b"\n")
        key = lines[1].decode()
        body = marshal.dumps({"key": key, "lemmas": {"cup": {"n": ["not an offset"]}},
                              "exceptions": {}, "satellites": []})
        path.write_bytes(lines[0] + b"\n" + lines[1] + b"\n" + hashlib.sha256(body).hexdigest().encode()
                         + b"\n\n" + body)
    elif how == "another key":
        lines = head.split(b"\n")
        path.write_bytes(lines[0] + b"\n" + b"0" * 24 + b"\n" + lines[2] + b"\n\n" + body)


@pytest.mark.parametrize("how", ["random", "truncated", "flipped", "wrong shape", "another key"])
def test_a_damaged_or_stale_cache_is_ignored_and_made_again(tmp_path, how):
    cache = tmp_path / "index.bin"
    cache.write_bytes(load_wordnet().cache_path.read_bytes())  # a good one, as this process wrote it
    assert wordnet_index.open_wordnet(_root(), cache).loaded_from_cache
    _damage(cache, how)
    reader = wordnet_index.open_wordnet(_root(), cache)
    assert not reader.loaded_from_cache
    assert [s.name() for s in reader.synsets("cup")][:2] == ["cup.n.01", "cup.n.02"]
    again = wordnet_index.open_wordnet(_root(), cache)  # rewritten whole
    assert again.loaded_from_cache


def test_the_cache_is_written_once_then_read_and_an_unwritable_one_only_costs_time(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    reader = wordnet_index.open_wordnet(_root(), blocker / "sub" / "index.bin")
    assert not reader.loaded_from_cache and reader.synsets("cup")
    cache = tmp_path / "index.bin"
    assert not wordnet_index.open_wordnet(_root(), cache).loaded_from_cache and cache.is_file()
    assert wordnet_index.open_wordnet(_root(), cache).loaded_from_cache


def test_importing_nltk_does_not_import_scipy_stats():
    import subprocess
    import sys

    code = ("import sys; from parsec_tui.core.wordnet_index import import_nltk; import_nltk(); "
            "import nltk.corpus.reader.wordnet; print('scipy.stats' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "False", out.stderr
