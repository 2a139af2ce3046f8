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

from parsec_tui.core.domain import ConstraintFunction, Domain, ParamType, ParamValue
from parsec_tui.core import text
from parsec_tui.core.pronunciations import pronounced
from parsec_tui.core.text import STOP_WORDS

# Determiners a phrase match may step over, in the explanation or in the phrase: "held at
# *an* arm's length" says "at arm's length", "*the* wrong side up" says "wrong side up".
PHRASE_GAPS = frozenset("a an the my your his her its our their this that".split())


@dataclass(frozen=True)
class ElementScores:
    """v for every element of D, plus what produced it (for explanations in the UI)."""

    explanation: str
    values: dict[str, float]  # element name -> v (types by type name, values by value name)
    evidence: dict[str, str] = field(default_factory=dict)  # element -> the word or phrase that scored it
    tokens: tuple[str, ...] = ()  # content words outside matched phrases
    unknown: tuple[str, ...] = ()  # content words no element recognised
    phrases: tuple[str, ...] = ()  # domain phrases found in the explanation

    def __getitem__(self, name: str) -> float:
        return self.values.get(name, 0.0)


# How a word's similarities become element scores (README, "Feedback scoring"):
#   all   every element scores its best similarity to any word (the paper's formula read
#         literally: "cup" gives the plate 0.95 and the bowl 0.93);
#   best  a word supports only the element(s) it names best, over all of D (ties kept):
#         "cup" scores the cup, not every vessel; "person" scores both the type and Alex
#         (both 1.0); a value's v comes only from the words that chose it;
#   kind  like best, but types and values choose separately ("cup" also scores objects).
ASSIGNMENTS = ("all", "best", "kind")
_TIE = 1e-9


