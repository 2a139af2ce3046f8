"""Finding, building and loading WordNet for NLTK."""

import multiprocessing

from parsec_tui.core.wordnet_data import load_wordnet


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
