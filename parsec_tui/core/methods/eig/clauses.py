"""Does a clause ask for something or tell what happened? (English's closed classes of
modal words and openers, and WordNet's sense counts for a verb in its base form.) Read by
eig-multi's further clauses and by the evidence, for a value that only describes the failure."""

from __future__ import annotations

from functools import lru_cache

from parsec_tui.core.text import DETERMINERS, OBJECT_PRONOUNS, words


# English's modal and desiderative words (a closed class): a clause with one asks for
# something ("it should stay below", "you need to go around", "better to keep it low")
MODALS = frozenset({"should", "must", "need", "needs", "ought", "better", "please", "shall", "want", "let"})
MODAL_PAIRS = frozenset({("have", "to"), ("has", "to"), ("can", "you"), ("could", "you"), ("would", "you"),
                         ("will", "you"), ("make", "sure"), ("try", "to")})
# discourse words a request may open with before its verb ("just slide it", "then keep it")
OPENERS = frozenset({"just", "then", "so", "also", "and", "now", "but", "ok", "okay", "hey", "oh", "well",
                     "instead", "rather", "next", "time"})


def is_request(text: str, wordnet=None) -> bool:
    """Does the clause ask for something (an imperative, a prohibition, a modal) rather than
    tell what happened ("nearly clipped it", "the trajectory goes over the shelf")? An
    imperative opens with a verb in its base form, as WordNet knows it (a word whose verb
    senses are used more than its noun senses: "stay", "keep", "slide", not "cup"), or, as
    English puts a verb before its object, one that has a verb sense in that form and a
    determiner or an object pronoun next ("place it on the riser", "place the vase there":
    "place" is said more often as a noun). Without WordNet every clause counts as a request
    (the reading before this rule)."""
    tokens = words(text)
    if any(t in MODALS for t in tokens) or any(pair in MODAL_PAIRS for pair in zip(tokens, tokens[1:])):
        return True
    rest = list(tokens)
    while rest and rest[0] in OPENERS:
        rest = rest[1:]
    if not rest:
        return False
    if rest[0] in ("do", "never", "dont", "don"):  # "do not raise it", "never go over it"
        return True
    if wordnet is None:
        return True
    if len(rest) > 1 and (rest[1] in DETERMINERS or rest[1] in OBJECT_PRONOUNS) and _verb_in_base_form(wordnet, rest[0]):
        return True
    return _base_form_verb(wordnet, rest[0])


@lru_cache(maxsize=4096)
def _verb_in_base_form(wordnet, word: str) -> bool:
    try:
        return bool(wordnet.synsets(word, "v")) and wordnet.morphy(word, "v") == word
    except Exception:  # noqa: BLE001 - no WordNet answer: no verb
        return False


@lru_cache(maxsize=4096)  # asked of every quantity's clause in every evidence_from
def _base_form_verb(wordnet, word: str) -> bool:
    try:
        if not wordnet.synsets(word, "v") or wordnet.morphy(word, "v") != word:
            return False
        uses = pos_uses(wordnet, word)
    except Exception:  # noqa: BLE001 - no WordNet answer: read it as a request, as before
        return True
    return uses["v"] > uses["n"] or (uses["v"] == uses["n"] == 0 and not wordnet.synsets(word, "n"))


@lru_cache(maxsize=4096)
def pos_uses(wordnet, word: str) -> dict[str, int]:
    """How often WordNet's SemCor counts saw ``word`` itself used as a noun, verb, adjective
    and adverb ("next": 31 as an adjective, 11 as an adverb). Raises what WordNet raises."""
    return {pos: sum(lemma.count() for s in wordnet.synsets(word, pos) for lemma in s.lemmas()
                     if lemma.name().lower() == word) for pos in ("n", "v", "a", "r")}
