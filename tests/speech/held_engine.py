"""An engine for tests that holds its decode until told to go on (built in the speech process).

``PARSEC_TEST_GATE`` names a folder: a decode writes ``started`` there, then waits until
``release`` appears (a hang detector gives up after 300 s). A test can so act *while* a
decode is in progress, by ordering rather than by timing.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from parsec_tui.speech.engines import Decoding, Engine


class HeldEngine(Engine):
    name = "held"

    def __init__(self, gate: Path):
        self.gate = gate

    def decode(self, samples, mode="free", question=None):
        (self.gate / "started").write_text(str(os.getpid()))
        deadline = time.monotonic() + 300
        while not (self.gate / "release").exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        return Decoding("keep the cup upright" if mode == "free" else "yes", [], 0.0, True)


def build(spec):
    return HeldEngine(Path(os.environ["PARSEC_TEST_GATE"]))
