"""The scorer's WordNet store (core/wordnet_store.py): NLTK's answers, read lazily from one
file; a damaged file is a notice and NLTK's reader answers instead, never a crash."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from parsec_tui.core import wordnet_store
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.wordnet_data import load_wordnet
from parsec_tui.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
WORDS = ("cups tilted upright spilled keep far close nearer higher facing smoother geese ran better best "
         "alex hands away over spilling dropped knocked tipped bumped faster slowly above underneath "
         "careful gentle laptop computer child kid mug glass bowl soup shelf face tea hot").split()


@pytest.fixture(scope="module")
def nltk_reader():
    return load_wordnet()


@pytest.fixture(scope="module")
def store(tmp_path_factory, nltk_reader):
    root = wordnet_store.corpus_root()
    assert root is not None, "the checkout's corpus is a folder NLTK reads"
    path = tmp_path_factory.mktemp("store") / "store.sqlite"
    made = wordnet_store.open_store(root, path)
    assert isinstance(made, wordnet_store.WordStore) and path.exists()
    return made


def test_the_whole_lemma_index_and_exception_lists_are_nltks(store, nltk_reader):
    index = nltk_reader._lemma_pos_offset_map
    assert len(index) > 140_000
    different = [form for form, entry in list(index.items())
                 if store._lemma(form) != {p: list(v) for p, v in entry.items()}]
    assert different == []
    for pos in "nvar":
        table = nltk_reader._exception_map[pos]
        assert [f for f, bases in table.items() if store._exceptions(f).get(pos) != bases] == []


def _names(synsets) -> list[str]:
    return sorted(s.name() for s in synsets)


def _lemma_names(lemmas) -> list[tuple[str, str]]:
    return sorted((lemma.synset().name(), lemma.name()) for lemma in lemmas)


def test_every_sampled_synset_has_nltks_relations_counts_and_depth(store, nltk_reader):
    sample = list(nltk_reader.all_synsets())[::23]
    assert len(sample) > 5000
    wrong = []
    for theirs in sample:
        ours = store.synset_from_pos_and_offset(theirs.pos(), theirs.offset())
        same = (ours.name() == theirs.name() and ours.pos() == theirs.pos()
                and ours.max_depth() == theirs.max_depth()
                and all(_names(getattr(ours, r)()) == _names(getattr(theirs, r)())
                        for r in ("hypernyms", "instance_hypernyms", "attributes", "similar_tos", "part_meronyms"))
                and [(lemma.name(), lemma.count()) for lemma in ours.lemmas()]
                == [(lemma.name(), lemma.count()) for lemma in theirs.lemmas()]
                and all(_lemma_names(a.derivationally_related_forms()) == _lemma_names(b.derivationally_related_forms())
                        and _lemma_names(a.pertainyms()) == _lemma_names(b.pertainyms())
                        for a, b in zip(ours.lemmas(), theirs.lemmas())))
        if not same:
            wrong.append(theirs.name())
    assert wrong == []


def test_words_read_as_nltk_reads_them(store, nltk_reader):
    for word in [*WORDS, "Alex", "UPRIGHT", "churches", "aardwolves", "abaci", "hardrock"]:
        assert [s.name() for s in store.synsets(word)] == [s.name() for s in nltk_reader.synsets(word)], word
        assert store.morphy(word) == nltk_reader.morphy(word), word
        for pos in "nvasr":
            assert store._morphy(word.lower(), pos) == nltk_reader._morphy(word.lower(), pos), (word, pos)
            assert [s.name() for s in store.synsets(word, pos)] == [s.name() for s in nltk_reader.synsets(word, pos)]
    assert store.synset("cup.n.01").name() == "cup.n.01"
    with pytest.raises(LookupError):
        store.synset("cup.n.99")
    with pytest.raises(LookupError):
        store.synset("blorpy.n.01")


def _corpus_sentences() -> list[tuple[str, str]]:
    out = []
    for path in sorted((ROOT / "scenarios" / "explanations").glob("*.txt")):
        scenario = path.stem
        for line in path.read_text(encoding="utf-8").splitlines():
            text = line.split("|", 1)[-1].strip()
            if text and not line.startswith("#"):
                out.append((scenario, text))
    return out


def test_the_scorer_gives_nltks_scores_on_every_corpus_sentence(store, nltk_reader):
    sentences = _corpus_sentences()
    assert len(sentences) > 100
    scorers: dict[str, tuple[FeedbackScorer, FeedbackScorer]] = {}
    different = []
    for scenario, text in sentences:
        if scenario not in scorers:
            domain = load_scenario(scenario).domain
            scorers[scenario] = (FeedbackScorer(domain, wordnet=store), FeedbackScorer(domain, wordnet=nltk_reader))
        ours, theirs = scorers[scenario]
        a, b = ours.score(text), theirs.score(text)
        if (a.values, a.evidence, a.unknown, a.phrases) != (b.values, b.evidence, b.unknown, b.phrases):
            different.append((scenario, text))
    assert different == []


def test_a_start_reads_a_few_rows_not_the_whole_index(store):
    fresh = wordnet_store.WordStore(store.path, wordnet_store.source_key(wordnet_store.corpus_root()))
    FeedbackScorer(load_scenario("handoff").domain, wordnet=fresh).score("you spilled the tea, keep the cup upright")
    assert 0 < len(fresh._lemma_rows) < 2_000 and 0 < len(fresh._synsets) < 5_000


def test_a_damaged_store_is_a_notice_and_nltk_answers(tmp_path, store, nltk_reader):
    root = wordnet_store.corpus_root()
    key = wordnet_store.source_key(root)
    path = tmp_path / "store.sqlite"
    path.write_bytes(store.path.read_bytes())
    db = sqlite3.connect(path)
    db.execute("UPDATE meta SET v = ? WHERE k = 'root'", (str(tmp_path),))  # no data files there
    db.execute("UPDATE lemma SET offsets = 'x y' WHERE form = 'mug'")
    db.commit()
    db.close()
    wordnet_store.take_notices()
    damaged = wordnet_store.WordStore(path, key)
    domain = load_scenario("handoff").domain
    ours = FeedbackScorer(domain, wordnet=damaged).score("put the mug down gently")
    theirs = FeedbackScorer(domain, wordnet=nltk_reader).score("put the mug down gently")
    assert (ours.values, ours.evidence) == (theirs.values, theirs.evidence)
    notices = wordnet_store.take_notices()
    assert len(notices) == 1 and "damaged" in notices[0]
    assert not path.exists()  # made again at the next start


def test_a_synset_is_read_from_the_corpus_data_file_at_its_offset(tmp_path, store):
    # the store holds no copy of the data lines (making it cost ~0.3 CPU s more, on the
    # first start's way to its first question): a synset is its corpus line at its offset
    assert "synset" not in {name for (name,) in sqlite3.connect(store.path).execute(
        "SELECT name FROM sqlite_master WHERE type = 'table'")}
    cup = store.synset("cup.n.01")
    line = (wordnet_store.corpus_root() / "data.noun").read_bytes()[cup.offset():].split(b"\n", 1)[0]
    assert line.decode().startswith(f"{cup.offset():08d} ") and " cup " in line.decode()


def test_a_data_line_not_at_its_offset_is_a_notice_and_nltk_answers(tmp_path, store, nltk_reader):
    root = wordnet_store.corpus_root()
    copy = tmp_path / "wordnet"
    copy.mkdir()
    for name in ("data.noun", "data.verb", "data.adj", "data.adv"):
        (copy / name).write_bytes(b"  garbage\n" * 1000 + (root / name).read_bytes())  # every offset moved
    path = tmp_path / "store.sqlite"
    path.write_bytes(store.path.read_bytes())
    db = sqlite3.connect(path)
    db.execute("UPDATE meta SET v = ? WHERE k = 'root'", (str(copy),))
    db.commit()
    db.close()
    wordnet_store.take_notices()
    moved = wordnet_store.WordStore(path, wordnet_store.source_key(root))
    assert [s.name() for s in moved.synsets("mug")] == [s.name() for s in nltk_reader.synsets("mug")]
    notices = wordnet_store.take_notices()
    assert len(notices) == 1 and "damaged" in notices[0]


def test_a_file_that_is_no_store_is_made_again(tmp_path):
    root = wordnet_store.corpus_root()
    path = tmp_path / "store.sqlite"
    path.write_bytes(b"not a database at all" * 100)
    wordnet_store.take_notices()
    made = wordnet_store.open_store(root, path)
    assert isinstance(made, wordnet_store.WordStore)
    assert made.synsets("cup")[0].name() == "cup.n.01"
    notices = wordnet_store.take_notices()
    assert len(notices) == 1 and "cannot be used" in notices[0]


def test_a_store_of_other_corpus_files_is_not_used(tmp_path, store):
    with pytest.raises(wordnet_store.StoreDamaged):
        wordnet_store.WordStore(store.path, "another key")


def test_the_scorer_reads_the_store(monkeypatch, tmp_path):
    from parsec_tui.core import feedback

    monkeypatch.setattr(wordnet_store, "_LOADED", None)
    monkeypatch.setenv("PARSEC_CACHE_DIR", str(tmp_path))
    scorer = feedback.FeedbackScorer(load_scenario("handoff").domain)
    assert isinstance(scorer.wn, wordnet_store.WordStore)
    assert scorer.wn.path.parent == tmp_path / "wordnet"


def test_a_store_in_a_folder_whose_name_looks_like_a_uri_query_is_read(tmp_path, store):
    folder = tmp_path / "cache? #1 100%"
    folder.mkdir()
    path = folder / "store.sqlite"
    path.write_bytes(store.path.read_bytes())
    copy = wordnet_store.WordStore(path, wordnet_store.source_key(wordnet_store.corpus_root()))
    assert copy.synsets("cup")[0].name() == "cup.n.01"
