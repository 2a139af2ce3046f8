"""Finding, building and loading WordNet for NLTK."""

import multiprocessing

import nltk
import pytest

from parsec_tui.core import wordnet_data
from parsec_tui.core.wordnet_data import REQUIRED_FILES, WordNetMissing, build_corpus, ensure_wordnet, load_wordnet


def _child_reads_wordnet():
    wn = load_wordnet()
    inherited = len(wn._data_file_map)
    return inherited, wn.synsets("cup")[0].name()


def test_a_forked_process_reads_wordnet_through_its_own_files():
    # Shared handles share their read position: two forked eval workers seeking in one
    # data file read each other's lines (a synset came back as None).
    wn = load_wordnet()
    wn.synsets("tumbler")  # opens the noun data file in this process
    assert wn._data_file_map
    with multiprocessing.get_context("fork").Pool(1) as pool:
        inherited, name = pool.apply(_child_reads_wordnet)
    assert inherited == 0 and name == "cup.n.01"
    assert wn._data_file_map  # the parent keeps its own


def _debian_copy(folder):
    """A stand-in for /usr/share/wordnet: the file names NLTK needs, one of them a symlink."""
    folder.mkdir()
    for name in REQUIRED_FILES:
        (folder / name).write_text(name)
    (folder / "cntlist.real").write_text("counts")
    (folder / "cntlist").symlink_to(folder / "cntlist.real")
    return folder


def test_the_corpus_is_built_from_real_files_and_replaced_whole(tmp_path):
    source = _debian_copy(tmp_path / "debian")
    target = build_corpus(source, tmp_path / "nltk_data")
    assert target == tmp_path / "nltk_data" / "corpora" / "wordnet"
    assert not (target / "cntlist").is_symlink() and (target / "cntlist").read_text() == "counts"
    assert (target / "lexnames").read_text().startswith("00\tadj.all\t3\n")
    (source / "data.noun").write_text("a newer copy")
    build_corpus(source, tmp_path / "nltk_data")
    assert (target / "data.noun").read_text() == "a newer copy"
    assert [p.name for p in target.parent.iterdir()] == ["wordnet"]  # nothing half-built left


def test_outside_a_checkout_the_first_use_builds_wordnet_in_the_user_data_dir(tmp_path, monkeypatch):
    monkeypatch.setattr(nltk.data, "path", [])  # NLTK finds no WordNet anywhere
    monkeypatch.setattr(wordnet_data, "DEBIAN_WORDNET_DIR", _debian_copy(tmp_path / "debian"))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    ensure_wordnet()
    root = tmp_path / "data" / "parsec-tui" / "nltk_data"
    assert (root / "corpora" / "wordnet" / "lexnames").is_file()
    assert nltk.data.path == [str(root)]


def test_without_debians_files_one_line_names_the_apt_packages(tmp_path, monkeypatch):
    monkeypatch.setattr(nltk.data, "path", [])
    monkeypatch.setattr(wordnet_data, "DEBIAN_WORDNET_DIR", tmp_path / "nothing")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    with pytest.raises(WordNetMissing) as missing:
        ensure_wordnet()
    message = str(missing.value)
    assert "\n" not in message and "apt-get install wordnet-base wordnet-sense-index" in message
    assert not (tmp_path / "data" / "parsec-tui" / "nltk_data" / "corpora").exists()