class FeedbackScorer:
    """Scores explanations against one domain. WordNet loads once per process."""

    def __init__(self, domain: Domain, *, measure: str = "wup", threshold: float = 0.8,
                 max_senses: int = 3, assign: str = "kind", phrases: bool = True,
                 sense_order: str = "frequency", things_as_nouns: bool = True, wordnet=None):
        if measure not in ("wup", "path", "exact"):
            raise ValueError(f"unknown similarity measure '{measure}' (wup, path, exact)")
        if assign not in ASSIGNMENTS:
            raise ValueError(f"unknown assignment '{assign}' ({', '.join(ASSIGNMENTS)})")
        self.domain = domain
        self.measure = measure
        self.threshold = threshold
        self.max_senses = max_senses
        self.assign = assign
        self.use_phrases = phrases
        if sense_order not in ("frequency", "wordnet"):
            raise ValueError(f"unknown sense order '{sense_order}' (frequency, wordnet)")
        self.sense_order = sense_order
        self.things_as_nouns = things_as_nouns
        self._wn = wordnet
        # E entries of one word match words; entries of several ("keep clear of") are
        # phrases, matched first. Both are read through the same normalisation as text.
        self._exact: dict[str, frozenset[str]] = {}
        self._phrases: dict[tuple[str, ...], list[str]] = {}
        for el in domain.elements():
            single = set()
            for entry in el.exact:
                # WordNet writes a possessive slot as "one's" ("keep one's distance"): in
                # the text it is "my", "your", ... or nothing, which the match steps over
                words = tuple(text.words(re.sub(r"\bone's\s", "", entry)))
                if len(words) == 1:
                    single.add(words[0])
                elif words:
                    self._phrases.setdefault(words, []).append(el.name)
            self._exact[el.name] = frozenset(single)
        self._keep = frozenset().union(*self._exact.values())
        self._lifted = frozenset(t.name for t in domain.types.values() if t.lifted)
        self._targets: dict[str, list] | None = None
        self._cache: dict[str, ElementScores] = {}
        self._function_targets: dict[str, list] = {}
        self._function_cache: dict[tuple[str, str], float] = {}
        self._forms_cache: dict[str, frozenset[str]] = {}
        self._top_cache: dict[str, tuple] = {}
        self._spelling_cache: dict[str, str | None] = {}

    # ------------------------------------------------------------ WordNet plumbing
    @property
    def wn(self):
        """WordNet as the scorer reads it: ``wordnet_store``'s file, read lazily (NLTK's reader
        when there is no store to read)."""
        if self._wn is None:
            from parsec_tui.core.wordnet_store import load_words

            self._wn = load_words()
        return self._wn

    def lemmas(self, word: str, pos: str = "nvar") -> set[str]:
        """``word`` and its WordNet base forms in the parts of speech ``pos``."""
        if self.measure == "exact" and self._wn is None:
            return {word, word[:-1]} if word.endswith("s") else {word}
        forms = {word}
        for p in pos:
            forms.update(self.wn._morphy(word, p))
        return forms

    def _senses(self, word: str) -> list:
        """The word's senses, most frequent first. WordNet lists all noun senses before any
        verb sense, so its order would read "hold" and "tilt" as nouns; SemCor's counts
        (ties in WordNet's order) put "hold the cup" with holding."""
        senses = self.wn.synsets(word)
        if self.sense_order == "wordnet":
            return senses
        def uses(s) -> int:
            return sum(lemma.count() for lemma in s.lemmas() if lemma.name().lower() == word)
        return sorted(senses, key=lambda s: -uses(s))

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

    def target_synsets(self, element: ParamType | ParamValue | ConstraintFunction) -> list:
        """The synsets an element's ``similar`` words stand for (what a word is compared with)."""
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
                found.extend(self._senses(name)[: self.max_senses])
        anchors = []
        for s in found:
            anchors.extend(self._anchors(s))
        return list(dict.fromkeys(anchors))

    def check_words(self) -> None:
        """Raise the FileError of the first ``similar`` word WordNet lacks, for every element
        and function: ``check`` runs it before planning, so an author's misspelt sense is
        named at once rather than when a dialogue first needs WordNet for it."""
        for element in [*self.domain.elements(), *self.domain.functions]:
            self.target_synsets(element)

    @lru_cache(maxsize=None)
    def word_synsets(self, word: str) -> tuple:
        """The synsets ``word`` is compared through (its most frequent senses)."""
        anchors = []
        for s in self._senses(word)[: self.max_senses]:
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
            self._targets = {el.name: self.target_synsets(el) for el in self.domain.elements()}
        targets = self._targets.get(element_name, [])
        best = 0.0
        for s in self.word_synsets(word):
            for t in targets:
                best = max(best, self.synset_similarity(s, t))
                if best >= 1.0:
                    return 1.0
        return best

    def function_similarity(self, function: ConstraintFunction, word: str) -> float:
        """v of ``word`` for a constraint function's own exact/similar words (the domain's
        ``functions[].exact/similar``): 1 for an exact word, else the best similarity to
        its synsets when it reaches ``threshold``, else 0. Cached per function and word."""
        key = (function.variant, word)
        cached = self._function_cache.get(key)
        if cached is not None:
            return cached
        forms = self.lemmas(word)
        if forms & function.exact:
            v = 1.0
        elif self.measure == "exact" or not function.similar:
            v = 0.0
        else:
            targets = self._function_targets.get(function.variant)
            if targets is None:
                targets = self._function_targets[function.variant] = self.target_synsets(function)
            v = 0.0
            for form in forms:
                for s in self.word_synsets(form):
                    for t in targets:
                        v = max(v, self.synset_similarity(s, t))
            if v < self.threshold:
                v = 0.0
        self._function_cache[key] = v
        return v

    # ------------------------------------------------------------ scoring
    def content_words(self, sentence: str) -> list[str]:
        return [w for w in text.words(sentence) if w not in STOP_WORDS or w in self._keep]

    def _forms(self, word: str) -> frozenset[str]:
        forms = self._forms_cache.get(word)
        if forms is None:
            forms = self._forms_cache[word] = frozenset(self.lemmas(word))
        return forms

    def _same_word(self, a: str, b: str) -> bool:
        return a == b or bool(self._forms(a) & self._forms(b))

    def find_phrases(self, tokens: list[str]) -> list[tuple[int, int, tuple[str, ...]]]:
        """The domain phrases in ``tokens``, longest first, left to right, not overlapping:
        (start, end, phrase). Words match through their lemmas ("kept clear of")."""
        found = []
        i = 0
        while i < len(tokens):
            best = None
            for phrase in self._phrases:
                end = self._match_phrase(tokens, i, phrase)
                if end is not None and end > i and (best is None or end > best[1]):
                    best = (i, end, phrase)
            if best is None:
                i += 1
                continue
            found.append(best)
            i = best[1]
        return found

    def _match_phrase(self, tokens: list[str], start: int, phrase: tuple[str, ...]) -> int | None:
        """Where ``phrase`` ends when it starts at ``tokens[start]``, or None."""
        k = start
        for j, part in enumerate(phrase):
            while j > 0 and k < len(tokens) and tokens[k] in PHRASE_GAPS \
                    and not self._same_word(part, tokens[k]):
                k += 1
            if k < len(tokens) and self._same_word(part, tokens[k]):
                k += 1
            elif part not in PHRASE_GAPS:
                return None
        return k

    def word_scores(self, word: str) -> dict[str, float]:
        """v of every element for one word (exact 1, else thresholded similarity), before
        the assignment rule."""
        forms = self.lemmas(word)
        # A thing is named by a noun: "cups" is the cup, but "facing" (the verb "face") is
        # not Alex's face. Quantities are said in every part of speech ("tilted", "nearer").
        noun_forms = self.lemmas(word, "n") if self.things_as_nouns else forms
        out = {}
        for el in self.domain.elements():
            thing = el.name not in self._lifted
            forms_el = noun_forms if thing else forms
            if forms_el & self._exact[el.name]:
                v = 1.0
            elif self.measure == "exact":
                continue
            elif self.sense_order == "frequency":
                v = self._reading_similarity(word, el.name, nouns_only=thing and self.things_as_nouns)
            else:
                v = max((self.word_similarity(f, el.name) for f in forms_el), default=0.0)
            if v < self.threshold:
                continue
            out[el.name] = v
        if self.measure != "exact" and self.things_as_nouns and 1.0 not in out.values():
            for name in self._parts_named(word):
                out[name] = 1.0
        return out

    def _parts_named(self, word: str) -> list[str]:
        """The things ``word`` names as a whole named for its part: a noun no element has as
        its word, one of whose most frequent senses has, by WordNet, a part that is a thing's
        sense ("aim for the bookcase" in a scene whose shelf is a shelf.n.01, the bookcase's
        part): in the scene the part is where the whole is. The part is then said as surely
        as its own word says it, above what a sibling of the whole gets by Wu-Palmer (the
        table, furniture as the bookcase is). Only a thing's own sense counts (its first
        ``similar``), and a part the domain has a whole for is named as that whole."""
        if self._targets is None:
            self._targets = {el.name: self.target_synsets(el) for el in self.domain.elements()}
        parts = set()
        for synset in self.top_senses(word):
            if synset.pos() == "n":  # a WordNet reader without meronyms reads no part
                parts.update(getattr(synset, "part_meronyms", list)())
        if not parts:
            return []
        out = []
        for el in self.domain.elements():
            # the sense the thing is (its first ``similar``), not one it resembles (the robot
            # arm is a robot.n.01 before it is a human arm.n.01)
            if el.name in self._lifted or not parts & set(self._targets.get(el.name, [])[:1]):
                continue
            # a part the domain gives a whole of is named with that whole ("my body": Alex,
            # whose head and hands are the body's parts)
            whole = getattr(el, "part_of", None)
            name = whole if whole is not None and whole in self._exact else el.name
            if name not in out:
                out.append(name)
        return out

    def top_senses(self, word: str) -> tuple:
        """The word's ``max_senses`` most frequent senses over all its readings: each base
        form in its own part of speech ("facing" is the noun "facing" or the verb "face",
        never the noun "face"), ranked by SemCor's count of that form in the sense, ties in
        WordNet's order. "smoother" is then the adjective, not the noun (a smoothing tool)."""
        cached = self._top_cache.get(word)
        if cached is not None:
            return cached
        ranked, seen = [], set()
        for pos in ("n", "v", "a", "r"):
            for base in dict.fromkeys(self.wn._morphy(word, pos)):
                for synset in self.wn.synsets(base, pos):
                    if synset in seen:
                        continue
                    seen.add(synset)
                    uses = sum(lemma.count() for lemma in synset.lemmas() if lemma.name().lower() == base)
                    ranked.append((-uses, len(ranked), synset))
        top = tuple(s for _, _, s in sorted(ranked)[: self.max_senses])
        self._top_cache[word] = top
        return top

    def _reading_similarity(self, word: str, element_name: str, nouns_only: bool) -> float:
        if self._targets is None:
            self._targets = {el.name: self.target_synsets(el) for el in self.domain.elements()}
        targets = self._targets.get(element_name, [])
        anchors = []
        for synset in self.top_senses(word):
            if nouns_only and synset.pos() != "n":
                continue
            anchors.extend(self._anchors(synset))
        best = 0.0
        for a in dict.fromkeys(anchors):
            for t in targets:
                best = max(best, self.synset_similarity(a, t))
                if best >= 1.0:
                    return 1.0
        return best

    def _chosen(self, sims: dict[str, float]) -> dict[str, float]:
        """The elements a word supports under the assignment rule."""
        if self.assign == "all" or not sims:
            return sims
        if self.assign == "best":
            pools = [sims]
        else:  # kind: discrete types choose apart from values (lifted types are values)
            types = {e: v for e, v in sims.items() if e in self.domain.types and e not in self._lifted}
            pools = [types, {e: v for e, v in sims.items() if e not in types}]
        out = {}
        for pool in pools:
            if pool:
                top = max(pool.values())
                out.update({e: v for e, v in pool.items() if v >= top - _TIE})
        return out

    # ------------------------------------------------------------ spelling
    def respell(self, explanation: str) -> str:
        """``explanation`` with each misspelt domain word in the domain's spelling
        (``respelt``): "keep it away from my fone" -> "... my phone". Word for word, so
        token positions stay as they were."""
        return re.sub(r"[A-Za-z]+", lambda m: self.respelt(m.group(0).lower()) or m.group(0), explanation)

    def respelt(self, word: str) -> str | None:
        """The domain word ``word`` misspells, or None. A misspelling is no word WordNet
        knows, and no stop word, that is near one domain element's words only: spelt by its
        sound (the CMU pronouncing dictionary says it as a domain word: "fone" as "phone",
        "kidd" as "kid"), or, when the CMU dictionary does not know it either,
        typed (the same first letter and one edit away, two from 9 letters, as a unit's
        typo in ``quantities``: "sponeg", "laptp"); a name and an "s" is its genitive
        ("Alexs laptop" -> "alex's laptop": plurals are WordNet's). A stop word the domain does not list that
        is as near ("teh": "the", not "tea"), or words of two elements, leave it as it is."""
        cached = self._spelling_cache.get(word)
        if cached is not None or word in self._spelling_cache:
            return cached
        fixed = None
        if word not in STOP_WORDS and word not in self._keep and len(word) > 1 and not self._english(word):
            targets = self._keep | STOP_WORDS
            said = pronounced(word)
            if said is not None:
                near = [w for w in targets if said & (pronounced(w) or frozenset())]
            else:
                near = [w for w in targets if _typo_of(word, w)]
            named = {frozenset(e for e, words in self._exact.items() if w in words) for w in near}
            if near and not set(near) & (STOP_WORDS - self._keep) and len(named) == 1:
                fixed = min(near)
                if word == fixed + "s":  # a genitive with no apostrophe ("Alexs laptop") is said as one
                    fixed += "'s"
        self._spelling_cache[word] = fixed
        return fixed

    def _english(self, word: str) -> bool:
        try:
            return bool(self.wn.synsets(word)) or any(self.wn._morphy(word, p) for p in "nvar")
        except Exception:  # noqa: BLE001 - no WordNet: every word counts as English (no respelling)
            return True

    def score(self, explanation: str) -> ElementScores:
        """v for every element of D (cached per explanation); misspelt domain words are read
        in their spelling (``respell``)."""
        cached = self._cache.get(explanation)
        if cached is not None:
            return cached
        tokens = text.words(self.respell(explanation))
        units: list[tuple[str, dict[str, float]]] = []  # (word or phrase, element -> v)
        covered: set[int] = set()
        phrases = self.find_phrases(tokens) if self.use_phrases and self._phrases else []
        for start, end, phrase in phrases:
            covered.update(range(start, end))
            units.append((" ".join(phrase), {e: 1.0 for e in self._phrases[phrase]}))
        words = [w for i, w in enumerate(tokens)
                 if i not in covered and (w not in STOP_WORDS or w in self._keep)]
        for word in words:
            units.append((word, self.word_scores(word)))
        values: dict[str, float] = {}
        evidence: dict[str, str] = {}
        recognised: set[str] = set()
        for unit, sims in units:
            if sims:
                recognised.add(unit)
            for name, v in self._chosen(sims).items():
                if v > values.get(name, 0.0):
                    values[name] = v
                    evidence[name] = unit
        unknown = tuple(w for w in words if w not in recognised and w not in STOP_WORDS)
        result = ElementScores(explanation, values, evidence, tuple(words), unknown,
                               tuple(" ".join(p) for _, _, p in phrases))
        self._cache[explanation] = result
        return result


@lru_cache(maxsize=65536)
def _typo_of(word: str, target: str) -> bool:
    """Is ``word`` a typo of ``target``: the same first letter, one edit away (two from 9 letters)?"""
    limit = 2 if len(word) >= 9 else 1
    return word != target and word[0] == target[0] and text.edit_distance(word, target, limit) <= limit
