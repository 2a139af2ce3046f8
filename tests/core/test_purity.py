"""The core is pure algorithm: importing it must not pull in Drake or Textual."""

import subprocess
import sys


def test_core_imports_neither_drake_nor_textual():
    code = (
        "import sys, parsec_tui.core.dialogue, parsec_tui.core.methods, parsec_tui.core.feedback, "
        "parsec_tui.core.simulated_user, parsec_tui.scenario, parsec_tui.commands.ask\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in ('pydrake', 'textual')]\n"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
