"""`parsec-tui --version` and `python -m parsec_tui`."""

import subprocess
import sys
from importlib.metadata import version

import pytest

from parsec_tui.cli import main


def test_version_names_the_installed_distribution(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"parsec-tui {version('parsec-tui')}"


def test_python_dash_m_runs_the_same_program():
    result = subprocess.run([sys.executable, "-m", "parsec_tui", "--version"],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("parsec-tui ")
