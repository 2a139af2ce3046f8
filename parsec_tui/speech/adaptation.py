"""Domain adaptation for recognition: a cut-down pronunciation dictionary and an n-gram LM.

Built at engine start from the domain's words and the generated explanation corpus; both
are small (a few hundred words), so PocketSphinx loads them in milliseconds where the full
134k-word dictionary takes seconds. Words missing from the dictionary would silently never
be recognised, so they are reported (``Adaptation.missing``).
"""

from __future__ import annotations

import hashlib
import io
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from .corpus import answer_sentences, generate_sentences
from .grammar import grammar_words
from .vocabulary import DomainWords, words_of

# One spelling per word, so homophones do not split the LM's counts.
SPELLING = {
    "centimeter": "centimetre", "centimeters": "centimetres", "meter": "metre", "meters": "metres",
    "millimeter": "millimetre", "millimeters": "millimetres", "cm": "centimetres",
    "mm": "millimetres", "spilt": "spilled", "okay": "ok",
}


def normalise(text: str) -> str:
    """Lower-case words, one spelling each (the form the LM and the metrics use)."""
    return " ".join(SPELLING.get(w, w) for w in words_of(text))


def cmudict_path() -> Path:
    import pocketsphinx

    return Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"


def read_pronunciations(words: set[str], path: Path | None = None) -> dict[str, list[str]]:
    """Pronunciations (all variants) of ``words`` from the CMU dictionary: one pass, ~50 ms."""
    path = path or cmudict_path()
    out: dict[str, list[str]] = {}
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            head, _, phones = line.partition(" ")
            word = head.split("(", 1)[0]
            if word in words:
                out.setdefault(word, []).append(phones.strip())
    return out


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


def build_adaptation(words: DomainWords, directory: Path | None = None, sentences: int = 4000,
                     extra_sentences: list[str] | None = None, discount_mass: float = 0.5) -> Adaptation:
    """Generate the corpus, write the ARPA trigram LM and the cut-down dictionary."""
    from pocketsphinx.lm import ArpaBoLM

    corpus = [normalise(s) for s in generate_sentences(words, count=sentences)]
    corpus += [normalise(s) for s in answer_sentences()]
    corpus += [normalise(s) for s in (extra_sentences or [])]
    vocab = {w for s in corpus for w in s.split()}
    vocab |= {normalise(w) for w in words.all_words() if normalise(w)}
    vocab |= grammar_words()  # a grammar word missing from the dict fails decoder start
    vocab = {w for w in vocab if w}
    prons = read_pronunciations(vocab)
    missing = sorted(vocab - set(prons))
    vocab = set(prons)
    # drop sentences with undictionaried words: the LM must not predict words the dict lacks
    corpus = [s for s in corpus if all(w in vocab for w in s.split())]
    # every dictionary word gets a unigram, so a domain word no template uses stays reachable
    corpus += sorted(vocab)

    key = hashlib.sha1(("\n".join(corpus) + str(discount_mass)).encode()).hexdigest()[:12]
    if directory is None:
        directory = Path(tempfile.gettempdir()) / f"parsec-speech-{key}"
    directory.mkdir(parents=True, exist_ok=True)
    lm_path = directory / "domain.arpa"
    dict_path = directory / "domain.dict"
    if not lm_path.exists():
        lm = ArpaBoLM(text="\n".join(corpus), add_start=True, discount_mass=discount_mass)
        lm.compute()
        buf = io.StringIO()
        lm.write(buf)
        tmp = lm_path.with_suffix(".tmp")
        tmp.write_text(buf.getvalue(), encoding="utf-8")
        tmp.replace(lm_path)  # atomic: a parallel start never reads half a file
    lines = []
    for w in sorted(prons):
        for i, p in enumerate(prons[w]):
            lines.append(f"{w} {p}" if i == 0 else f"{w}({i + 1}) {p}")
    tmp = dict_path.with_suffix(f".{id(lines)}.tmp")
    tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    tmp.replace(dict_path)
    content = {normalise(w) for w in words.content_words()} & vocab
    return Adaptation(directory, lm_path, dict_path, vocab, prons, content, missing, len(corpus))


_SAFE = re.compile(r"[^a-z' ]")
