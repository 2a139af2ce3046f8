"""Domain adaptation for recognition: a cut-down pronunciation dictionary and an n-gram LM.

Built at engine start from the domain's words and the generated explanation corpus; both
are small (a few hundred words), so PocketSphinx loads them in milliseconds where the full
134k-word dictionary takes seconds. Words missing from the dictionary would silently never
be recognised, so they are reported (``Adaptation.missing``).
"""

from __future__ import annotations

import hashlib
import io
import json
import logging
import os
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path

from parsec_tui.core.pronunciations import cmudict_path, read_pronunciations
from parsec_tui.logs import record

from .corpus import answer_sentences, generate_sentences, shipped_sentences
from .common_words import load_common_words
from .grammar import grammar_words, pronunciation_variants
from .vocabulary import DomainWords, words_of

log = logging.getLogger(__name__)

# One spelling per word, so homophones do not split the LM's counts.
SPELLING = {
    "centimeter": "centimetre", "centimeters": "centimetres", "meter": "metre", "meters": "metres",
    "millimeter": "millimetre", "millimeters": "millimetres", "cm": "centimetres",
    "mm": "millimetres", "spilt": "spilled", "okay": "ok",
}


def normalise(text: str) -> str:
    """Lower-case words, one spelling each (the form the LM and the metrics use)."""
    return " ".join(SPELLING.get(w, w) for w in words_of(text))


@dataclass
class Adaptation:
    """Files and word sets the engines load; ``directory`` holds lm.arpa, words.dict, answers.gram."""

    directory: Path
    lm_path: Path
    dict_path: Path
    vocabulary: set[str]
    pronunciations: dict[str, list[str]]
    content_words: set[str]
    missing: list[str] = field(default_factory=list)
    sentences: int = 0


CACHE_VERSION = "4"  # bump when corpus.py or this module changes what gets built


def cache_root() -> Path:
    try:
        from platformdirs import user_cache_dir

        return Path(user_cache_dir("parsec-tui")) / "speech"
    except Exception as exc:  # no writable home: a temp dir still works, just not across runs
        record(log, "the speech cache dir", exc)
        return Path(tempfile.gettempdir()) / "parsec-tui-speech"


def _input_key(words: DomainWords, params: dict) -> str:
    """Hash of everything the build reads, so a cached build is reused only when identical."""
    h = hashlib.sha1(CACHE_VERSION.encode())
    h.update(json.dumps(asdict(words), sort_keys=True, default=sorted).encode())
    h.update(json.dumps(params, sort_keys=True).encode())
    h.update("\n".join(shipped_sentences()).encode())
    for path in (cmudict_path(), Path(__file__).with_name("corpus.py"), Path(__file__).with_name("grammar.py")):
        try:
            st = path.stat()
            h.update(f"{path.name}:{st.st_size}:{st.st_mtime_ns}".encode())
        except OSError:
            pass
    return h.hexdigest()[:16]


def build_adaptation(words: DomainWords, directory: Path | None = None, sentences: int = 4000,
                     extra_sentences: list[str] | None = None, discount_mass: float = 0.5,
                     shipped_weight: int = 10, common_words: int = 0, common_count: int = 1) -> Adaptation:
    """Generate the corpus, write the ARPA trigram LM and the cut-down dictionary.

    The LM's text: ``sentences`` generated explanations, plus the explanations people wrote
    (scenarios/explanations, repeated ``shipped_weight`` times: real phrasing outweighs
    templates), plus short answers. ``extra_sentences`` is for the benchmark's diagnostics.
    ``common_words``: that many of the most frequent English words join as unigrams only
    (count ``common_count``), a general backbone so words outside the domain can be heard
    (measured: it costs more domain words than it gains; off by default).

    With no ``directory`` the build is cached in the user cache dir under a hash of all its
    inputs: a cold build takes ~0.3-0.7 s, a warm start reads three small files.
    """
    params = dict(sentences=sentences, extra=extra_sentences or [], discount_mass=discount_mass,
                  shipped_weight=shipped_weight, common_words=common_words, common_count=common_count)
    if directory is None:
        directory = cache_root() / _input_key(words, params)
    lm_path = directory / "domain.arpa"
    dict_path = directory / "domain.dict"
    meta_path = directory / "meta.json"
    if lm_path.is_file() and dict_path.is_file() and meta_path.is_file():
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            return Adaptation(directory, lm_path, dict_path, set(meta["vocabulary"]), meta["pronunciations"],
                              set(meta["content_words"]), meta["missing"], meta["sentences"])
        except (OSError, ValueError, KeyError):
            pass  # a damaged cache entry is rebuilt below
    from pocketsphinx.lm import ArpaBoLM

    corpus = [normalise(s) for s in generate_sentences(words, count=sentences)]
    corpus += [normalise(s) for s in shipped_sentences()] * shipped_weight
    corpus += [normalise(s) for s in answer_sentences()]
    corpus += [normalise(s) for s in (extra_sentences or [])]
    vocab = {w for s in corpus for w in s.split()}
    vocab |= {normalise(w) for w in words.all_words() if normalise(w)}
    vocab |= grammar_words()  # a grammar word missing from the dict fails decoder start
    common = [w for w in load_common_words(common_words) if w not in vocab]
    vocab |= set(common)
    vocab = {w for w in vocab if w}
    prons = read_pronunciations(vocab)
    missing = sorted(vocab - set(prons))
    vocab = set(prons)
    for w in grammar_words() & vocab:
        prons[w] = pronunciation_variants(w, prons[w])
    # drop sentences with undictionaried words: the LM must not predict words the dict lacks
    corpus = [s for s in corpus if all(w in vocab for w in s.split())]
    # every dictionary word gets a unigram, so a domain word no template uses stays reachable
    corpus += sorted(vocab)
    common = [w for w in common if w in vocab]

    lm = ArpaBoLM(text="\n".join(corpus), add_start=True, discount_mass=discount_mass)
    for w in common:
        lm.grams_1[w] = max(lm.grams_1.get(w, 0), common_count)
    lm.compute()
    buf = io.StringIO()
    lm.write(buf)
    lines = []
    for w in sorted(prons):
        for i, p in enumerate(prons[w]):
            lines.append(f"{w} {p}" if i == 0 else f"{w}({i + 1}) {p}")
    content = {normalise(w) for w in words.content_words()} & vocab
    meta = {"vocabulary": sorted(vocab), "pronunciations": prons, "content_words": sorted(content),
            "missing": missing, "sentences": len(corpus)}
    directory.mkdir(parents=True, exist_ok=True)
    # each file written whole then renamed: a parallel start never reads half a file
    for path, text in ((lm_path, buf.getvalue()), (dict_path, "\n".join(lines) + "\n"),
                       (meta_path, json.dumps(meta))):
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)
    return Adaptation(directory, lm_path, dict_path, vocab, prons, content, missing, len(corpus))


