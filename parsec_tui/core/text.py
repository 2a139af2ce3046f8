"""English text, in one place: the one contractions table, the word tokeniser, and the
closed-class word lists (stop words, negators, pronouns, possessives, determiners,
function words).

These are grammar, not vocabulary tuned to a corpus: a closed class does not grow with
the domain. Each list says who reads it.
"""

from __future__ import annotations

import re

# The one contractions table (applied in order, on lower-cased text): negations first
# (with or without the apostrophe people skip when they type fast: "dont"), then the
# other clitics. A possessive "'s" is dropped ("alex's arm" -> "alex arm").
CONTRACTIONS: list[tuple[re.Pattern[str], str]] = [
    (re.compile(r"\b(do|does|did|is|are|was|were|have|has|had|would|should|could|must|need)n'?t\b"),
     r"\1 not"),
    (re.compile(r"\bcan'?t\b"), "can not"), (re.compile(r"\bcannot\b"), "can not"),
    (re.compile(r"\bwon'?t\b"), "will not"), (re.compile(r"\bshan't\b"), "shall not"),
    (re.compile(r"\bain'?t\b"), "is not"),
    (re.compile(r"n't\b"), " not"),
    (re.compile(r"\bdunno\b"), "do not know"), (re.compile(r"\bidk\b"), "i do not know"),
    (re.compile(r"'re\b"), " are"), (re.compile(r"'ve\b"), " have"), (re.compile(r"'ll\b"), " will"),
    (re.compile(r"'d\b"), " would"), (re.compile(r"'m\b"), " am"),
    (re.compile(r"'s\b"), ""), (re.compile(r"s'(?=\s|$)"), "s"),
]


def expand_contractions(text: str) -> str:
    """Lower case, typographic apostrophes made plain, contractions expanded."""
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'").strip()
    for pattern, replacement in CONTRACTIONS:
        text = pattern.sub(replacement, text)
    return text


def words(text: str) -> list[str]:
    """Lower-case word tokens, contractions expanded, punctuation and digits removed."""
    return re.findall(r"[a-z]+", expand_contractions(text))


# A standard English stop-word list (the one NLTK ships as corpora/stopwords/english),
# copied because NLTK's downloader cannot be reached and Debian does not ship it.
# Read by feedback scoring (III-C), which keeps a stop word that the domain lists.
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

# Words that negate what follows: the answer reader's polarity scope ("not wrong") and
# the quantity reader's flipped bounds ("no closer than").
NEGATORS = frozenset({"not", "never", "no", "n't", "without", "hardly", "nothing"})

PERSONAL_PRONOUNS = frozenset({
    "i", "me", "my", "mine", "myself", "you", "your", "yours", "yourself", "he", "him", "his",
    "she", "her", "hers", "it", "its", "itself", "we", "us", "our", "they", "them", "their",
    "someone", "somebody"})
POSSESSIVES = frozenset({"my", "your", "his", "her", "its", "our", "their"})
OBJECT_PRONOUNS = frozenset({"it", "me", "him", "them", "us", "you"})
DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "each", "every"}) | POSSESSIVES

# Function words and discourse fillers: neither polarity nor content in an answer
# (the answer reader's "what is left names something" test).
FUNCTION_WORDS = frozenset("""
a an the this that these those it its is are was were be been being am i me my mine
you your yours we our us he she they them his her their of to in on at by for with from
as and or but so then than too very just also please well oh ah um uh er like actually
meant mean said say saying should would could can will shall may might must do does did
have has had having there here what which who whom when where why how one ones thing
some any all more most much many really quite let thanks
thank wait sorry hey ok okay instead rather about again still now yet go ahead
least most than within under over below above minimum maximum max min tops make keep
""".split())


def quoted(text: str, limit: int = 60) -> str:
    """``text`` as a message may echo it: one line, at most ``limit`` characters (an
    answer of 100 KB is not printed back whole)."""
    flat = " ".join(text.split())
    return flat if len(flat) <= limit else flat[:limit - 1].rstrip() + "…"


# Where a text breaks, in one place: which punctuation and conjunctions end what. Each
# reader cuts at its own grain, so each has its own set, built from these:
CLAUSE_PUNCTUATION = ",;:.!?\u2013\u2014"  # ends every clause below (and a phrase)
COORDINATORS = ("and", "but", "so")  # join two clauses: every clause reader below ends at them


def _any_word(conjunctions) -> str:
    return r"\b(?:" + "|".join(conjunctions) + r")\b"


