"""Suite-wide: tests never read or write the user's caches of feasibility screens (their
presence would change which questions a dialogue asks), and the TUI starts no screen
process; tests that want a screen build one in a temporary directory."""

import os
import tempfile


def pytest_configure(config):
    os.environ["PARSEC_CACHE_DIR"] = tempfile.mkdtemp(prefix="parsec-test-cache-")
    os.environ["PARSEC_NO_SCREEN"] = "1"
