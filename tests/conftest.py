"""Suite-wide: tests never read or write the user's caches of feasibility screens (their
presence would change which questions a dialogue asks), and the TUI starts no screen
process; tests that want a screen build one in a temporary directory.

No test depends on how fast the machine is: planning gets a generous budget (a busy CI
machine must not turn a solve into a time-out; the time-out path itself is tested with a
fake clock), and waits are deadlines for detecting a hang, never speed checks."""

import os
import tempfile


def pytest_configure(config):
    os.environ["PARSEC_CACHE_DIR"] = tempfile.mkdtemp(prefix="parsec-test-cache-")
    os.environ["PARSEC_NO_SCREEN"] = "1"
    os.environ.setdefault("PARSEC_PLAN_TIMEOUT_S", "300")
