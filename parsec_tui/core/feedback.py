"""Feedback processing (PARSEC Sec. III-C): score every element of the working
dictionary D = S̄ ∪ P against a user's explanation.

For each word w of the explanation and each element d with exact words E and
similarity words N:   v_d = 1 if w ∈ E  else  sim(w, N),   and v_d is the best over w.

Our choices, measured in ``parsec_tui/evaluation`` (see README, "Feedback scoring"):

* Normalisation: lower case, contractions expanded (``don't`` → ``do not``), possessive
  ``'s`` dropped, punctuation removed, each word compared through its WordNet lemmas
  (``cups`` → ``cup``, ``tilted`` → ``tilt``). Stop words (a standard English list) are
  dropped, except words that the domain itself lists in some E (``me``, ``over``,
  ``above``): the domain's vocabulary outranks a generic list.
* Similarity: Wu-Palmer over the noun/verb hypernym hierarchies, restricted to a word's
  ``max_senses`` most frequent senses, with adjectives and adverbs bridged to nouns
  through WordNet's attribute, derivation and pertainym links (``far`` → ``distance``);
  scores below ``threshold`` count as 0 — raw Wu-Palmer gives unrelated words 0.3–0.6
  against everything, which buries the right node under deep, many-parameter nodes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

from parsec_tui.core.domain import Domain, ParamType, ParamValue

# A standard English stop-word list (the one NLTK ships as corpora/stopwords/english).
STOP_WORDS = frozenset("""
i me my myself we our ours ourselves you you're you've you'll you'd your yours yourself
yourselves he him his himself she she's her hers herself it it's its itself they them their
theirs themselves what which who whom this that that'll these those am is are was were be
been being have has had having do does did doing a an the and but if or because as until
while of at by for with about against between into through during before after above below
to from up down in out on off over under again further then once here there when where why
how all any both each few more most other some such no nor not only own same so than too
very s t can will just don don't should should've now d ll m o re ve y ain aren aren't
couldn couldn't didn didn't doesn doesn't hadn hadn't hasn hasn't haven haven't isn isn't ma
mightn mightn't mustn mustn't needn needn't shan shan't shouldn shouldn't wasn wasn't weren
weren't won won't wouldn wouldn't
""".split())

_CONTRACTIONS = [
    (r"\bcan't\b", "can not"), (r"\bwon't\b", "will not"), (r"\bshan't\b", "shall not"),
    (r"n't\b", " not"), (r"'re\b", " are"), (r"'ve\b", " have"), (r"'ll\b", " will"),
    (r"'d\b", " would"), (r"'m\b", " am"), (r"'s\b", ""), (r"s'(?=\s|$)", "s"),
]


def normalise(text: str) -> list[str]:
    """Lower-case word tokens with contractions expanded and punctuation removed."""
    text = text.lower().replace("’", "'").replace("‘", "'")
    for pattern, repl in _CONTRACTIONS:
        text = re.sub(pattern, repl, text)
    return re.findall(r"[a-z]+", text)


@dataclass(frozen=True)
class ElementScores:
    """v for every element of D, plus what produced it (for explanations in the UI)."""

    explanation: str
    values: dict[str, float]  # element name -> v (types by type name, values by value name)
    evidence: dict[str, str] = field(default_factory=dict)  # element -> the word that scored it
    tokens: tuple[str, ...] = ()
    unknown: tuple[str, ...] = ()  # content words no element recognised

    def __getitem__(self, name: str) -> float:
        return self.values.get(name, 0.0)


class FeedbackScorer:
    """Scores explanations against one domain. WordNet loads once per process."""

    def __init__(self, domain: Domain, *, measure: str = "wup", threshold: float = 0.8,
                 max_senses: int = 3, wordnet=None):
        if measure not in ("wup", "path", "exact"):
            raise ValueError(f"unknown similarity measure '{measure}' (wup, path, exact)")
        self.domain = domain
        self.measure = measure
        self.threshold = threshold
        self.max_senses = max_senses
        self._wn = wordnet
        self._keep = frozenset().union(*(el.exact for el in domain.elements()))
        self._targets: dict[str, list] | None = None
        self._cache: dict[str, ElementScores] = {}

    # ------------------------------------------------------------ WordNet plumbing
    @property
    def wn(self):
        if self._wn is None:
            from parsec_tui.core.wordnet_data import load_wordnet

            self._wn = load_wordnet()
        return self._wn

    def _lemmas(self, word: str) -> set[str]:
        if self.measure == "exact" and self._wn is None:
            return {word, word[:-1]} if word.endswith("s") else {word}
        forms = {word}
        for pos in ("n", "v", "a", "r"):
            forms.update(self.wn._morphy(word, pos))
        return forms

    def _anchors(self, synset) -> tuple:
        """The noun/verb synsets a synset is compared through (adjectives bridge to nouns)."""
        if synset.pos() in ("n", "v"):
            return (synset,)
        out = {synset}
        out.update(synset.attributes())
        out.update(synset.similar_tos())
        for lemma in synset.lemmas():
            for rel in lemma.derivationally_related_forms() + lemma.pertainyms():
                out.add(rel.synset())
        return tuple(out)

    def _target_synsets(self, element: ParamType | ParamValue) -> list:
        found = []
        for name in element.similar:
            if re.search(r"\.[nvasr]\.\d\d$", name):
                try:
                    found.append(self.wn.synset(name))
                except Exception:  # NLTK raises WordNetError or ValueError
                    raise self.domain.similar_error(
                        element.name, f"'{name}' is not a WordNet 3.0 synset; check the sense number "
                                      f"or give the plain word '{name.split('.')[0]}'") from None
            else:
                senses = self.wn.synsets(name)
                if not senses:
                    raise self.domain.similar_error(
                        element.name, f"'{name}' is not a word WordNet knows; check the spelling "
                                      "or move it to 'exact'")
                found.extend(senses[: self.max_senses])
        anchors = []
        for s in found:
            anchors.extend(self._anchors(s))
        return list(dict.fromkeys(anchors))

    @lru_cache(maxsize=None)
    def _word_synsets(self, word: str) -> tuple:
        anchors = []
        for s in self.wn.synsets(word)[: self.max_senses]:
            anchors.extend(self._anchors(s))
        return tuple(dict.fromkeys(anchors))

    @staticmethod
    @lru_cache(maxsize=None)
    def _ancestors(synset) -> dict:
        """Every hypernym of ``synset`` (itself included) -> shortest distance to it."""
        dist = {synset: 0}
        frontier = [synset]
        d = 0
        while frontier:
            d += 1
            nxt = []
            for s in frontier:
                for h in s.hypernyms() + s.instance_hypernyms():
                    if h not in dist:
                        dist[h] = d
                        nxt.append(h)
            frontier = nxt
        return dist

    @staticmethod
    @lru_cache(maxsize=None)
    def _depth(synset) -> int:
        return synset.max_depth() + 1

    def synset_similarity(self, a, b) -> float:
        if a == b:
            return 1.0
        if a.pos() != b.pos() or a.pos() not in ("n", "v"):
            return 0.0
        da, db = self._ancestors(a), self._ancestors(b)
        common = da.keys() & db.keys()
        if not common:
            return 0.0
        if self.measure == "path":
            return 1.0 / (1 + min(da[c] + db[c] for c in common))
        # Wu-Palmer: 2·depth(lcs) / (depth(a) + depth(b)), depths through the subsumer.
        best = 0.0
        for c in common:
            depth = self._depth(c)
            best = max(best, 2.0 * depth / (da[c] + db[c] + 2 * depth))
        return best

    @lru_cache(maxsize=None)
    def word_similarity(self, word: str, element_name: str) -> float:
        """sim(w, N): the best similarity of ``word`` to the element's N synsets."""
        if self._targets is None:
            self._targets = {el.name: self._target_synsets(el) for el in self.domain.elements()}
        targets = self._targets.get(element_name, [])
        best = 0.0
        for s in self._word_synsets(word):
            for t in targets:
                best = max(best, self.synset_similarity(s, t))
                if best >= 1.0:
                    return 1.0
        return best

    # ------------------------------------------------------------ scoring
    def content_words(self, text: str) -> list[str]:
        return [w for w in normalise(text) if w not in STOP_WORDS or w in self._keep]

    def score(self, explanation: str) -> ElementScores:
        """v for every element of D (cached per explanation)."""
        cached = self._cache.get(explanation)
        if cached is not None:
            return cached
        words = self.content_words(explanation)
        values: dict[str, float] = {}
        evidence: dict[str, str] = {}
        recognised: set[str] = set()
        for word in words:
            forms = self._lemmas(word)
            for el in self.domain.elements():
                if forms & el.exact:
                    v = 1.0
                elif self.measure == "exact":
                    v = 0.0
                else:
                    v = max((self.word_similarity(f, el.name) for f in forms), default=0.0)
                    if v < self.threshold:
                        v = 0.0
                if v > 0:
                    recognised.add(word)
                if v > values.get(el.name, 0.0):
                    values[el.name] = v
                    evidence[el.name] = word
        unknown = tuple(w for w in words if w not in recognised and w not in STOP_WORDS)
        result = ElementScores(explanation, values, evidence, tuple(words), unknown)
        self._cache[explanation] = result
        return result
