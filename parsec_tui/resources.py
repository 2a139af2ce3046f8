"""Where the data that ships with parsec-tui lives: the scenarios and the Drake models.

The repository keeps them in its top-level ``scenarios/`` and ``models/`` folders. A wheel
carries copies inside the package (``parsec_tui/_data/``, the ``force-include`` table in
``pyproject.toml``), found here with ``importlib.resources``; a checkout or an editable
install imports the package from the checkout, which has no such copy, and reads the
top-level folders (hatchling's editable install also leaves a copy in site-packages, beside
the import path, which nothing reads). Every path to shipped data is built here, so no other
code knows which case it is in.
"""

from __future__ import annotations

import os
from functools import cache
from importlib.resources import files
from pathlib import Path


@cache
def data_root() -> Path:
    """The folder holding ``scenarios/`` and ``models/``."""
    # An installed wheel is unpacked on disk, so the package's files are real paths (Drake's
    # parser and the YAML loader need those, not a Traversable).
    packaged = Path(str(files("parsec_tui") / "_data"))
    if (packaged / "scenarios").is_dir():
        return packaged
    return Path(__file__).resolve().parent.parent  # the checkout's root


def import_root() -> Path:
    """The folder this ``parsec_tui`` package is imported from: a child process of ours (the
    speech process) puts it first on its path, so it runs this same code."""
    return Path(__file__).resolve().parent.parent


def scenarios_dir() -> Path:
    """Scenario files, ``domains/`` and ``explanations/``."""
    return data_root() / "scenarios"


def models_dir() -> Path:
    """Model files and the ``package.xml`` that makes ``package://parsec_models/...`` resolve."""
    return data_root() / "models"


def built_data_dir() -> Path:
    """``<user data dir>``: data built on first use outside a checkout (NLTK's WordNet).
    Here so that the core, which builds it, never looks up a user's directories itself."""
    from platformdirs import user_data_dir  # lazy: only a first use outside a checkout needs it

    return Path(user_data_dir("parsec-tui"))


def cache_root() -> Path:
    """``$PARSEC_CACHE_DIR`` when set, else ``<user cache dir>``: derived data that only saves
    time (start-up indexes); the core's caches are kept under it without a user lookup of their own."""
    override = os.environ.get("PARSEC_CACHE_DIR")
    if override:
        return Path(override)
    from platformdirs import user_cache_dir  # lazy, as above

    return Path(user_cache_dir("parsec-tui"))