# The clauses whose words a fix in force explains (eig.evidence.explained_by): coordinated
# ones ("you tipped the mug and came way too close"), also after "then", "also", "plus" or
# a spaced dash; a when-clause stays with the clause it belongs to.
EXPLAINED_CLAUSE_BREAK = re.compile(
    f"[{CLAUSE_PUNCTUATION}]|\\s-\\s|" + _any_word(COORDINATORS + ("then", "also", "plus")), re.I)
# A quantity's clause (eig.evidence.described_quantities: does it tell what happened or ask):
# a subordinate clause is one of its own too ("... because it was up around half a metre").
QUANTITY_CLAUSE_BREAK = re.compile(
    f"[{CLAUSE_PUNCTUATION}]|" + _any_word(COORDINATORS + ("because", "while", "when", "whenever", "if")), re.I)
# A clause that says when (eig.evidence.circumstance_positions): from one of English's
# subordinators of time (a closed class: "when you hand it to Sam", "while someone is that
# close", "before you let go of it", "until I take it"; "as", "if" and "since" also compare,
# suppose or give reasons) to punctuation or
# to a coordinator, "because" or "then".
TIME_SUBORDINATORS = ("when", "whenever", "while", "before", "after", "until", "till")
CIRCUMSTANCE = re.compile(_any_word(TIME_SUBORDINATORS)
                          + f"[^{CLAUSE_PUNCTUATION}]*", re.I)
CIRCUMSTANCE_END = re.compile(_any_word(COORDINATORS + ("because", "then")), re.I)
# A further request after the first (eig.further_clauses): only "and" (with or without a
# comma before it), "and also", "as well as", "also", "plus" and ";" start one; "but", "so"
# and a comma join a reason or a contrast to the same request.
FURTHER_REQUEST_BREAK = re.compile(
    r"\s*(?:;|\band also\b|\bas well as\b|\balso\b|\bplus\b|,?\s*\band\b)\s*", re.I)
# The words that may bound a quantity are in its own phrase (quantities: "no more than 30
# cm"), not across it ("bring the bottle over, a quarter metre a second is plenty": "over"
# is the verb's particle, no minimum): punctuation and brackets end it, a conjunction does not.
PHRASE_BREAK = re.compile(f"[{CLAUSE_PUNCTUATION}()]")
# Tokens a negation's reach and a locating phrase end at (eig.evidence: "don't rush, and
# keep it over the bowl"; "the child standing by the table and ..."): the coordinators,
# "or", "then", "because", "while", and the words that start a contrast or a restriction.
CLAUSE_WORDS = frozenset(COORDINATORS + ("or", "then", "because", "while", "instead", "just", "only"))
# Tokens an answer's polarity scope ends at (answers: "no, but ...", "yes, rather than ..."):
# punctuation and the words of a contrast.
ANSWER_SCOPE_BREAK = frozenset({",", ";", ".", "!", "?", "but", "rather", "instead"})

# Longer than this, an explanation is no account of one failure but a document: it is
# refused with a message rather than scored and questioned for minutes.
MAX_EXPLANATION_CHARS = 600
MAX_EXPLANATION_SENTENCES = 5
MAX_ANSWER_CHARS = 300  # an answer is a few words; a correction a short sentence


def sentences(text: str) -> list[str]:
    """The sentences of ``text`` (split at . ! ? and line breaks), those with a word."""
    return [s for s in re.split(r"[.!?]+(?:\s|$)|\n+", text) if re.search(r"[A-Za-z0-9]", s)]


def explanation_problem(text: str) -> str | None:
    """Why ``text`` is too long to be one explanation, in words; None when it is fine."""
    n_chars, n_sentences = len(text.strip()), len(sentences(text))
    if n_chars <= MAX_EXPLANATION_CHARS and n_sentences <= MAX_EXPLANATION_SENTENCES:
        return None
    size = (f"{n_sentences} sentences" if n_sentences > MAX_EXPLANATION_SENTENCES
            else f"{n_chars:,} characters")
    return (f"That explanation is too long for me ({size}); say in one or two sentences what "
            "went wrong, e.g. \"you spilled the cup\" or \"stay farther from me\".")


def edit_distance(a: str, b: str, limit: int) -> int:
    """Optimal-string-alignment distance (a transposition counts one), capped at limit+1."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    previous2, previous = None, list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i] + [0] * len(b)
        for j, cb in enumerate(b, 1):
            current[j] = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb))
            if previous2 is not None and i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                current[j] = min(current[j], previous2[j - 2] + 1)
        previous2, previous = previous, current
    return min(previous[-1], limit + 1)
