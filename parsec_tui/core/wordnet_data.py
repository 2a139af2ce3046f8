"""Locating, building and loading WordNet 3.0 for NLTK without NLTK's downloader.

NLTK's downloader cannot reach its host on our machines, so the data comes from
Debian's ``wordnet-base`` and ``wordnet-sense-index`` packages (Princeton WordNet 3.0,
installed under ``/usr/share/wordnet``). NLTK's reader needs two things Debian lacks:
real files rather than symlinks, and a ``lexnames`` file (its contents are fixed by the
WordNet 3.0 format, documented in the ``lexnames(5WN)`` man page, so they live here).

In a checkout, set-up (``python -m parsec_tui.core.wordnet_data --install``) copies the
corpus into ``<venv>/nltk_data/corpora/wordnet``, which is on NLTK's default search path.
Anywhere else (a wheel installed with pipx, uv or pip) the first use builds it in the user
data dir (``~/.local/share/parsec-tui/nltk_data``), which needs no write access to the install.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from parsec_tui.errors import WordNetMissing
from parsec_tui.resources import built_data_dir

DEBIAN_WORDNET_DIR = Path("/usr/share/wordnet")

# The 45 lexicographer files of WordNet 3.0 (lexnames(5WN)), with the syntactic
# category NLTK expects in the third column (1 noun, 2 verb, 3 adjective, 4 adverb).
LEXNAMES = (
    "adj.all adj.pert adv.all noun.Tops noun.act noun.animal noun.artifact "
    "noun.attribute noun.body noun.cognition noun.communication noun.event "
    "noun.feeling noun.food noun.group noun.location noun.motive noun.object "
    "noun.person noun.phenomenon noun.plant noun.possession noun.process "
    "noun.quantity noun.relation noun.shape noun.state noun.substance noun.time "
    "verb.body verb.change verb.cognition verb.communication verb.competition "
    "verb.consumption verb.contact verb.creation verb.emotion verb.motion "
    "verb.perception verb.possession verb.social verb.stative verb.weather adj.ppl"
).split()
_CATEGORY = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}

REQUIRED_FILES = [
    f"{kind}.{pos}" for kind in ("data", "index") for pos in ("noun", "verb", "adj", "adv")
] + [f"{pos}.exc" for pos in ("noun", "verb", "adj", "adv")]

APT_PACKAGES = "wordnet-base wordnet-sense-index"
INSTALL_HINT = (
    f"WordNet 3.0 was not found: install Debian's copy with 'sudo apt-get install {APT_PACKAGES}' "
    "(parsec-tui builds NLTK's from it on first use; in a checkout 'make setup' does both)"
)


def lexnames_text() -> str:
    return "".join(
        f"{i:02d}\t{name}\t{_CATEGORY[name.split('.')[0]]}\n" for i, name in enumerate(LEXNAMES)
    )


def default_install_root() -> Path:
    """``<sys.prefix>/nltk_data``: NLTK searches it by default, and it lives in our venv."""
    return Path(sys.prefix) / "nltk_data"


def user_install_root() -> Path:
    """``<user data dir>/nltk_data``: where the first use builds WordNet outside a checkout."""
    return built_data_dir() / "nltk_data"


def build_corpus(source: Path = DEBIAN_WORDNET_DIR, root: Path | None = None) -> Path:
    """Copy Debian's WordNet into ``root/corpora/wordnet`` in the layout NLTK reads."""
    root = root or default_install_root()
    missing = [f for f in REQUIRED_FILES if not (source / f).is_file()]
    if missing:
        raise WordNetMissing(f"{source} lacks {', '.join(missing)}; {INSTALL_HINT}")
    target = root / "corpora" / "wordnet"
    target.parent.mkdir(parents=True, exist_ok=True)
    # Built beside the target and renamed into place, so a process that starts reading (eval's
    # workers, a second TUI) never sees a half-copied corpus.
    staging = Path(tempfile.mkdtemp(prefix=".wordnet-", dir=target.parent))
    try:
        for path in source.iterdir():
            if path.is_file():
                # copyfile follows symlinks and writes a real file: NLTK refuses symlinks.
                shutil.copyfile(path.resolve(), staging / path.name)
        (staging / "lexnames").write_text(lexnames_text())
        if target.is_dir():  # a rebuild (--force) replaces the old copy
            shutil.rmtree(target)
        try:
            os.rename(staging, target)
        except OSError:  # another process has just put its copy there: use that one
            if not target.is_dir():
                raise
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return target


def _nltk_has_wordnet() -> bool:
    from parsec_tui.core.wordnet_index import import_nltk

    nltk = import_nltk()

    try:
        nltk.data.find("corpora/wordnet")
        return True
    except LookupError:
        try:
            nltk.data.find("corpora/wordnet.zip")
            return True
        except LookupError:
            return False


def _search(root: Path) -> None:
    from parsec_tui.core.wordnet_index import import_nltk

    nltk = import_nltk()

    if str(root) not in nltk.data.path:
        nltk.data.path.append(str(root))


def ensure_wordnet(root: Path | None = None) -> None:
    """Make WordNet findable by NLTK, building it from Debian's copy into ``root`` (default:
    the user data dir) when NLTK finds none."""
    root = root or user_install_root()
    _search(root)
    if _nltk_has_wordnet():
        return
    if all((DEBIAN_WORDNET_DIR / f).is_file() for f in REQUIRED_FILES):
        build_corpus(DEBIAN_WORDNET_DIR, root)
        return
    raise WordNetMissing(INSTALL_HINT)


_WORDNET = None


def _own_files_after_fork() -> None:
    """A forked child shares its parent's open files *and their read positions*: NLTK reads a
    synset by seek + readline, so two processes reading one data file at once (eval's workers)
    read each other's lines and get None for a synset. The child opens its own."""
    if _WORDNET is not None:
        _WORDNET._data_file_map = {}


def load_wordnet():
    """The NLTK WordNet reader, loaded once per process: ``wordnet_index``'s reader on the
    corpus NLTK finds (its parsed indexes cached on disk), or NLTK's own for a zipped one."""
    global _WORDNET
    if _WORDNET is None:
        ensure_wordnet()
        import nltk

        try:
            root = nltk.data.find("corpora/wordnet")
        except LookupError:
            root = None
        if isinstance(root, nltk.data.FileSystemPathPointer) and Path(root.path).is_dir():
            from parsec_tui.core.wordnet_index import open_wordnet

            _WORDNET = open_wordnet(root.path)
        else:  # a zipped corpus: NLTK's reader reads it in place
            from nltk.corpus import wordnet

            wordnet.ensure_loaded()
            _WORDNET = wordnet
        os.register_at_fork(after_in_child=_own_files_after_fork)
    return _WORDNET


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--install", action="store_true", help="build the corpus if missing")
    parser.add_argument("--force", action="store_true", help="rebuild even if NLTK finds one")
    args = parser.parse_args(argv)
    try:
        if args.force:
            print(f"WordNet copied to {build_corpus()}")
        elif args.install:
            ensure_wordnet(default_install_root())
        t0 = time.perf_counter()
        wn = load_wordnet()
        print(f"WordNet {wn.get_version()} loaded in {time.perf_counter() - t0:.2f} s")
    except WordNetMissing as exc:
        print(exc, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
